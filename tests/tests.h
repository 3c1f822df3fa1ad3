// A small replacement for deal.II's tests.h (not installed by Debian):
// deallog goes to the file "output" that the pickup-test driver compares.
#ifndef fdas_tests_tests_h
#define fdas_tests_tests_h

#include <deal.II/base/logstream.h>
#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

/// Opens "output" on rank 0 and attaches deallog to it, with fixed precision.
struct InitLog
{
  std::ofstream file;
  explicit InitLog(const unsigned int precision = 8)
  {
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        file.open("output");
        dealii::deallog.attach(file, /*print_job_id=*/false);
      }
    dealii::deallog.depth_console(0);
    dealii::deallog << std::setprecision(precision);
  }
  ~InitLog()
  {
    dealii::deallog.detach();
  }
};

/// Prints "OK name" or "FAILED name (detail)" and remembers failures; a
/// failed check also makes the test return non-zero.
inline int &
n_failed_checks()
{
  static int n = 0;
  return n;
}

inline void
check(const bool ok, const std::string &name, const std::string &detail = "")
{
  if (ok)
    dealii::deallog << "OK " << name << std::endl;
  else
    {
      dealii::deallog << "FAILED " << name << " " << detail << std::endl;
      std::cerr << "FAILED " << name << " " << detail << std::endl;
      ++n_failed_checks();
    }
}

/// @p text with the list of plugin names @p names ('|'-separated, as
/// PluginRegistry::pattern_string() gives them) replaced by "<@p what>": an
/// expected output quoting a registry's list would change with every new
/// plugin. Checks (as @p name) that the text lists exactly these names,
/// between @p before and @p after (an empty @p after: at the end of the text).
inline std::string
replace_registered_names(const std::string &name,
                         const std::string &text,
                         const std::string &before,
                         const std::string &names,
                         const std::string &after,
                         const std::string &what)
{
  const std::string list = before + names + after;
  const auto        at =
    after.empty() ?
             (text.size() >= list.size() &&
           text.compare(text.size() - list.size(), list.size(), list) == 0 ?
                text.size() - list.size() :
                std::string::npos) :
             text.find(list);
  const bool ok = !names.empty() && at != std::string::npos;
  check(ok, name + ": the message lists exactly the " + what, text);
  if (!ok)
    return text;
  return text.substr(0, at) + before + "<" + what + ">" + after +
         text.substr(at + list.size());
}

#endif

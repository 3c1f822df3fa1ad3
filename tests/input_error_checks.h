// Shared by the bad-input tests: run fdas in-process on a parameter text
// and check that it stops as a user mistake should.
#ifndef fdas_tests_input_error_checks_h
#define fdas_tests_input_error_checks_h

#include <fdas/core/command_line.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "tests.h"

/// Exit code 1, exactly one line on stderr containing @p must_contain, and
/// no @p output_directory created. The message is logged as @p shown makes
/// it (e.g. with a registry's list of names replaced,
/// replace_registered_names()).
inline void
expect_input_error(
  const std::string                                     &name,
  const std::string                                     &prm_text,
  const std::string                                     &must_contain,
  const std::string                                     &output_directory,
  const std::string                                     &case_file,
  const std::function<std::string(const std::string &)> &shown = {})
{
  std::filesystem::remove_all(output_directory);
  std::ofstream(case_file) << prm_text;
  std::ostringstream out, err;
  const int          code    = fdas::run_command_line({case_file}, out, err);
  const std::string  message = err.str();
  const auto         n_lines = std::count(message.begin(), message.end(), '\n');
  const std::string  logged  = shown ? shown(message) : message;
  dealii::deallog << name << ": exit " << code << ", " << n_lines
                  << " line(s): " << logged;
  check(code == 1, name + ": exit code 1", std::to_string(code));
  check(n_lines == 1, name + ": one line", message);
  check(message.find(must_contain) != std::string::npos,
        name + ": message names '" + must_contain + "'",
        message);
  check(!std::filesystem::exists(output_directory),
        name + ": no output written");
}

#endif

#ifndef fdas_core_command_line_h
#define fdas_core_command_line_h

#include <ostream>
#include <string>
#include <vector>

namespace fdas
{
  /**
   * The fdas program: `fdas FILE.prm`, `fdas --print-parameters`,
   * `fdas --help`. Returns the exit code: 0 success, 1 input error (one line
   * on @p err naming the parameter, nothing written), 2 numerical failure,
   * 3 other errors, 4 a benchmark check outside its tolerance.
   * MPI must be initialized by the caller.
   */
  int
  run_command_line(const std::vector<std::string> &arguments,
                   std::ostream                   &out,
                   std::ostream                   &err);
} // namespace fdas

#endif

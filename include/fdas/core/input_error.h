#ifndef fdas_core_input_error_h
#define fdas_core_input_error_h

#include <stdexcept>
#include <string>

namespace fdas
{
  /**
   * A user mistake in the input (bad .prm value, unknown name, missing file,
   * contradictory settings). Caught in main(): one message naming the
   * parameter and the fix, exit code 1, no output written.
   */
  class InputError : public std::runtime_error
  {
  public:
    /// @p parameter is the full path of the offending parameter, e.g. "Solid/Geometry".
    InputError(const std::string &parameter, const std::string &message)
      : std::runtime_error("Input error in parameter '" + parameter +
                           "': " + message)
    {}
  };

  /**
   * A numerical failure (NaN, CFL exceeded, Newton divergence): the message
   * names step, time, the quantity that failed and what to change.
   */
  class NumericalError : public std::runtime_error
  {
  public:
    /// Builds the message from the step, the time and a description.
    NumericalError(const unsigned int step,
                   const double       time,
                   const std::string &message)
      : std::runtime_error("Numerical failure at step " + std::to_string(step) +
                           ", time " + std::to_string(time) + ": " + message)
    {}
  };
} // namespace fdas

#endif

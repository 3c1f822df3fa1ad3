#ifndef fdas_core_input_error_h
#define fdas_core_input_error_h

#include <sstream>
#include <stdexcept>
#include <string>

namespace fdas
{
  /// A number as a user wrote it (shortest round-trip-ish, 6 digits).
  inline std::string
  short_string(const double x)
  {
    std::ostringstream s;
    s << x;
    return s.str();
  }

  /**
   * The part of a deal.II exception's text meant for the user, on one line:
   * its "Additional information" (muparser's own reason where it gives one),
   * without the library's file, line and stack trace.
   */
  inline std::string
  brief_deal_ii_message(const std::string &what)
  {
    std::string msg = what;
    for (const std::string key :
         {"Additional information:", "The parser said:"})
      {
        const auto pos = msg.find(key);
        if (pos != std::string::npos)
          msg = msg.substr(pos + key.size());
      }
    const auto st = msg.find("Stacktrace:");
    if (st != std::string::npos)
      msg = msg.substr(0, st);
    std::string out;
    bool        space = false;
    for (const char c : msg)
      if (c == '\n' || c == ' ' || c == '\t')
        space = !out.empty();
      else
        {
          if (space)
            out += ' ';
          out += c;
          space = false;
        }
    while (!out.empty() && (out.back() == '-' || out.back() == ' '))
      out.pop_back();
    return out;
  }

  /**
   * A user mistake in the input (bad .prm value, unknown name, missing file,
   * contradictory settings). Caught in main(): one message naming the
   * parameter and the fix, exit code 1, no output written.
   */
  class InputError : public std::runtime_error
  {
  public:
    /// @p parameter is the full path of the offending parameter, e.g.
    /// "Solid/Geometry".
    InputError(const std::string &parameter, const std::string &message)
      : std::runtime_error("Input error in parameter '" + parameter +
                           "': " + message)
      , parameter_path(parameter)
      , reason(message)
    {}

    /// The same error for a parameter of subsection @p to when it was raised
    /// for @p from (the plugins of a solid name 'Solid/...'; the second solid
    /// is 'Solid 2/...'). Other paths are kept.
    InputError
    in_section(const std::string &from, const std::string &to) const
    {
      if (parameter_path.compare(0, from.size() + 1, from + "/") == 0)
        return InputError(to + parameter_path.substr(from.size()), reason);
      return *this;
    }

  private:
    std::string parameter_path, reason;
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
                           ", time " + short_string(time) + ": " + message)
      , what_failed(message)
    {}

    /// The description without step and time.
    const std::string &
    description() const
    {
      return what_failed;
    }

  private:
    std::string what_failed;
  };

  /// A benchmark value outside the tolerance its scene states.
  class CheckFailed : public std::runtime_error
  {
  public:
    /// @p message names the quantity, value, reference and tolerance.
    explicit CheckFailed(const std::string &message)
      : std::runtime_error("benchmark check failed: " + message)
    {}
  };
  /**
   * A run stopped by SIGTERM or SIGINT at the end of a step, after writing
   * its checkpoint: the message says where and how to resume; the command
   * line exits with 128 + the signal's number.
   */
  class Interrupted : public std::runtime_error
  {
  public:
    /// @p signal: the signal's number; @p message: the line to print.
    Interrupted(const int signal, const std::string &message)
      : std::runtime_error(message)
      , signal_number(signal)
    {}

    /// The signal that stopped the run.
    int
    signal() const
    {
      return signal_number;
    }

  private:
    int signal_number;
  };
} // namespace fdas

#endif

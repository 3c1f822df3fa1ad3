#ifndef fdas_actuation_function_constants_h
#define fdas_actuation_function_constants_h

#include <deal.II/base/utilities.h>

#include <fdas/core/input_error.h>

#include <map>
#include <string>

namespace fdas
{
  namespace Actuation
  {
    /**
     * Parses "a=0.1, T=2" (Functions::ParsedFunction's syntax for "Function
     * constants") into a map; pi and Pi are always defined. A malformed entry
     * is an InputError naming @p parameter_path.
     */
    inline std::map<std::string, double>
    parse_function_constants(const std::string &text,
                             const std::string &parameter_path)
    {
      std::map<std::string, double> constants = {{"pi", M_PI}, {"Pi", M_PI}};
      for (const std::string &entry :
           dealii::Utilities::split_string_list(text, ','))
        {
          const auto parts = dealii::Utilities::split_string_list(entry, '=');
          double     value = 0;
          bool       ok    = parts.size() == 2 && !parts[0].empty();
          if (ok)
            try
              {
                value = dealii::Utilities::string_to_double(parts[1]);
              }
            catch (...)
              {
                ok = false;
              }
          if (!ok)
            throw InputError(parameter_path,
                             "cannot read '" + entry +
                               "'; write comma-separated name=value pairs, "
                               "e.g. 'a=0.1, T=2'.");
          constants[parts[0]] = value;
        }
      return constants;
    }
  } // namespace Actuation
} // namespace fdas

#endif

#ifndef fdas_core_parsed_function_h
#define fdas_core_parsed_function_h

#include <deal.II/base/function_parser.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

namespace fdas
{
  /**
   * A dealii::FunctionParser with @p n_components made from the .prm entry
   * @p parameter: the expressions @p text (';' between components) in
   * @p variables (with time last if @p time_dependent) and @p constants. It
   * is evaluated once at the origin, since muparser reports some errors only
   * then; any failure becomes one InputError naming @p parameter with
   * muparser's reason, and deal.II's diagnostic lines on std::cerr are
   * swallowed.
   */
  template <int dim>
  std::unique_ptr<dealii::FunctionParser<dim>>
  parse_function(const std::string                   &parameter,
                 const std::string                   &text,
                 const unsigned int                   n_components,
                 const std::string                   &variables,
                 const std::map<std::string, double> &constants      = {{"pi",
                                                                         M_PI}},
                 const bool                           time_dependent = false);
} // namespace fdas

#endif

#include <deal.II/base/utilities.h>

#include <fdas/core/input_error.h>
#include <fdas/core/parsed_function.h>

#include <iostream>
#include <sstream>

namespace fdas
{
  template <int dim>
  std::unique_ptr<dealii::FunctionParser<dim>>
  parse_function(const std::string                   &parameter,
                 const std::string                   &text,
                 const unsigned int                   n_components,
                 const std::string                   &variables,
                 const std::map<std::string, double> &constants,
                 const bool                           time_dependent)
  {
    auto f = std::make_unique<dealii::FunctionParser<dim>>(n_components);
    // deal.II prints muparser's diagnosis to std::cerr before it throws.
    std::ostringstream swallowed;
    std::streambuf    *old = std::cerr.rdbuf(swallowed.rdbuf());
    std::string        reason;
    try
      {
        f->initialize(variables, text, constants, time_dependent);
        for (unsigned int c = 0; c < n_components; ++c)
          f->value(dealii::Point<dim>(), c);
      }
    catch (const std::exception &e)
      {
        reason = brief_deal_ii_message(e.what());
        if (reason.empty())
          reason = "not a valid expression";
      }
    std::cerr.rdbuf(old);
    if (!reason.empty())
      throw InputError(parameter,
                       "cannot parse '" + text + "' as " +
                         (n_components == 1 ?
                            std::string("an expression") :
                            std::to_string(n_components) +
                              " expressions separated by ';'") +
                         " in " + variables + ": " + reason);
    return f;
  }

  template std::unique_ptr<dealii::FunctionParser<2>>
  parse_function<2>(const std::string &,
                    const std::string &,
                    unsigned int,
                    const std::string &,
                    const std::map<std::string, double> &,
                    bool);
  template std::unique_ptr<dealii::FunctionParser<3>>
  parse_function<3>(const std::string &,
                    const std::string &,
                    unsigned int,
                    const std::string &,
                    const std::map<std::string, double> &,
                    bool);
} // namespace fdas

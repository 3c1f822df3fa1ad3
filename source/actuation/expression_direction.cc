#include <fdas/actuation/expression_direction.h>
#include <fdas/actuation/function_constants.h>
#include <fdas/core/parsed_function.h>

#include <sstream>
#include <stdexcept>

namespace fdas
{
  namespace Actuation
  {
    namespace
    {
      const std::string expression_direction_path =
        "Solid/Actuation/Direction fields/expression/";
    }

    template <int dim>
    void
    ExpressionDirection<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry(
        "Function expression",
        dim == 2 ? "1; 0" : "1; 0; 0",
        Patterns::Anything(),
        "dim expressions separated by ';' for the components "
        "of the direction, in the reference coordinates x, y"
        " (2D) or x, y, z (3D) (muparser syntax); normalized at "
        "each point, must not vanish anywhere on the body.");
      prm.declare_entry("Function constants",
                        "",
                        Patterns::Anything(),
                        "Named constants used in the expressions, as "
                        "comma-separated name=value pairs, e.g. 'a=0.1, T=2' "
                        "(pi is predefined).");
    }

    template <int dim>
    void
    ExpressionDirection<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      const auto constants =
        parse_function_constants(prm.get("Function constants"),
                                 expression_direction_path +
                                   "Function constants");
      const std::string text = prm.get("Function expression");
      const auto expressions = dealii::Utilities::split_string_list(text, ';');
      if (expressions.size() != dim)
        throw InputError(expression_direction_path + "Function expression",
                         "expected " + std::to_string(dim) +
                           " expressions separated by ';', got " +
                           std::to_string(expressions.size()) + " in '" + text +
                           "'.");
      function = parse_function<dim>(
        expression_direction_path + "Function expression",
        text,
        dim,
        dealii::FunctionParser<dim>::default_variable_names(),
        constants);
    }

    template <int dim>
    dealii::Tensor<1, dim>
    ExpressionDirection<dim>::direction(
      const dealii::Point<dim> &X,
      const Geometry::BodyCoordinates<dim> &) const
    {
      dealii::Tensor<1, dim> a;
      for (unsigned int d = 0; d < dim; ++d)
        a[d] = function->value(X, d);
      const double n = a.norm();
      if (!(n > 0) || !std::isfinite(n))
        {
          std::ostringstream m;
          m << "expression direction field: the vector (" << a
            << ") at the point (" << X
            << ") has no direction; change 'Function expression' so that it "
               "does not vanish on the body.";
          throw std::runtime_error(m.str());
        }
      return a / n;
    }

    template class ExpressionDirection<2>;
    template class ExpressionDirection<3>;
  } // namespace Actuation
} // namespace fdas

FDAS_REGISTER_DIRECTION_FIELD(
  fdas::Actuation::ExpressionDirection,
  "expression",
  "A direction given by dim expressions in x, y, z, "
  "normalized at each point.")

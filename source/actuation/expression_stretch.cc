#include <fdas/actuation/expression_stretch.h>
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
      const std::string expression_stretch_path =
        "Solid/Actuation/Stretch fields/expression/";
    }

    template <int dim>
    void
    ExpressionStretch<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry(
        "Function expression",
        "1",
        Patterns::Anything(),
        "lambda_a as an expression in the reference coordinates "
        "x, y (2D) or x, y, z (3D) and the time t (muparser "
        "syntax); must be positive on the body at all times "
        "(< 1 contracts, 1 is passive).");
      prm.declare_entry("Function constants",
                        "",
                        Patterns::Anything(),
                        "Named constants used in the expression, as "
                        "comma-separated name=value pairs, e.g. 'a=0.1, T=2' "
                        "(pi is predefined).");
    }

    template <int dim>
    void
    ExpressionStretch<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      const auto constants =
        parse_function_constants(prm.get("Function constants"),
                                 expression_stretch_path +
                                   "Function constants");
      const std::string text = prm.get("Function expression");
      function               = parse_function<dim>(
        expression_stretch_path + "Function expression",
        text,
        1,
        dealii::FunctionParser<dim>::default_variable_names() + ",t",
        constants,
        /*time_dependent=*/true);
    }

    template <int dim>
    double
    ExpressionStretch<dim>::stretch(const dealii::Point<dim> &X,
                                    const Geometry::BodyCoordinates<dim> &,
                                    const double t) const
    {
      double value;
      {
        std::lock_guard<std::mutex> lock(mutex);
        function->set_time(t);
        value = function->value(X);
      }
      if (!(value > 0) || !std::isfinite(value))
        {
          std::ostringstream m;
          m << "expression stretch field: lambda_a = " << value
            << " at the point (" << X << ") and time " << t
            << " is not a positive stretch; change 'Function expression'.";
          throw std::runtime_error(m.str());
        }
      return value;
    }

    template class ExpressionStretch<2>;
    template class ExpressionStretch<3>;
  } // namespace Actuation
} // namespace fdas

FDAS_REGISTER_STRETCH_FIELD(fdas::Actuation::ExpressionStretch,
                            "expression",
                            "lambda_a given by an expression in x, y, z and t.")

#ifndef fdas_actuation_expression_direction_h
#define fdas_actuation_expression_direction_h

#include <deal.II/base/function_parser.h>

#include <fdas/actuation/direction_field.h>

#include <memory>

namespace fdas
{
  namespace Actuation
  {
    /**
     * A direction given by dim expressions in the reference coordinates
     * x, y (, z), normalized at each point. A zero vector at a point is an
     * error at evaluation time (std::runtime_error naming the point).
     */
    template <int dim>
    class ExpressionDirection : public DirectionField<dim>
    {
    public:
      /// Declares "Function expression" and "Function constants".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Parses the expressions; a syntax error or wrong count is an
      /// InputError.
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The normalized value of the expressions at @p X.
      dealii::Tensor<1, dim>
      direction(const dealii::Point<dim>             &X,
                const Geometry::BodyCoordinates<dim> &body) const override;

    private:
      std::unique_ptr<dealii::FunctionParser<dim>> function;
    };
  } // namespace Actuation
} // namespace fdas

#endif

#ifndef fdas_actuation_expression_stretch_h
#define fdas_actuation_expression_stretch_h

#include <deal.II/base/function_parser.h>

#include <fdas/actuation/stretch_field.h>

#include <memory>
#include <mutex>

namespace fdas
{
  namespace Actuation
  {
    /**
     * lambda_a given by an expression in the reference coordinates x, y (, z)
     * and the time t, with optional named constants. A value <= 0 at a point
     * is an error at evaluation time (std::runtime_error naming point and
     * time).
     */
    template <int dim>
    class ExpressionStretch : public StretchField<dim>
    {
    public:
      /// Declares "Function expression" and "Function constants".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Parses the expression; a syntax error is an InputError.
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The expression's value at (X, t).
      double
      stretch(const dealii::Point<dim>             &X,
              const Geometry::BodyCoordinates<dim> &body,
              const double                          t) const override;

    private:
      std::unique_ptr<dealii::FunctionParser<dim>> function;
      // FunctionParser keeps the time as state (set_time): serialize the
      // set_time + value pair so that stretch() may be called from threads.
      mutable std::mutex mutex;
    };
  } // namespace Actuation
} // namespace fdas

#endif

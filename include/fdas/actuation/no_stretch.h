#ifndef fdas_actuation_no_stretch_h
#define fdas_actuation_no_stretch_h

#include <fdas/actuation/stretch_field.h>

namespace fdas
{
  namespace Actuation
  {
    /// lambda_a = 1 everywhere: a passive body (flags, Turek-Hron, CSM tests).
    template <int dim>
    class NoStretch : public StretchField<dim>
    {
    public:
      /// No parameters.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Nothing to read.
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// Always 1.
      double
      stretch(const dealii::Point<dim>             &X,
              const Geometry::BodyCoordinates<dim> &body,
              const double                          t) const override;
    };
  } // namespace Actuation
} // namespace fdas

#endif

#include <fdas/actuation/no_stretch.h>

namespace fdas
{
  namespace Actuation
  {
    template <int dim>
    void
    NoStretch<dim>::declare_parameters(dealii::ParameterHandler &)
    {}

    template <int dim>
    void
    NoStretch<dim>::parse_parameters(dealii::ParameterHandler &)
    {}

    template <int dim>
    double
    NoStretch<dim>::stretch(const dealii::Point<dim> &,
                            const Geometry::BodyCoordinates<dim> &,
                            const double) const
    {
      return 1;
    }

    template class NoStretch<2>;
    template class NoStretch<3>;
  } // namespace Actuation
} // namespace fdas

FDAS_REGISTER_STRETCH_FIELD(fdas::Actuation::NoStretch,
                            "none",
                            "lambda_a = 1: a passive body.")

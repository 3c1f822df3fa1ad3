#ifndef fdas_actuation_azimuthal_direction_h
#define fdas_actuation_azimuthal_direction_h

#include <fdas/actuation/direction_field.h>
#include <fdas/actuation/radial_direction.h>

namespace fdas
{
  namespace Actuation
  {
    /**
     * Contraction around an axis (the paper's e_theta, Figs. 8, 9, 12): in 3D
     * axis x (X - point), in 2D the 90 degree rotation of X - point; with
     * "Project onto body surface" and a nonzero body normal it is projected
     * onto the plane perpendicular to the normal, then normalized. Same
     * parameters as 'radial'. On a surface of revolution about the axis this
     * equals axis x (projected radial direction); it is computed from the
     * unprojected radius so that it stays defined where the projected radial
     * direction vanishes (the rim of a half ellipsoid). On the axis itself,
     * where it is undefined, RadialDirection::fallback() is returned: a unit
     * vector perpendicular to the axis (the body tangent if it qualifies).
     */
    template <int dim>
    class AzimuthalDirection : public DirectionField<dim>
    {
    public:
      /// The parameters of RadialDirection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads the axis (see RadialDirection).
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The unit azimuthal direction.
      dealii::Tensor<1, dim>
      direction(const dealii::Point<dim>             &X,
                const Geometry::BodyCoordinates<dim> &body) const override;

    private:
      RadialDirection<dim> radial;
    };
  } // namespace Actuation
} // namespace fdas

#endif

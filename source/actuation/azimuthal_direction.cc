#include <fdas/actuation/azimuthal_direction.h>

namespace fdas
{
  namespace Actuation
  {
    template <int dim>
    void
    AzimuthalDirection<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      RadialDirection<dim>::declare_parameters(prm);
    }

    template <int dim>
    void
    AzimuthalDirection<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      radial.path = "Solid/Actuation/Direction fields/azimuthal/";
      radial.parse_parameters(prm);
    }

    template <int dim>
    dealii::Tensor<1, dim>
    AzimuthalDirection<dim>::direction(
      const dealii::Point<dim>             &X,
      const Geometry::BodyCoordinates<dim> &body) const
    {
      const dealii::Tensor<1, dim> r = radial.perpendicular_offset(X);
      dealii::Tensor<1, dim>       a;
      if constexpr (dim == 3)
        a = dealii::cross_product_3d(radial.axis(), r);
      else
        {
          a[0] = -r[1];
          a[1] = r[0];
        }
      a = radial.project(a, body);
      if (!radial.on_axis(X) && a.norm() > 1e-10 * r.norm())
        return a / a.norm();
      return radial.fallback(body);
    }

    template class AzimuthalDirection<2>;
    template class AzimuthalDirection<3>;
  } // namespace Actuation
} // namespace fdas

FDAS_REGISTER_DIRECTION_FIELD(fdas::Actuation::AzimuthalDirection,
                              "azimuthal",
                              "Around an axis (3D: axis x radius) or a point "
                              "(2D: radius rotated by 90 degrees), optionally "
                              "projected onto the body surface.")

#include <fdas/actuation/fixed_direction.h>
#include <fdas/core/parameter_lists.h>

#include <cmath>

namespace fdas
{
  namespace Actuation
  {
    namespace
    {
      const std::string fixed_path = "Solid/Actuation/Direction fields/fixed/";
    }

    template <int dim>
    void
    FixedDirection<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry("Specify by",
                        "direction",
                        Patterns::Selection("direction|angle"),
                        "direction: use 'Direction'; angle: use 'Angle'.");
      prm.declare_entry("Direction",
                        dim == 2 ? "1, 0" : "1, 0, 0",
                        list_of_doubles(dim),
                        "Contraction direction, dim comma-separated components "
                        "(normalized here; must not be zero).");
      prm.declare_entry("Angle",
                        "0",
                        Patterns::Double(-360, 360),
                        "Angle in degrees of the contraction direction. 2D: "
                        "from e_x towards e_y. 3D: from e_x towards e_z in the "
                        "x-z plane (the plane spanned by the body tangent and "
                        "the width direction of a plate); 0 = horizontal, 45 = "
                        "diagonal pattern of the paper's Fig. 7.");
    }

    template <int dim>
    void
    FixedDirection<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      a = dealii::Tensor<1, dim>();
      if (prm.get("Specify by") == "direction")
        {
          const auto v = get_double_list(prm, "Direction");
          for (unsigned int d = 0; d < dim; ++d)
            a[d] = v[d];
          if (!(a.norm() > 0))
            throw InputError(fixed_path + "Direction",
                             "the zero vector has no direction; give a nonzero "
                             "vector.");
          a /= a.norm();
        }
      else
        {
          const double angle = prm.get_double("Angle") * M_PI / 180.;
          a[0]               = std::cos(angle);
          a[dim - 1]         = std::sin(angle); // e_y in 2D, e_z in 3D
        }
    }

    template <int dim>
    dealii::Tensor<1, dim>
    FixedDirection<dim>::direction(const dealii::Point<dim> &,
                                   const Geometry::BodyCoordinates<dim> &) const
    {
      return a;
    }

    template class FixedDirection<2>;
    template class FixedDirection<3>;
  } // namespace Actuation
} // namespace fdas

FDAS_REGISTER_DIRECTION_FIELD(fdas::Actuation::FixedDirection,
                              "fixed",
                              "A constant direction, given as a vector or as "
                              "an angle in the x-y (2D) or x-z (3D) plane.")

#include <fdas/actuation/radial_direction.h>
#include <fdas/core/parameter_lists.h>

namespace fdas
{
  namespace Actuation
  {
    template <int dim>
    void
    RadialDirection<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry("Axis point",
                        zero_list(dim),
                        list_of_doubles(dim),
                        "A point on the axis (3D) or the centre (2D); dim "
                        "comma-separated values.");
      if (dim == 3)
        prm.declare_entry(
          "Axis direction",
          "0, 1, 0",
          list_of_doubles(3),
          "Direction of the axis (3 values, nonzero; normalized "
          "here). The default is the y axis, the axis of the "
          "'disk' and 'bell' geometries.");
      prm.declare_entry(
        "Project onto body surface",
        "true",
        Patterns::Bool(),
        "If true and the geometry provides a body normal, the "
        "direction is projected onto the plane perpendicular to "
        "it (tangent to the mid-surface: meridional on a bell).");
    }

    template <int dim>
    void
    RadialDirection<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      axis_point     = get_point<dim>(prm, "Axis point");
      axis_direction = dealii::Tensor<1, 3>();
      if (dim == 3)
        {
          const auto v = get_double_list(prm, "Axis direction");
          for (unsigned int d = 0; d < 3; ++d)
            axis_direction[d] = v[d];
          if (!(axis_direction.norm() > 0))
            throw InputError(path + "Axis direction",
                             "the zero vector is not an axis; give a nonzero "
                             "vector, e.g. 0, 1, 0.");
          axis_direction /= axis_direction.norm();
        }
      else
        axis_direction[2] = 1;
      project_onto_surface = prm.get_bool("Project onto body surface");
    }

    template <int dim>
    dealii::Tensor<1, dim>
    RadialDirection<dim>::perpendicular_offset(
      const dealii::Point<dim> &X) const
    {
      dealii::Tensor<1, dim> r = X - axis_point;
      if (dim == 3)
        {
          double along = 0;
          for (unsigned int d = 0; d < dim; ++d)
            along += r[d] * axis_direction[d];
          for (unsigned int d = 0; d < dim; ++d)
            r[d] -= along * axis_direction[d];
        }
      return r;
    }

    template <int dim>
    bool
    RadialDirection<dim>::on_axis(const dealii::Point<dim> &X) const
    {
      // Relative tolerance: round-off of removing the axial component.
      return perpendicular_offset(X).norm() <= 1e-12 * (X - axis_point).norm();
    }

    template <int dim>
    dealii::Tensor<1, dim>
    RadialDirection<dim>::project(
      const dealii::Tensor<1, dim>         &v,
      const Geometry::BodyCoordinates<dim> &body) const
    {
      const double nn = body.normal.norm();
      if (!project_onto_surface || nn == 0)
        return v;
      const dealii::Tensor<1, dim> n = body.normal / nn;
      return v - (v * n) * n;
    }

    template <int dim>
    dealii::Tensor<1, dim>
    RadialDirection<dim>::fallback(
      const Geometry::BodyCoordinates<dim> &body) const
    {
      std::vector<dealii::Tensor<1, dim>> candidates = {body.tangent};
      for (unsigned int d = 0; d < dim; ++d)
        {
          dealii::Tensor<1, dim> e;
          e[d] = 1;
          candidates.push_back(e);
        }
      for (const auto &c : candidates)
        {
          const double cn = c.norm();
          if (cn == 0)
            continue;
          dealii::Tensor<1, dim> v = c / cn;
          if (dim == 3)
            {
              double along = 0;
              for (unsigned int d = 0; d < dim; ++d)
                along += v[d] * axis_direction[d];
              for (unsigned int d = 0; d < dim; ++d)
                v[d] -= along * axis_direction[d];
            }
          v = project(v, body);
          // A candidate nearly along the axis or the normal is rejected.
          if (v.norm() > 0.1)
            return v / v.norm();
        }
      // Unreachable: of e_x, e_y, e_z one has a large perpendicular part.
      dealii::Tensor<1, dim> e;
      e[0] = 1;
      return e;
    }

    template <int dim>
    dealii::Tensor<1, dim>
    RadialDirection<dim>::direction(
      const dealii::Point<dim>             &X,
      const Geometry::BodyCoordinates<dim> &body) const
    {
      const dealii::Tensor<1, dim> r  = perpendicular_offset(X);
      const dealii::Tensor<1, dim> rp = project(r, body);
      if (!on_axis(X) && rp.norm() > 1e-10 * r.norm())
        return rp / rp.norm();
      // Undefined here: the body tangent (meridional on a bell, also at the
      // rim of a half ellipsoid where the radius is normal to the surface).
      const dealii::Tensor<1, dim> t = project(body.tangent, body);
      if (t.norm() > 0.1 * body.tangent.norm() && t.norm() > 0)
        return t / t.norm();
      return fallback(body);
    }

    template class RadialDirection<2>;
    template class RadialDirection<3>;
  } // namespace Actuation
} // namespace fdas

FDAS_REGISTER_DIRECTION_FIELD(fdas::Actuation::RadialDirection,
                              "radial",
                              "Away from an axis (3D) or a point (2D), "
                              "optionally projected onto the body surface.")

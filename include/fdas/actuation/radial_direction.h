#ifndef fdas_actuation_radial_direction_h
#define fdas_actuation_radial_direction_h

#include <fdas/actuation/direction_field.h>

namespace fdas
{
  namespace Actuation
  {
    /**
     * Contraction away from an axis (3D: the line through "Axis point" along
     * "Axis direction"; 2D: from the point "Axis point" in the x-y plane).
     * The radial vector is the part of X - point perpendicular to the axis;
     * with "Project onto body surface" and a nonzero body normal it is
     * projected onto the plane perpendicular to the normal, so on a curved
     * bell it is the meridional tangent. Where this vector vanishes (on the
     * axis, or where the surface is perpendicular to the radius such as the
     * rim of a half ellipsoid) the (projected) body tangent is used, and if
     * that vanishes too, fallback(): a unit vector perpendicular to the axis.
     */
    template <int dim>
    class RadialDirection : public DirectionField<dim>
    {
    public:
      /// Declares "Axis point", "Axis direction" (3D only), "Project onto body
      /// surface".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads the axis; a zero axis direction or a wrong count is an
      /// InputError.
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The unit radial direction (see the class documentation).
      dealii::Tensor<1, dim>
      direction(const dealii::Point<dim>             &X,
                const Geometry::BodyCoordinates<dim> &body) const override;

      /// X - point without its component along the axis (3D); X - point in 2D.
      dealii::Tensor<1, dim>
      perpendicular_offset(const dealii::Point<dim> &X) const;

      /// True if @p X is on the axis (up to round-off), where directions are
      /// undefined.
      bool
      on_axis(const dealii::Point<dim> &X) const;

      /// @p v without its component along the body normal, if projecting.
      dealii::Tensor<1, dim>
      project(const dealii::Tensor<1, dim>         &v,
              const Geometry::BodyCoordinates<dim> &body) const;

      /// A unit vector perpendicular to the axis (and to the body normal if
      /// projecting), for points where a direction is undefined: the first
      /// usable of the body tangent, e_x, e_y, e_z with those parts removed.
      dealii::Tensor<1, dim>
      fallback(const Geometry::BodyCoordinates<dim> &body) const;

      /// The unit axis direction (e_z in 2D).
      const dealii::Tensor<1, 3> &
      axis() const
      {
        return axis_direction;
      }

      /// Which subsection path the InputErrors name (set by
      /// AzimuthalDirection).
      std::string path = "Solid/Actuation/Direction fields/radial/";

    private:
      dealii::Point<dim>   axis_point;
      dealii::Tensor<1, 3> axis_direction;
      bool                 project_onto_surface = true;
    };
  } // namespace Actuation
} // namespace fdas

#endif

#ifndef fdas_actuation_fixed_direction_h
#define fdas_actuation_fixed_direction_h

#include <fdas/actuation/direction_field.h>

namespace fdas
{
  namespace Actuation
  {
    /**
     * The same contraction direction everywhere: a given vector (normalized),
     * or an angle: in 2D measured from e_x towards e_y, in 3D from e_x
     * towards e_z in the x-z plane (the plane of a plate's length and width),
     * so 0 and 45 degrees are the paper's horizontal and diagonal patterns
     * (Fig. 7).
     */
    template <int dim>
    class FixedDirection : public DirectionField<dim>
    {
    public:
      /// Declares "Specify by", "Direction" and "Angle".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads the direction; a zero vector or a wrong count is an InputError.
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The fixed unit vector.
      dealii::Tensor<1, dim>
      direction(const dealii::Point<dim>             &X,
                const Geometry::BodyCoordinates<dim> &body) const override;

    private:
      dealii::Tensor<1, dim> a;
    };
  } // namespace Actuation
} // namespace fdas

#endif

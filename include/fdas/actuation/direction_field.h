#ifndef fdas_actuation_direction_field_h
#define fdas_actuation_direction_field_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <fdas/core/plugin_registry.h>
#include <fdas/solid/geometry/interface.h>

namespace fdas
{
  namespace Actuation
  {
    /**
     * The contraction direction a(X): a unit vector field on the reference
     * configuration (fixed axis, radial, azimuthal, expression, ...).
     */
    template <int dim>
    class DirectionField
    {
    public:
      virtual ~DirectionField() = default;

      /// Reads the plugin's subsection (the handler is already inside it).
      virtual void
      parse_parameters(dealii::ParameterHandler &prm) = 0;

      /// Unit contraction direction at @p X; @p body gives the body frame
      /// there.
      virtual dealii::Tensor<1, dim>
      direction(const dealii::Point<dim>             &X,
                const Geometry::BodyCoordinates<dim> &body) const = 0;
    };
  } // namespace Actuation
} // namespace fdas

/// Registers a direction-field class template for dim = 2 and 3.
#define FDAS_REGISTER_DIRECTION_FIELD(classname, name, description) \
  FDAS_REGISTER_PLUGIN(::fdas::Actuation::DirectionField,           \
                       classname,                                   \
                       name,                                        \
                       description)

#endif

#ifndef fdas_actuation_stretch_field_h
#define fdas_actuation_stretch_field_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <fdas/core/plugin_registry.h>
#include <fdas/solid/geometry/interface.h>

namespace fdas
{
  namespace Actuation
  {
    /**
     * The active stretch lambda_a(X, t) along the contraction direction
     * (1 = passive, < 1 contraction). The transverse stretches follow from
     * det Fa = 1 (ActiveStrain builds Fa).
     */
    template <int dim>
    class StretchField
    {
    public:
      virtual ~StretchField() = default;

      /// Reads the plugin's subsection (the handler is already inside it).
      virtual void
      parse_parameters(dealii::ParameterHandler &prm) = 0;

      /// lambda_a at reference point @p X and time @p t.
      virtual double
      stretch(const dealii::Point<dim>             &X,
              const Geometry::BodyCoordinates<dim> &body,
              const double                          t) const = 0;
    };
  } // namespace Actuation
} // namespace fdas

/// Registers a stretch-field class template for dim = 2 and 3.
#define FDAS_REGISTER_STRETCH_FIELD(classname, name, description) \
  FDAS_REGISTER_PLUGIN(::fdas::Actuation::StretchField,           \
                       classname,                                 \
                       name,                                      \
                       description)

#endif

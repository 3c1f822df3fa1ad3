#ifndef fdas_actuation_active_strain_h
#define fdas_actuation_active_strain_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <fdas/actuation/direction_field.h>
#include <fdas/actuation/stretch_field.h>
#include <fdas/solid/geometry/interface.h>

#include <memory>

namespace fdas
{
  namespace Actuation
  {
    /// Fa, its inverse, its determinant and the stretch at one point.
    template <int dim>
    struct ActiveStrainValue
    {
      dealii::Tensor<2, dim> Fa;
      dealii::Tensor<2, dim> Fa_inverse;
      double                 det_Fa  = 1;
      double                 stretch = 1;
    };

    /**
     * The active strain Fa(X, t) = lambda_a a (x) a + lambda_t (I - a (x) a)
     * from a stretch field lambda_a and a direction field a; the transverse
     * stretch lambda_t is lambda_a^(-1/2) in 3D and lambda_a^(-1) in 2D
     * (det Fa = 1, the paper's choice) or 1 if so selected.
     */
    template <int dim>
    class ActiveStrain
    {
    public:
      /// Declares the "Actuation" entries and every plugin's subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads the subsection "Actuation" (the handler is inside it).
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /// Sets the geometry whose body coordinates the fields use.
      void
      initialize(const Geometry::Interface<dim> &geometry);

      /// True unless the stretch field is "none".
      bool
      is_active() const;

      /// Fa and friends at reference point @p X and time @p t.
      ActiveStrainValue<dim>
      value(const dealii::Point<dim> &X, const double t) const;

      /// The same with the body coordinates of @p X given (they do not change
      /// in time: a solid computes them once per quadrature point, which
      /// matters for the bell, whose arc length costs trigonometric series).
      ActiveStrainValue<dim>
      value(const dealii::Point<dim>             &X,
            const Geometry::BodyCoordinates<dim> &body,
            const double                          t) const;

      /// The body coordinates of reference point @p X (of the geometry given
      /// to initialize()).
      Geometry::BodyCoordinates<dim>
      body_coordinates(const dealii::Point<dim> &X) const;

      /// Fa for a given stretch and direction (exposed for tests).
      static ActiveStrainValue<dim>
      compose(const double                  stretch,
              const dealii::Tensor<1, dim> &direction,
              const bool                    isochoric);

    private:
      std::unique_ptr<DirectionField<dim>> direction_field;
      std::unique_ptr<StretchField<dim>>   stretch_field;
      std::string                          stretch_name;
      bool                                 isochoric = true;
      const Geometry::Interface<dim>      *geometry  = nullptr;
    };
  } // namespace Actuation
} // namespace fdas

#endif

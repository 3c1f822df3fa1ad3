#include <deal.II/base/exceptions.h>

#include <fdas/actuation/active_strain.h>
#include <fdas/core/input_error.h>

#include <cmath>

namespace fdas
{
  namespace Actuation
  {
    template <int dim>
    void
    ActiveStrain<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "Stretch field",
        "none",
        PluginRegistry<StretchField<dim>>::selection(),
        PluginRegistry<StretchField<dim>>::documentation(
          "active stretch lambda_a(X, t) along the contraction direction"));
      prm.declare_entry("Direction field",
                        "fixed",
                        PluginRegistry<DirectionField<dim>>::selection(),
                        PluginRegistry<DirectionField<dim>>::documentation(
                          "contraction direction field a(X)"));
      prm.declare_entry(
        "Transverse stretch",
        "isochoric",
        dealii::Patterns::Selection("isochoric|unit"),
        "isochoric: lambda_a^(-1/2) across the contraction in 3D, lambda_a^(-1) "
        "in 2D, so det Fa = 1 (the seed paper); unit: 1 across (det Fa = lambda_a).");
      prm.enter_subsection("Stretch fields");
      PluginRegistry<StretchField<dim>>::declare_parameters(prm);
      prm.leave_subsection();
      prm.enter_subsection("Direction fields");
      PluginRegistry<DirectionField<dim>>::declare_parameters(prm);
      prm.leave_subsection();
    }

    template <int dim>
    void
    ActiveStrain<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      stretch_name  = prm.get("Stretch field");
      isochoric     = (prm.get("Transverse stretch") == "isochoric");
      stretch_field = PluginRegistry<StretchField<dim>>::create(
        stretch_name, "Solid/Actuation/Stretch field");
      const std::string direction_name = prm.get("Direction field");
      direction_field = PluginRegistry<DirectionField<dim>>::create(
        direction_name, "Solid/Actuation/Direction field");
      prm.enter_subsection("Stretch fields");
      prm.enter_subsection(stretch_name);
      stretch_field->parse_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      prm.enter_subsection("Direction fields");
      prm.enter_subsection(direction_name);
      direction_field->parse_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
    }

    template <int dim>
    void
    ActiveStrain<dim>::initialize(const Geometry::Interface<dim> &geom)
    {
      geometry = &geom;
    }

    template <int dim>
    bool
    ActiveStrain<dim>::is_active() const
    {
      return stretch_name != "none";
    }

    template <int dim>
    ActiveStrainValue<dim>
    ActiveStrain<dim>::compose(const double                  stretch,
                               const dealii::Tensor<1, dim> &a,
                               const bool isochoric_transverse)
    {
      AssertThrow(stretch > 0,
                  dealii::ExcMessage("active stretch must be positive, got " +
                                     std::to_string(stretch)));
      const double transverse =
        isochoric_transverse ?
          (dim == 3 ? 1. / std::sqrt(stretch) : 1. / stretch) :
          1.;
      ActiveStrainValue<dim> v;
      v.stretch = stretch;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          {
            const double aa    = a[i] * a[j];
            const double id    = (i == j ? 1. : 0.);
            v.Fa[i][j]         = stretch * aa + transverse * (id - aa);
            v.Fa_inverse[i][j] = aa / stretch + (id - aa) / transverse;
          }
      v.det_Fa = stretch * std::pow(transverse, dim - 1);
      return v;
    }

    template <int dim>
    ActiveStrainValue<dim>
    ActiveStrain<dim>::value(const dealii::Point<dim> &X, const double t) const
    {
      if (!is_active())
        return compose(1., dealii::Tensor<1, dim>(), true);
      return value(X, body_coordinates(X), t);
    }

    template <int dim>
    Geometry::BodyCoordinates<dim>
    ActiveStrain<dim>::body_coordinates(const dealii::Point<dim> &X) const
    {
      Assert(geometry != nullptr, dealii::ExcNotInitialized());
      return geometry->body_coordinates(X);
    }

    template <int dim>
    ActiveStrainValue<dim>
    ActiveStrain<dim>::value(const dealii::Point<dim>             &X,
                             const Geometry::BodyCoordinates<dim> &body,
                             const double                          t) const
    {
      if (!is_active())
        return compose(1., dealii::Tensor<1, dim>(), true);
      const double lambda = stretch_field->stretch(X, body, t);
      if (lambda == 1.)
        return compose(1., dealii::Tensor<1, dim>(), true);
      return compose(lambda, direction_field->direction(X, body), isochoric);
    }

    template class ActiveStrain<2>;
    template class ActiveStrain<3>;
  } // namespace Actuation
} // namespace fdas

#ifndef fdas_material_model_st_venant_kirchhoff_h
#define fdas_material_model_st_venant_kirchhoff_h

#include <deal.II/base/tensor.h>

#include <fdas/material_model/ad_material.h>

namespace fdas
{
  namespace MaterialModel
  {
    /**
     * Compressible St. Venant-Kirchhoff (the Turek-Hron benchmark solid):
     * psi = G E:E + (lambda/2)(tr E)^2 with E = (Fe^T Fe - I)/2 and
     * lambda = 2 G nu / (1 - 2 nu).
     */
    template <int dim>
    class StVenantKirchhoff : public ADMaterial<dim, StVenantKirchhoff<dim>>
    {
    public:
      /// Declares "Shear modulus" and "Poisson ratio".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// G E:E.
      template <typename Number>
      Number
      distortional_energy(const dealii::Tensor<2, dim, Number> &Fe,
                          const dealii::types::material_id      id) const
      {
        const dealii::Tensor<2, dim, Number> E = green_lagrange(Fe);
        return shear(id) * dealii::scalar_product(E, E);
      }

      /// (lambda/2)(tr E)^2.
      template <typename Number>
      Number
      volumetric_energy(const dealii::Tensor<2, dim, Number> &Fe,
                        const dealii::types::material_id      id) const
      {
        const Number trE = dealii::trace(green_lagrange(Fe));
        return 0.5 * lame_lambda(id) * trE * trE;
      }

      double
      shear_modulus(const dealii::types::material_id id) const override
      {
        return shear(id);
      }

      void
      check_material_id(const dealii::types::material_id id) const override
      {
        shear.check(id);
        poisson.check(id);
      }

    private:
      template <typename Number>
      static dealii::Tensor<2, dim, Number>
      green_lagrange(const dealii::Tensor<2, dim, Number> &Fe)
      {
        dealii::Tensor<2, dim, Number> E = dealii::transpose(Fe) * Fe;
        for (unsigned int i = 0; i < dim; ++i)
          E[i][i] -= 1.;
        E *= Number(0.5);
        return E;
      }

      double
      lame_lambda(const dealii::types::material_id id) const
      {
        const double nu = poisson(id);
        return 2 * shear(id) * nu / (1 - 2 * nu);
      }

      PerMaterialValue shear;
      PerMaterialValue poisson;
    };
  } // namespace MaterialModel
} // namespace fdas

#endif

#ifndef fdas_material_model_neo_hookean_h
#define fdas_material_model_neo_hookean_h

#include <deal.II/base/tensor.h>

#include <fdas/material_model/ad_material.h>

#include <cmath>

namespace fdas
{
  namespace MaterialModel
  {
    /**
     * The seed paper's compressible neo-Hookean law in the elastic part Fe:
     * psi = (G/2)(tr(Fe^T Fe) - dim) - G ln Je + (lambda_0/2)(ln Je)^2,
     * whose first Piola stress is the paper's Eq. 13 integrand.
     */
    template <int dim>
    class NeoHookean : public ADMaterial<dim, NeoHookean<dim>>
    {
    public:
      /// Declares "Shear modulus" and "Volumetric penalty".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// (G/2)(tr(Fe^T Fe) - dim) - G ln Je.
      template <typename Number>
      Number
      distortional_energy(const dealii::Tensor<2, dim, Number> &Fe,
                          const dealii::types::material_id      id) const
      {
        // The modulus stays a double: an AD-typed constant would cost full
        // AD x AD products.
        const double G     = shear(id);
        const Number ln_Je = std::log(dealii::determinant(Fe));
        const Number trC   = dealii::scalar_product(Fe, Fe);
        return 0.5 * G * (trC - double(dim)) - G * ln_Je;
      }

      /// (lambda_0/2)(ln Je)^2.
      template <typename Number>
      Number
      volumetric_energy(const dealii::Tensor<2, dim, Number> &Fe,
                        const dealii::types::material_id      id) const
      {
        const Number ln_Je = std::log(dealii::determinant(Fe));
        return 0.5 * penalty(id) * ln_Je * ln_Je;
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
        penalty.check(id);
      }

    private:
      PerMaterialValue shear;
      PerMaterialValue penalty;
    };
  } // namespace MaterialModel
} // namespace fdas

#endif

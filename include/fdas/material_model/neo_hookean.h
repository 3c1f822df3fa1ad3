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

      /**
       * Energy, stress and tangent in closed form (2.3-3x cheaper than the
       * AD tangent in 3D, doc/assembly_cost.md; tests/material_ad checks it
       * against evaluate_automatic()). With Fe = F Fa^-1, Je = det F /
       * det Fa, Ca^-1 = Fa^-1 Fa^-T and Fe^-T Fa^-T = F^-T:
       *   distortional: P = det(Fa) G (F Ca^-1 - F^-T),
       *     A_iJkL = det(Fa) G (d_ik Ca^-1_JL + F^-1_Jk F^-1_Li);
       *   volumetric: P = det(Fa) lambda_0 ln(Je) F^-T,
       *     A_iJkL = det(Fa) lambda_0 (F^-1_Ji F^-1_Lk
       *                                - ln(Je) F^-1_Jk F^-1_Li).
       */
      void
      evaluate(const dealii::Tensor<2, dim>    &F,
               const dealii::Tensor<2, dim>    &Fa_inverse,
               const double                     det_Fa,
               const dealii::types::material_id id,
               const EnergyPart                 part,
               const bool                       want_tangent,
               Response<dim>                   &response) const override;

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

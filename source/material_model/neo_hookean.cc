#include <fdas/material_model/neo_hookean.h>

#include <cmath>

namespace fdas
{
  namespace MaterialModel
  {
    template <int dim>
    void
    NeoHookean<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      PerMaterialValue::declare(
        prm,
        "Shear modulus",
        "1000",
        "Nondimensional shear modulus G = G_bar/(rho_f U_c^2).");
      PerMaterialValue::declare(
        prm,
        "Volumetric penalty",
        "1e4",
        "Nondimensional volumetric penalty lambda_0; 1e4 to 1e5 make the "
        "solid nearly incompressible (the seed paper's values).");
    }

    template <int dim>
    void
    NeoHookean<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      const std::string path = "Solid/Material model/neo-Hookean/";
      shear.parse(prm, "Shear modulus", path + "Shear modulus");
      penalty.parse(prm, "Volumetric penalty", path + "Volumetric penalty");
    }

    template <int dim>
    void
    NeoHookean<dim>::evaluate(const dealii::Tensor<2, dim>    &F,
                              const dealii::Tensor<2, dim>    &Fa_inverse,
                              const double                     det_Fa,
                              const dealii::types::material_id id,
                              const EnergyPart                 part,
                              const bool                       want_tangent,
                              Response<dim>                   &r) const
    {
      const dealii::Tensor<2, dim> F_inverse = dealii::invert(F);
      const double ln_Je = std::log(dealii::determinant(F) / det_Fa);
      if (part == EnergyPart::distortional)
        {
          const double                 g = det_Fa * shear(id);
          const dealii::Tensor<2, dim> Ca_inverse =
            Fa_inverse * dealii::transpose(Fa_inverse);
          const dealii::Tensor<2, dim> FC = F * Ca_inverse;
          // Fe : Fe = F Ca^-1 : F.
          r.energy = g * (0.5 * (dealii::scalar_product(FC, F) - dim) - ln_Je);
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int J = 0; J < dim; ++J)
              r.P[i][J] = g * (FC[i][J] - F_inverse[J][i]);
          if (want_tangent)
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int J = 0; J < dim; ++J)
                for (unsigned int k = 0; k < dim; ++k)
                  for (unsigned int L = 0; L < dim; ++L)
                    r.A[i][J][k][L] = g * ((i == k ? Ca_inverse[J][L] : 0.) +
                                           F_inverse[J][k] * F_inverse[L][i]);
        }
      else
        {
          const double l = det_Fa * penalty(id);
          r.energy       = 0.5 * l * ln_Je * ln_Je;
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int J = 0; J < dim; ++J)
              r.P[i][J] = l * ln_Je * F_inverse[J][i];
          if (want_tangent)
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int J = 0; J < dim; ++J)
                for (unsigned int k = 0; k < dim; ++k)
                  for (unsigned int L = 0; L < dim; ++L)
                    r.A[i][J][k][L] =
                      l * (F_inverse[J][i] * F_inverse[L][k] -
                           ln_Je * F_inverse[J][k] * F_inverse[L][i]);
        }
    }

    template class NeoHookean<2>;
    template class NeoHookean<3>;
  } // namespace MaterialModel
} // namespace fdas

FDAS_REGISTER_MATERIAL_MODEL(
  fdas::MaterialModel::NeoHookean,
  "neo-Hookean",
  "psi = G/2 (tr(Fe^T Fe) - dim) - G ln Je + lambda_0/2 (ln Je)^2 "
  "(the seed paper's law)")

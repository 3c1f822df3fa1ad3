#include <fdas/material_model/neo_hookean.h>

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

    template class NeoHookean<2>;
    template class NeoHookean<3>;
  } // namespace MaterialModel
} // namespace fdas

FDAS_REGISTER_MATERIAL_MODEL(
  fdas::MaterialModel::NeoHookean,
  "neo-Hookean",
  "psi = G/2 (tr(Fe^T Fe) - dim) - G ln Je + lambda_0/2 (ln Je)^2 "
  "(the seed paper's law)")

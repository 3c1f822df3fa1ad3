#include <fdas/core/input_error.h>
#include <fdas/material_model/st_venant_kirchhoff.h>

namespace fdas
{
  namespace MaterialModel
  {
    template <int dim>
    void
    StVenantKirchhoff<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      PerMaterialValue::declare(
        prm,
        "Shear modulus",
        "500",
        "Nondimensional shear modulus mu_s/(rho_f U_c^2).");
      PerMaterialValue::declare(prm,
                                "Poisson ratio",
                                "0.4",
                                "Poisson ratio nu_s, in (0, 0.5).");
    }

    template <int dim>
    void
    StVenantKirchhoff<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      const std::string path = "Solid/Material model/St Venant-Kirchhoff/";
      shear.parse(prm, "Shear modulus", path + "Shear modulus");
      poisson.parse(prm, "Poisson ratio", path + "Poisson ratio");
      for (const double nu : poisson.all())
        if (nu >= 0.5)
          throw InputError(path + "Poisson ratio",
                           "must be below 0.5 (got " + short_string(nu) +
                             "); use neo-Hookean with a large volumetric "
                             "penalty for nearly incompressible solids");
    }

    template class StVenantKirchhoff<2>;
    template class StVenantKirchhoff<3>;
  } // namespace MaterialModel
} // namespace fdas

FDAS_REGISTER_MATERIAL_MODEL(
  fdas::MaterialModel::StVenantKirchhoff,
  "St Venant-Kirchhoff",
  "psi = G E:E + lambda/2 (tr E)^2, E = (Fe^T Fe - I)/2 (the Turek-Hron solid)")

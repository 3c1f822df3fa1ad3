// Every registered material model: the AD tangent against central finite
// differences of the AD stress, the AD stress against finite differences of
// the energy; the neo-Hookean stress against its closed form (seed Eq. 13),
// and plane-strain simple shear of incompressible neo-Hookean against
// sigma_xy = G gamma, sigma_xx - sigma_yy = G gamma^2.
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fdas/actuation/active_strain.h>
#include <fdas/material_model/interface.h>
#include <fdas/material_model/neo_hookean.h>

#include <random>

#include "plugin_test_tools.h"
#include "tests.h"

using namespace dealii;
using namespace fdas;

template <int dim>
std::unique_ptr<MaterialModel::Interface<dim>>
make(const std::string &name, const std::string &settings)
{
  ParameterHandler prm;
  prm.enter_subsection(name);
  PluginRegistry<MaterialModel::Interface<dim>>::declare_parameters(prm);
  prm.leave_subsection();
  // declare_parameters declares every plugin's subsection under 'name'.
  prm.parse_input_from_string("subsection " + name + "\n subsection " + name +
                              "\n" + settings + "\n end\nend\n");
  auto m = PluginRegistry<MaterialModel::Interface<dim>>::create(name, "test");
  prm.enter_subsection(name);
  prm.enter_subsection(name);
  m->parse_parameters(prm);
  prm.leave_subsection();
  prm.leave_subsection();
  return m;
}

template <int dim>
double
total_energy(const MaterialModel::Interface<dim>     &m,
             const Tensor<2, dim>                    &F,
             const Actuation::ActiveStrainValue<dim> &fa)
{
  MaterialModel::Response<dim> r;
  double                       e = 0;
  for (const auto part : {MaterialModel::EnergyPart::distortional,
                          MaterialModel::EnergyPart::volumetric})
    {
      m.evaluate(F, fa.Fa_inverse, fa.det_Fa, 0, part, false, r);
      e += r.energy;
    }
  return e;
}

/// The largest relative errors of the AD tangent against finite differences
/// of the stress and of the stress against finite differences of the energy.
template <int dim>
std::pair<double, double>
model_errors(const std::string &name, const std::string &settings)
{
  auto                                   m = make<dim>(name, settings);
  std::mt19937                           gen(42);
  std::uniform_real_distribution<double> dist(-0.2, 0.2);
  double max_tangent_error = 0, max_stress_error = 0;
  for (unsigned int trial = 0; trial < 5; ++trial)
    {
      Tensor<2, dim> F = unit_symmetric_tensor<dim>();
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          F[i][j] += dist(gen);
      Tensor<1, dim> a;
      for (unsigned int i = 0; i < dim; ++i)
        a[i] = 1 + dist(gen);
      a /= a.norm();
      const auto fa = Actuation::ActiveStrain<dim>::compose(0.8 + dist(gen),
                                                            a,
                                                            trial % 2 == 0);
      for (const auto part : {MaterialModel::EnergyPart::distortional,
                              MaterialModel::EnergyPart::volumetric})
        {
          MaterialModel::Response<dim> r, rp, rm;
          m->evaluate(F, fa.Fa_inverse, fa.det_Fa, 0, part, true, r);
          const double h       = 1e-6;
          double       a_scale = 0, p_scale = 0;
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = 0; l < dim; ++l)
              {
                a_scale = std::max(a_scale, r.A[k][l].norm());
                p_scale = std::max(p_scale, std::abs(r.P[k][l]));
              }
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = 0; l < dim; ++l)
              {
                Tensor<2, dim> Fp = F, Fm = F;
                Fp[k][l] += h;
                Fm[k][l] -= h;
                m->evaluate(Fp, fa.Fa_inverse, fa.det_Fa, 0, part, false, rp);
                m->evaluate(Fm, fa.Fa_inverse, fa.det_Fa, 0, part, false, rm);
                // Tangent column (k,l) against the difference of stresses.
                for (unsigned int i = 0; i < dim; ++i)
                  for (unsigned int j = 0; j < dim; ++j)
                    max_tangent_error =
                      std::max(max_tangent_error,
                               std::abs((rp.P[i][j] - rm.P[i][j]) / (2 * h) -
                                        r.A[i][j][k][l]) /
                                 a_scale);
                // Stress entry (k,l) against the difference of energies.
                max_stress_error =
                  std::max(max_stress_error,
                           std::abs((rp.energy - rm.energy) / (2 * h) -
                                    r.P[k][l]) /
                             p_scale);
              }
        }
    }
  return {max_tangent_error, max_stress_error};
}

/// Every registered material model with its defaults (none is named, so a
/// new model is covered without touching this test or its output); the
/// registry must hold what the source files register.
template <int dim>
void
check_every_model()
{
  const std::string names =
    PluginRegistry<MaterialModel::Interface<dim>>::pattern_string();
  check(!names.empty() &&
          names == names_registered_in_sources("FDAS_REGISTER_MATERIAL_MODEL"),
        std::to_string(dim) + "D: every material model of source/ registered",
        names);
  std::string bad_tangent, bad_stress;
  for (const auto &name : Utilities::split_string_list(names, '|'))
    {
      const auto [tangent_error, stress_error] = model_errors<dim>(name, "");
      if (!(tangent_error < 1e-6))
        bad_tangent += " " + name + " " + std::to_string(tangent_error);
      if (!(stress_error < 1e-6))
        bad_stress += " " + name + " " + std::to_string(stress_error);
    }
  check(bad_tangent.empty(),
        std::to_string(dim) +
          "D, every material model: AD tangent = FD of stress (rel 1e-6)",
        bad_tangent);
  check(bad_stress.empty(),
        std::to_string(dim) +
          "D, every material model: AD stress = FD of energy (rel 1e-6)",
        bad_stress);
}

template <int dim>
void
check_neo_hookean_closed_form()
{
  const double   G = 3.5, lambda0 = 170.;
  auto           m = make<dim>("neo-Hookean",
                     "set Shear modulus = 3.5\nset Volumetric penalty = 170");
  Tensor<2, dim> F = unit_symmetric_tensor<dim>();
  F[0][1]          = 0.3;
  F[1][0]          = -0.1;
  F[0][0]          = 1.2;
  Tensor<1, dim> a;
  a[0]          = std::cos(0.4);
  a[1]          = std::sin(0.4);
  const auto fa = Actuation::ActiveStrain<dim>::compose(0.7, a, true);
  // Seed Eq. 13: P = lambda0 ln J F^-T + G (F Fa^-1 Fa^-T - F^-T) for det Fa
  // = 1.
  const Tensor<2, dim> FinvT = transpose(invert(F));
  const Tensor<2, dim> P_exact =
    lambda0 * std::log(determinant(F)) * FinvT +
    G * (F * fa.Fa_inverse * transpose(fa.Fa_inverse) - FinvT);
  MaterialModel::Response<dim> r1, r2;
  m->evaluate(F,
              fa.Fa_inverse,
              fa.det_Fa,
              0,
              MaterialModel::EnergyPart::distortional,
              true,
              r1);
  m->evaluate(F,
              fa.Fa_inverse,
              fa.det_Fa,
              0,
              MaterialModel::EnergyPart::volumetric,
              true,
              r2);
  const double err = (r1.P + r2.P - P_exact).norm() / P_exact.norm();
  check(err < 1e-13,
        "neo-Hookean " + std::to_string(dim) +
          "D: AD stress = closed form (seed Eq. 13)",
        std::to_string(err));
}

template <int dim>
void
check_neo_hookean_closed_form_against_ad()
{
  // NeoHookean::evaluate() is written out by hand; ADMaterial's
  // evaluate_automatic() differentiates the same energy. Both parts, with and
  // without tangent, det(Fa) != 1 and a rotated contraction direction.
  auto base =
    make<dim>("neo-Hookean",
              "set Shear modulus = 3.5\nset Volumetric penalty = 170");
  const auto  &m = dynamic_cast<const MaterialModel::NeoHookean<dim> &>(*base);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> dist(-0.25, 0.25);
  double max_energy = 0, max_stress = 0, max_tangent = 0;
  for (unsigned int trial = 0; trial < 10; ++trial)
    {
      Tensor<2, dim> F = unit_symmetric_tensor<dim>();
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          F[i][j] += dist(gen);
      Tensor<1, dim> a;
      for (unsigned int i = 0; i < dim; ++i)
        a[i] = 1 + dist(gen);
      a /= a.norm();
      auto fa = Actuation::ActiveStrain<dim>::compose(0.75 + dist(gen),
                                                      a,
                                                      trial % 2 == 0);
      // A volumetric active strain as well: det(Fa) != 1.
      fa.Fa *= 1.1;
      fa.Fa_inverse = invert(fa.Fa);
      fa.det_Fa     = determinant(fa.Fa);
      for (const auto part : {MaterialModel::EnergyPart::distortional,
                              MaterialModel::EnergyPart::volumetric})
        for (const bool tangent : {false, true})
          {
            MaterialModel::Response<dim> hand, ad;
            m.evaluate(F, fa.Fa_inverse, fa.det_Fa, 0, part, tangent, hand);
            m.evaluate_automatic(
              F, fa.Fa_inverse, fa.det_Fa, 0, part, tangent, ad);
            max_energy = std::max(max_energy,
                                  std::abs(hand.energy - ad.energy) /
                                    std::max(1e-300, std::abs(ad.energy)));
            max_stress =
              std::max(max_stress, (hand.P - ad.P).norm() / ad.P.norm());
            if (tangent)
              max_tangent =
                std::max(max_tangent, (hand.A - ad.A).norm() / ad.A.norm());
          }
    }
  check(max_energy < 1e-12 && max_stress < 1e-12 && max_tangent < 1e-12,
        "neo-Hookean " + std::to_string(dim) +
          "D: closed-form energy, stress and tangent = AD (rel 1e-12)",
        std::to_string(max_energy) + " " + std::to_string(max_stress) + " " +
          std::to_string(max_tangent));
}

void
check_simple_shear()
{
  const double G = 2.0;
  auto         m = make<2>("neo-Hookean",
                   "set Shear modulus = 2\nset Volumetric penalty = 1e5");
  const auto   fa =
    Actuation::ActiveStrain<2>::compose(1., Tensor<1, 2>({1., 0.}), true);
  for (const double gamma : {0.1, 0.5, 1.0})
    {
      Tensor<2, 2> F = unit_symmetric_tensor<2>();
      F[0][1]        = gamma;
      MaterialModel::Response<2> r1, r2;
      m->evaluate(F,
                  fa.Fa_inverse,
                  1.,
                  0,
                  MaterialModel::EnergyPart::distortional,
                  false,
                  r1);
      m->evaluate(F,
                  fa.Fa_inverse,
                  1.,
                  0,
                  MaterialModel::EnergyPart::volumetric,
                  false,
                  r2);
      const Tensor<2, 2> sigma = (r1.P + r2.P) * transpose(F) / determinant(F);
      deallog << "gamma " << gamma << " sigma_xy/G " << sigma[0][1] / G
              << " (sigma_xx - sigma_yy)/G " << (sigma[0][0] - sigma[1][1]) / G
              << std::endl;
      check(std::abs(sigma[0][1] - G * gamma) < 1e-12 * G &&
              std::abs(sigma[0][0] - sigma[1][1] - G * gamma * gamma) <
                1e-12 * G,
            "simple shear gamma = " + std::to_string(gamma) +
              " matches closed form");
    }
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  check_every_model<2>();
  check_every_model<3>();
  check_neo_hookean_closed_form<2>();
  check_neo_hookean_closed_form<3>();
  check_neo_hookean_closed_form_against_ad<2>();
  check_neo_hookean_closed_form_against_ad<3>();
  check_simple_shear();
  return n_failed_checks() != 0;
}

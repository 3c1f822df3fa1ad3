#include <fdas/core/input_error.h>
#include <fdas/core/simulator.h>
#include <fdas/postprocess/solid_statistics.h>
#include <fdas/solid/diagnostics.h>

#include <cmath>

namespace fdas
{
  namespace Postprocess
  {
    template <int dim>
    void
    SolidStatistics<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "Stress statistics",
        "false",
        dealii::Patterns::Bool(),
        "Also report the largest first Piola stress |P| over the "
        "Gauss points and the volume-averaged Cauchy stress "
        "sigma_xx, sigma_xy, ... (costs about one residual assembly).");
    }

    template <int dim>
    void
    SolidStatistics<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      stress_statistics = prm.get_bool("Stress statistics");
    }

    template <int dim>
    void
    SolidStatistics<dim>::execute(const Simulator<dim> &sim, Statistics &stats)
    {
      // One solid keeps the plain column names; with several, each column
      // carries the solid's name, as the body forces do: drag(NAME).
      const bool several = sim.solids().size() > 1;
      for (const auto &solid : sim.solids())
        {
          const std::string suffix =
            several ? "(" + solid->name() + ")" : std::string();
          const auto add = [&](const std::string &column, const double v) {
            stats.add_value(column + suffix, v);
          };
          const Solid::Diagnostics d =
            Solid::compute_diagnostics(*solid, stress_statistics);
          // The paper's measure is not the stored energy: it lacks the
          // -G ln Je and volumetric terms, so it is first order in the
          // elastic volume change (doc/method.md, "Energy columns").
          add("strain_energy", d.strain_energy);
          stats.describe("strain_energy" + suffix,
                         "the seed paper's measure (G/2) int tr(Fe Fe^T - I) "
                         "det Fa dX; not the stored energy, can be negative");
          add("elastic_energy", d.elastic_energy);
          stats.describe("elastic_energy" + suffix,
                         "the stored elastic energy int W(Fe) det Fa dX");
          // A quasi-static solid has no inertia: its rate of displacement is
          // no velocity to count energy with.
          const bool quasi_static = solid->time_integrator().scheme() ==
                                    Solid::TimeIntegrator::Scheme::quasi_static;
          if (!quasi_static)
            add("kinetic_energy", d.kinetic_energy);
          const char *axes[] = {"x", "y", "z"};
          for (unsigned int c = 0; c < dim; ++c)
            add(std::string("com_") + axes[c], d.center_of_mass[c]);
          for (unsigned int c = 0; c < dim; ++c)
            add(std::string("com_velocity_") + axes[c], d.com_velocity[c]);
          if (dim == 2)
            add("angular_velocity", d.angular_velocity[0]);
          else
            for (unsigned int k = 0; k < 3; ++k)
              add(std::string("angular_velocity_") + axes[k],
                  d.angular_velocity[k]);
          add("min_det_F", d.min_J);
          add("max_elastic_strain", d.max_elastic_strain);
          if (stress_statistics)
            {
              add("max_stress", d.max_stress);
              for (unsigned int i = 0; i < dim; ++i)
                for (unsigned int j = i; j < dim; ++j)
                  add(std::string("sigma_") + axes[i] + axes[j],
                      d.mean_stress[i * dim + j]);
            }
          add("newton_iterations", solid->last_newton_iterations());
          add("substeps", solid->last_substeps());
        }
    }

    template class SolidStatistics<2>;
    template class SolidStatistics<3>;
  } // namespace Postprocess
} // namespace fdas

FDAS_REGISTER_POSTPROCESSOR(
  fdas::Postprocess::SolidStatistics,
  "solid statistics",
  "energies, centre of mass and its velocity, min det F, "
  "Newton iterations")

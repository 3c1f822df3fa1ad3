#include <deal.II/base/mpi.h>

#include <fdas/core/input_error.h>
#include <fdas/core/parsed_function.h>
#include <fdas/core/simulator.h>
#include <fdas/postprocess/fluid_fields.h>
#include <fdas/postprocess/interface.h>

#include <cmath>

namespace fdas
{
  namespace Postprocess
  {
    /**
     * Fluid diagnostics and the rigid-body forces:
     *   fluid_kinetic_energy = 1/2 int |u|^2 (sum over the velocity unknowns
     * times h^dim), momentum_x, _y, _z = int u (the same sum; it includes the
     * fictitious fluid inside a solid), enstrophy            = 1/2 int
     * |omega|^2 (MAC vorticity on the edges), max_divergence       = max over
     * cells |div u| of the current field (after the direct-forcing correction,
     * so not at round-off with bodies), cfl, dt              = of the last
     * step; per rigid body NAME: drag(NAME), lift(NAME) [, force_z(NAME)] (the
     * force of the fluid on the body times 'Force scale'), torque(NAME) (z
     * component, 2D; torque_x,y,z in 3D), c_D(NAME), c_L(NAME) = 2 F / (U_ref^2
     * L_ref), slip(NAME) = max |u*(X) - u_s|; with more than one body also the
     * sums drag(total), lift(total), c_D(total), c_L(total) (coefficients with
     * the first body's reference values and force scale).
     */
    template <int dim>
    class FluidStatistics : public Interface<dim>
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &)
      {}

      void
      execute(const Simulator<dim> &sim, Statistics &stats) override
      {
        const auto *fluid = sim.fluid();
        if (fluid == nullptr)
          throw InputError(
            "Postprocess/List of postprocessors",
            "'fluid statistics' needs the fluid; set 'Enable fluid = true'");
        const MPI_Comm       comm = sim.communicator();
        const double         h = fluid->grid().h(), hd = std::pow(h, dim);
        double               ke = 0, ens = 0, divmax = 0;
        std::vector<double>  momentum(dim, 0.);
        std::array<int, dim> lo, hi;
        for (unsigned int c = 0; c < dim; ++c)
          {
            unknowns<dim>(*fluid, c, lo, hi);
            const auto &L = fluid->lattice(c);
            const auto &u = fluid->velocity(c);
            for_each_index<dim>(lo, hi, [&](const std::array<int, dim> &l) {
              ke += 0.5 * u[L.index(l)] * u[L.index(l)] * hd;
              momentum[c] += u[L.index(l)] * hd;
            });
          }
        cells<dim>(*fluid, lo, hi);
        for_each_index<dim>(lo, hi, [&](const std::array<int, dim> &l) {
          double d = 0;
          for (unsigned int c = 0; c < dim; ++c)
            {
              const auto          &L = fluid->lattice(c);
              const auto          &u = fluid->velocity(c);
              std::array<int, dim> r = l;
              r[c] += 1;
              d += (u[L.index(r)] - u[L.index(l)]) / h;
            }
          divmax = std::max(divmax, std::abs(d));
          for (unsigned int k = 0; k < (dim == 2 ? 1u : 3u); ++k)
            {
              const double w = vorticity<dim>(*fluid, l, k);
              ens += 0.5 * w * w * hd;
            }
        });
        ke     = dealii::Utilities::MPI::sum(ke, comm);
        ens    = dealii::Utilities::MPI::sum(ens, comm);
        divmax = dealii::Utilities::MPI::max(divmax, comm);
        dealii::Utilities::MPI::sum(momentum, comm, momentum);
        stats.add_value("fluid_kinetic_energy", ke);
        stats.add_value("enstrophy", ens);
        for (unsigned int c = 0; c < dim; ++c)
          stats.add_value(std::string("momentum_") + "xyz"[c], momentum[c]);
        stats.add_value("max_divergence", divmax);
        stats.add_value("cfl", fluid->cfl());
        stats.add_value("dt", fluid->time_step());
        // The grid's lab position and the velocity of the coming step.
        if (fluid->moving_frame())
          {
            const auto U = fluid->frame_velocity();
            for (unsigned int c = 0; c < dim; ++c)
              stats.add_value(std::string("frame_origin_") + "xyz"[c],
                              fluid -> grid().origin()[c]);
            for (unsigned int c = 0; c < dim; ++c)
              stats.add_value(std::string("frame_velocity_") + "xyz"[c], U[c]);
          }

        const auto            &bodies = sim.immersed_bodies();
        dealii::Tensor<1, dim> total;
        for (const auto &b : bodies)
          {
            const std::string n = "(" + b->name() + ")";
            const auto       &F = b->force();
            total += F;
            stats.add_value("drag" + n, b->force_scale() * F[0]);
            stats.add_value("lift" + n, b->force_scale() * F[1]);
            if (dim == 3)
              stats.add_value("force_z" + n, b->force_scale() * F[dim - 1]);
            if (dim == 2)
              stats.add_value("torque" + n, b->force_scale() * b->torque()[2]);
            else
              for (unsigned int k = 0; k < 3; ++k)
                stats.add_value(std::string("torque_") + "xyz"[k] + n,
                                b->force_scale() * b->torque()[k]);
            stats.add_value("c_D" + n, b->coefficient_scale() * F[0]);
            stats.add_value("c_L" + n, b->coefficient_scale() * F[1]);
            stats.add_value("slip" + n, b->slip());
          }
        if (bodies.size() > 1)
          {
            stats.add_value("drag(total)", bodies[0]->force_scale() * total[0]);
            stats.add_value("lift(total)", bodies[0]->force_scale() * total[1]);
            stats.add_value("c_D(total)",
                            bodies[0]->coefficient_scale() * total[0]);
            stats.add_value("c_L(total)",
                            bodies[0]->coefficient_scale() * total[1]);
          }
      }
    };

    /**
     * Compares the velocity with an exact solution u_ex(x, y, [z,] t) (lab
     * coordinates): velocity_error = max over the velocity unknowns of
     * |u_c - u_ex,c| at the faces, velocity_error_rms = its root mean square.
     */
    template <int dim>
    class VelocityError : public Interface<dim>
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry(
          "Exact velocity",
          dim == 2 ? "0; 0" : "0; 0; 0",
          dealii::Patterns::Anything(),
          "dim expressions in x, y, [z,] t separated by ';' (pi and the "
          "constant Re, the fluid's Reynolds number, are known).");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        expression = prm.get("Exact velocity");
      }

      void
      initialize(const Simulator<dim> &sim) override
      {
        if (sim.fluid() == nullptr)
          throw InputError(
            "Postprocess/List of postprocessors",
            "'velocity error' needs the fluid; set 'Enable fluid = true'");
        exact = parse_function<dim>("Postprocess/velocity error/Exact velocity",
                                    expression,
                                    dim,
                                    dim == 2 ? "x,y,t" : "x,y,z,t",
                                    {{"pi", M_PI},
                                     {"Re", sim.fluid()->reynolds_number()}},
                                    true);
      }

      void
      execute(const Simulator<dim> &sim, Statistics &stats) override
      {
        const auto *fluid = sim.fluid();
        exact->set_time(sim.time());
        double               emax = 0, esum = 0, n = 0;
        std::array<int, dim> lo, hi;
        for (unsigned int c = 0; c < dim; ++c)
          {
            unknowns<dim>(*fluid, c, lo, hi);
            const auto &L = fluid->lattice(c);
            const auto &u = fluid->velocity(c);
            for_each_index<dim>(lo, hi, [&](const std::array<int, dim> &l) {
              const double e =
                std::abs(u[L.index(l)] - exact->value(L.position(l), c));
              emax = std::max(emax, e);
              esum += e * e;
              n += 1;
            });
          }
        const MPI_Comm comm = sim.communicator();
        emax                = dealii::Utilities::MPI::max(emax, comm);
        esum                = dealii::Utilities::MPI::sum(esum, comm);
        n                   = dealii::Utilities::MPI::sum(n, comm);
        stats.add_value("velocity_error", emax);
        stats.add_value("velocity_error_rms", std::sqrt(esum / n));
      }

    private:
      std::string                                  expression;
      std::unique_ptr<dealii::FunctionParser<dim>> exact;
    };
  } // namespace Postprocess
} // namespace fdas

FDAS_REGISTER_POSTPROCESSOR(
  fdas::Postprocess::FluidStatistics,
  "fluid statistics",
  "fluid kinetic energy, enstrophy, max divergence, CFL, dt; "
  "drag, lift, torque and force coefficients of the rigid bodies")
FDAS_REGISTER_POSTPROCESSOR(
  fdas::Postprocess::VelocityError,
  "velocity error",
  "max and rms difference of the fluid velocity from an exact "
  "solution given as expressions (velocity_error, velocity_error_rms)")

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fdas/core/input_error.h>
#include <fdas/core/simulator.h>
#include <fdas/postprocess/fluid_fields.h>
#include <fdas/postprocess/swimming.h>
#include <fdas/solid/diagnostics.h>

#include <cmath>
#include <iomanip>

namespace fdas
{
  namespace Postprocess
  {
    namespace
    {
      /// Kinetic energy of the lab-frame velocity over the grid and the
      /// viscous dissipation (1/Re) int |omega|^2 (equal to 2/Re int D:D for
      /// a divergence-free field at rest or periodic on the faces).
      template <int dim>
      std::pair<double, double>
      fluid_energy_and_dissipation(const Fluid::NavierStokesSolver<dim> &fluid)
      {
        const double         h = fluid.grid().h(), hd = std::pow(h, dim);
        double               ke = 0, omega2 = 0;
        std::array<int, dim> lo, hi;
        for (unsigned int c = 0; c < dim; ++c)
          {
            unknowns<dim>(fluid, c, lo, hi);
            const auto  L = fluid.lattice(c);
            const auto &u = fluid.velocity(c);
            Fluid::for_each_index<dim>(
              lo, hi, [&](const std::array<int, dim> &l) {
                ke += 0.5 * u[L.index(l)] * u[L.index(l)] * hd;
              });
          }
        cells<dim>(fluid, lo, hi);
        Fluid::for_each_index<dim>(lo, hi, [&](const std::array<int, dim> &l) {
          for (unsigned int k = 0; k < (dim == 2 ? 1u : 3u); ++k)
            {
              const double w = vorticity<dim>(fluid, l, k);
              omega2 += w * w * hd;
            }
        });
        const MPI_Comm comm = fluid.communicator();
        return {dealii::Utilities::MPI::sum(ke, comm),
                dealii::Utilities::MPI::sum(omega2, comm) /
                  fluid.reynolds_number()};
      }
    } // namespace


    template <int dim>
    void
    Swimming<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Body",
                        "",
                        dealii::Patterns::Anything(),
                        "Name of the swimming solid ('Immersed body/Name'); "
                        "empty: the first solid.");
      prm.declare_entry("Period",
                        "1",
                        dealii::Patterns::Double(0),
                        "Actuation period T: the averages <U>, <E>, E_f and "
                        "eta are taken over t in [k T, (k + 1) T].");
      prm.declare_entry(
        "Periodic tolerance",
        "0.02",
        dealii::Patterns::Double(0),
        "The motion counts as periodic from the first period whose <U> "
        "differs from the previous period's by at most this fraction of it.");
      prm.declare_entry(
        "Swimming direction",
        "auto",
        dealii::Patterns::Anything(),
        "auto: the direction of the centre of mass's displacement since the "
        "start; or dim numbers separated by ',' (normalized).");
    }


    template <int dim>
    void
    Swimming<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      body_name = prm.get("Body");
      period    = prm.get_double("Period");
      tolerance = prm.get_double("Periodic tolerance");
      if (!(period > 0))
        throw InputError("Postprocess/swimming/Period",
                         "must be positive (the actuation period)");
      const std::string d = prm.get("Swimming direction");
      fixed_direction     = (d != "auto");
      if (fixed_direction)
        {
          std::vector<double> v;
          try
            {
              v = dealii::Utilities::string_to_double(
                dealii::Utilities::split_string_list(d));
            }
          catch (...)
            {}
          double norm = 0;
          for (const double x : v)
            norm += x * x;
          if (v.size() != dim || !(norm > 0))
            throw InputError("Postprocess/swimming/Swimming direction",
                             "'" + d + "' is neither 'auto' nor " +
                               std::to_string(dim) +
                               " numbers of a non-zero vector");
          for (unsigned int c = 0; c < dim; ++c)
            direction[c] = v[c] / std::sqrt(norm);
        }
    }


    template <int dim>
    void
    Swimming<dim>::initialize(const Simulator<dim> &sim)
    {
      const auto &solids = sim.solids();
      if (solids.empty())
        throw InputError("Postprocess/List of postprocessors",
                         "'swimming' needs a solid; set 'Enable solid = true'");
      swimmer = 0;
      if (!body_name.empty())
        {
          std::string names;
          while (swimmer < solids.size() &&
                 solids[swimmer]->name() != body_name)
            names +=
              (names.empty() ? "'" : ", '") + solids[swimmer++]->name() + "'";
          if (swimmer == solids.size())
            throw InputError("Postprocess/swimming/Body",
                             "there is no solid named '" + body_name +
                               "'; the solids are " + names);
        }
      const auto &solid = *solids[swimmer];
      mass              = solid.density_ratio() * solid.volume();
      x_start           = solid.center_of_mass();
      x_period          = x_start;
    }


    template <int dim>
    void
    Swimming<dim>::execute(const Simulator<dim> &sim, Statistics &stats)
    {
      const auto                  &solid = *sim.solids()[swimmer];
      const dealii::Tensor<1, dim> x     = solid.center_of_mass(),
                                   U     = solid.center_of_mass_velocity();
      dealii::Tensor<1, dim> d           = direction;
      if (!fixed_direction)
        {
          const auto moved = x - x_start;
          d                = moved.norm() > 0 ? moved / moved.norm() : d;
          if (!(moved.norm() > 0))
            d[0] = 1;
        }
      const double E = Solid::compute_diagnostics(solid, false).strain_energy;
      const double t = sim.time();
      stats.add_value("swim_speed", U.norm());
      stats.add_value("swim_U", U * d);
      stats.add_value("swim_distance", (x - x_start) * d);

      // P = d/dt (fluid kinetic energy) + dissipation (Eq. 20), the rate of
      // change by the difference between statistics rows.
      double P = 0;
      if (const auto *fluid = sim.fluid())
        {
          const auto [ke, dissipation] = fluid_energy_and_dissipation(*fluid);
          P                            = dissipation + (have_row && t > t_last ?
                                                          (ke - fluid_energy_last) / (t - t_last) :
                                                          0.);
          fluid_energy_last            = ke;
          stats.add_value("power", P);
          stats.add_value("dissipation", dissipation);
        }

      // Trapezoidal sums up to the period's end; a row past it closes the
      // period with the values interpolated to t = k T.
      if (have_row)
        {
          const double t_end = (periods_done + 1) * period;
          if (t >= t_end - 1e-9 * period)
            {
              const double s  = (t_end - t_last) / (t - t_last);
              const double Ee = E_last + s * (E - E_last),
                           Pe = P_last + s * (P - P_last);
              E_integral += 0.5 * (E_last + Ee) * (t_end - t_last);
              P_integral += 0.5 * (P_last + Pe) * (t_end - t_last);
              // The position at t = k T (linear between the rows).
              const dealii::Tensor<1, dim> xe = x_last + s * (x - x_last);
              PeriodValues                 v;
              v.mean_U        = (xe - x_period) * d / period;
              v.mean_E        = E_integral / period;
              v.E_f           = P_integral;
              const double Ek = 0.5 * mass * v.mean_U * v.mean_U;
              v.eta           = (v.E_f + Ek) > 0 ? Ek / (v.E_f + Ek) : 0;
              periods.push_back(v);
              if (periodic_from < 0 && periods.size() >= 2 &&
                  std::abs(v.mean_U - periods[periods.size() - 2].mean_U) <=
                    tolerance * std::abs(v.mean_U))
                periodic_from = periods.size() - 1;
              ++periods_done;
              x_period   = xe;
              E_integral = 0.5 * (Ee + E) * (t - t_end);
              P_integral = 0.5 * (Pe + P) * (t - t_end);
            }
          else
            {
              E_integral += 0.5 * (E_last + E) * (t - t_last);
              P_integral += 0.5 * (P_last + P) * (t - t_last);
            }
        }
      have_row = true;
      x_last   = x;
      t_last   = t;
      E_last   = E;
      P_last   = P;
      stats.add_value("period_mean_U",
                      periods.empty() ? 0. : periods.back().mean_U);
    }


    template <int dim>
    void
    Swimming<dim>::finalize(const Simulator<dim> &,
                            const Statistics &,
                            std::ostream &out)
    {
      out << "swimming: " << periods.size()
          << " complete period(s) of T = " << period << "\n";
      for (unsigned int k = 0; k < periods.size(); ++k)
        out << std::setprecision(5) << "swimming: period " << k + 1
            << ": <U> = " << periods[k].mean_U
            << ", <E> = " << periods[k].mean_E << ", E_f = " << periods[k].E_f
            << ", eta = " << periods[k].eta << "\n";
      if (periodic_from >= 0)
        out << "swimming: periodic (<U> within " << tolerance
            << " of the previous period) from period " << periodic_from + 1
            << ", t = " << periodic_from * period << "\n";
      else
        out << "swimming: not periodic yet (<U> changed by more than "
            << tolerance << " between the last periods); run longer\n";
      if (periods.empty())
        return;
      const PeriodValues &v = periods.back();
      for (const auto &[name, value] : {std::make_pair("<U>", v.mean_U),
                                        std::make_pair("<E>", v.mean_E),
                                        std::make_pair("E_f", v.E_f),
                                        std::make_pair("eta", v.eta)})
        out << std::setprecision(6) << "result: swimming " << name
            << " last_period = " << value
            << " reference = none relative_error = none\n";
    }

    template class Swimming<2>;
    template class Swimming<3>;
  } // namespace Postprocess
} // namespace fdas

FDAS_REGISTER_POSTPROCESSOR(
  fdas::Postprocess::Swimming,
  "swimming",
  "swimming velocity U(t), |U|, distance swum, power P delivered to the fluid "
  "(Eq. 20); per actuation period <U>, <E>, E_f and efficiency eta (Eq. 21); "
  "when the motion became periodic")

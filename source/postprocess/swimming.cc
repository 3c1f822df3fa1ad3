#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fdas/core/input_error.h>
#include <fdas/core/simulator.h>
#include <fdas/postprocess/fluid_fields.h>
#include <fdas/postprocess/swimming.h>
#include <fdas/solid/diagnostics.h>

#include <cmath>
#include <iomanip>
#include <vector>

namespace fdas
{
  namespace Postprocess
  {
    namespace
    {
      /// What the swimming diagnostics need of the fluid.
      template <int dim>
      struct FluidIntegrals
      {
        /// Kinetic energy of the lab-frame velocity over the grid.
        double kinetic_energy = 0;
        /// Viscous dissipation (1/Re) int |omega|^2 (equal to 2/Re int D:D
        /// for a divergence-free field at rest or periodic on the faces).
        double dissipation = 0;
        /// The Lamb-vector force F_L = int omega x u.
        dealii::Tensor<1, dim> lamb;
      };

      /// The integrals over this rank's cells, summed over the ranks; omega
      /// and u are averaged to the cell centres for the Lamb vector. Row by
      /// row on the storage (every lattice has stride 1 along x): this runs
      /// at every statistics step of a swimmer.
      template <int dim>
      FluidIntegrals<dim>
      fluid_integrals(const Fluid::NavierStokesSolver<dim> &fluid)
      {
        const double h = fluid.grid().h(), hd = std::pow(h, dim), ih = 1 / h;
        FluidIntegrals<dim>  r;
        std::array<int, dim> lo, hi;
        double               ke = 0;
        for (unsigned int c = 0; c < dim; ++c)
          {
            unknowns<dim>(fluid, c, lo, hi);
            const auto   &L = fluid.lattice(c);
            const double *u = fluid.velocity(c).data();
            Fluid::for_rows<dim>(
              lo, hi, [&](const std::array<int, dim> &l, const int count) {
                const double *ur = u + L.index(l);
                for (int m = 0; m < count; ++m)
                  ke += ur[m] * ur[m];
              });
          }
        r.kinetic_energy = 0.5 * ke * hd;

        constexpr unsigned int             n_omega = (dim == 2 ? 1 : 3);
        double                             omega2  = 0;
        std::vector<double>                edge;
        std::array<std::vector<double>, 3> w; // omega at the cell centres
        std::array<std::vector<double>, 3> v; // u at the cell centres
        cells<dim>(fluid, lo, hi);
        Fluid::for_rows<dim>(
          lo, hi, [&](const std::array<int, dim> &l, const int count) {
            edge.resize(count);
            for (unsigned int k = 0; k < n_omega; ++k)
              {
                // omega_k = d u_j/d x_i - d u_i/d x_j on the edges along k
                // (fluid_fields.h), the four around the cell centre.
                const unsigned int i = (dim == 2 ? 0 : (k + 1) % 3),
                                   j = (dim == 2 ? 1 : (k + 2) % 3);
                const auto   &Li = fluid.lattice(i), &Lj = fluid.lattice(j);
                const double *ui         = fluid.velocity(i).data(),
                             *uj         = fluid.velocity(j).data();
                const std::ptrdiff_t sji = Lj.stride[i], sij = Li.stride[j];
                w[k].assign(count, 0.0);
                for (int a = 0; a < 2; ++a)
                  for (int b = 0; b < 2; ++b)
                    {
                      std::array<int, dim> e = l;
                      e[i] += a;
                      e[j] += b;
                      const double *pj = uj + Lj.index(e),
                                   *pi = ui + Li.index(e);
                      for (int m = 0; m < count; ++m)
                        edge[m] =
                          ((pj[m] - pj[m - sji]) - (pi[m] - pi[m - sij])) * ih;
                      if (a == 0 && b == 0)
                        for (int m = 0; m < count; ++m)
                          omega2 += edge[m] * edge[m];
                      for (int m = 0; m < count; ++m)
                        w[k][m] += 0.25 * edge[m];
                    }
              }
            for (unsigned int c = 0; c < dim; ++c)
              {
                const auto       &L  = fluid.lattice(c);
                const double     *p  = fluid.velocity(c).data() + L.index(l);
                const std::size_t sc = L.stride[c];
                v[c].resize(count);
                for (int m = 0; m < count; ++m)
                  v[c][m] = 0.5 * (p[m] + p[m + sc]);
              }
            // The Lamb vector omega x u (2D: omega = (0, 0, w)).
            for (int m = 0; m < count; ++m)
              if constexpr (dim == 2)
                {
                  r.lamb[0] -= w[0][m] * v[1][m];
                  r.lamb[1] += w[0][m] * v[0][m];
                }
              else
                {
                  r.lamb[0] += w[1][m] * v[2][m] - w[2][m] * v[1][m];
                  r.lamb[1] += w[2][m] * v[0][m] - w[0][m] * v[2][m];
                  r.lamb[2] += w[0][m] * v[1][m] - w[1][m] * v[0][m];
                }
          });
        const MPI_Comm comm = fluid.communicator();
        r.kinetic_energy = dealii::Utilities::MPI::sum(r.kinetic_energy, comm);
        r.dissipation    = dealii::Utilities::MPI::sum(omega2 * hd, comm) /
                        fluid.reynolds_number();
        for (unsigned int c = 0; c < dim; ++c)
          r.lamb[c] = dealii::Utilities::MPI::sum(r.lamb[c] * hd, comm);
        return r;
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
      prm.declare_entry("Reference area",
                        "1",
                        dealii::Patterns::Double(0),
                        "A of the coefficients C_d = <F> / (<U>^2 A / 2) and "
                        "C_w = -<F_L> / (<U>^2 A / 2): the body length L in "
                        "2D (per unit depth), L W for a plate in 3D.");
      prm.declare_entry(
        "Reference speed",
        "0",
        dealii::Patterns::Double(0),
        "A published |<U>| of the periodic state (e.g. the seed paper's 0.13 "
        "for its Fig. 4 beam): the '<U>' result line then gives it and the "
        "relative error of the last period's |<U>|; 0: none.");
    }


    template <int dim>
    void
    Swimming<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      body_name       = prm.get("Body");
      period          = prm.get_double("Period");
      tolerance       = prm.get_double("Periodic tolerance");
      area            = prm.get_double("Reference area");
      reference_speed = prm.get_double("Reference speed");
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
      // change by the difference between statistics rows; the net force on
      // the body and the Lamb-vector force.
      double                 P = 0;
      dealii::Tensor<1, dim> F, FL;
      if (const auto *fluid = sim.fluid())
        {
          const FluidIntegrals<dim> f = fluid_integrals(*fluid);
          P                           = f.dissipation +
              (have_row && t > t_last ?
                 (f.kinetic_energy - fluid_energy_last) / (t - t_last) :
                 0.);
          fluid_energy_last = f.kinetic_energy;
          for (const auto &b : sim.immersed_bodies())
            if (b->name() == solid.name())
              F = b->force();
          FL = f.lamb;
          stats.add_value("power", P);
          stats.add_value("dissipation", f.dissipation);
          stats.add_value("swim_force", F * d);
          stats.add_value("lamb_force", FL * d);
        }

      // Trapezoidal sums up to the period's end; a row past it closes the
      // period with the values interpolated to t = k T. Vectors are
      // integrated as vectors and projected on the period's own direction.
      Integrands q;
      q.E  = E;
      q.P  = P;
      q.F  = F;
      q.FL = FL;
      if (have_row)
        {
          const double t_end = (periods_done + 1) * period;
          if (t >= t_end - 1e-9 * period)
            {
              const double s  = (t_end - t_last) / (t - t_last);
              const auto   qe = q_last.interpolate(q, s);
              q_integral.add_trapezoid(q_last, qe, t_end - t_last);
              // The position at t = k T (linear between the rows).
              const dealii::Tensor<1, dim> xe    = x_last + s * (x - x_last);
              const dealii::Tensor<1, dim> moved = xe - x_period;
              const dealii::Tensor<1, dim> dk =
                fixed_direction || !(moved.norm() > 0) ? d :
                                                         moved / moved.norm();
              PeriodValues v;
              v.mean_U        = moved * dk / period;
              v.mean_E        = q_integral.E / period;
              v.E_f           = q_integral.P;
              const double Ek = 0.5 * mass * v.mean_U * v.mean_U;
              v.eta           = (v.E_f + Ek) > 0 ? Ek / (v.E_f + Ek) : 0;
              // C_d = <F> / (<U>^2 A / 2), C_w = -<F_L> / (<U>^2 A / 2).
              const double dynamic = 0.5 * v.mean_U * v.mean_U * area;
              v.C_d = dynamic > 0 ? q_integral.F * dk / period / dynamic : 0;
              v.C_w = dynamic > 0 ? -q_integral.FL * dk / period / dynamic : 0;
              periods.push_back(v);
              ++periods_done;
              x_period   = xe;
              q_integral = Integrands();
              q_integral.add_trapezoid(qe, q, t - t_end);
            }
          else
            q_integral.add_trapezoid(q_last, q, t - t_last);
        }
      have_row = true;
      x_last   = x;
      t_last   = t;
      q_last   = q;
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
            << ", eta = " << periods[k].eta << ", C_d = " << periods[k].C_d
            << ", C_w = " << periods[k].C_w << "\n";
      // Periodic from the first period after which every period's <U> is
      // within the tolerance of the one before (a transient may pause: a
      // single agreeing pair early on does not count).
      std::size_t first = periods.size();
      while (first >= 2 &&
             std::abs(periods[first - 1].mean_U - periods[first - 2].mean_U) <=
               tolerance * std::abs(periods[first - 1].mean_U))
        --first;
      const bool periodic = (first < periods.size());
      if (periodic)
        out << "swimming: periodic from period " << first
            << " (t = " << (first - 1) * period
            << "): <U> of consecutive periods " << first << " to "
            << periods.size() << " within " << tolerance << "\n";
      else
        out << "swimming: not periodic yet (<U> changed by more than "
            << tolerance << " between the last periods); run longer\n";
      if (periods.empty())
        return;
      const PeriodValues &v = periods.back();
      for (const auto &[name, value] : {std::make_pair("<U>", v.mean_U),
                                        std::make_pair("<E>", v.mean_E),
                                        std::make_pair("E_f", v.E_f),
                                        std::make_pair("C_d", v.C_d),
                                        std::make_pair("C_w", v.C_w),
                                        std::make_pair("eta", v.eta)})
        {
          out << std::setprecision(6) << "result: swimming " << name
              << " last_period = " << value;
          if (std::string(name) == "<U>" && reference_speed > 0)
            out << " reference = " << reference_speed << " relative_error = "
                << (std::abs(value) - reference_speed) / reference_speed
                << "\n";
          else
            out << " reference = none relative_error = none\n";
        }
    }

    template <int dim>
    void
    Swimming<dim>::save_checkpoint(OutputArchive &ar) const
    {
      ar &have_row &t_last &fluid_energy_last &q_last &q_integral &x_start
        &x_period &x_last &periods_done &periods;
    }


    template <int dim>
    void
    Swimming<dim>::load_checkpoint(const Simulator<dim> &, InputArchive &ar)
    {
      ar &have_row &t_last &fluid_energy_last &q_last &q_integral &x_start
        &x_period &x_last &periods_done &periods;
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

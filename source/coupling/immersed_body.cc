#include <deal.II/base/mpi.h>

#include <fdas/core/input_error.h>
#include <fdas/coupling/delta_kernel.h>
#include <fdas/coupling/immersed_body.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace fdas
{
  namespace Coupling
  {
    using namespace dealii;

    template <int dim>
    void
    ImmersedBody<dim>::declare_common_parameters(
      ParameterHandler  &prm,
      const std::string &default_name)
    {
      prm.declare_entry(
        "Name",
        default_name,
        Patterns::Anything(),
        "Label of the body in the statistics columns, e.g. drag(NAME), "
        "c_D(NAME).");
      prm.declare_entry(
        "Delta kernel",
        "default",
        Patterns::Selection("default|" +
                            PluginRegistry<DeltaKernel<dim>>::pattern_string()),
        "Kernel of this body's interpolation and spreading; 'default' takes "
        "'Coupling/Delta kernel'.");
      prm.declare_entry(
        "Forcing iterations",
        "1",
        Patterns::Integer(1, 50),
        "Direct-forcing corrections per time step (multi-direct forcing, Luo et "
        "al. 2007): each interpolates the corrected velocity again and adds "
        "(u_s - u(X))/dt to the multiplier. 1 is DESIGN.md step 3; more drive "
        "the slip of the current step towards zero (the accumulated multiplier "
        "already removes it in steady flow).");
      prm.declare_entry(
        "Reference velocity",
        "1",
        Patterns::Double(0),
        "U_ref of the force coefficients c = 2 F / (U_ref^2 L_ref) (density 1).");
      prm.declare_entry(
        "Reference length",
        "1",
        Patterns::Double(0),
        "L_ref of the force coefficients (the diameter for a cylinder; in 3D "
        "the projected area is U_ref-independent: use L_ref = D * span).");
      prm.declare_entry(
        "Force scale",
        "1",
        Patterns::Double(0),
        "Factor applied to the drag, lift and torque columns (e.g. rho U^2 L to "
        "report N/m); the coefficients are not scaled.");
    }


    template <int dim>
    void
    ImmersedBody<dim>::parse_common_parameters(ParameterHandler  &prm,
                                               const std::string &p)
    {
      path      = p;
      body_name = prm.get("Name");
      if (body_name.empty() ||
          body_name.find_first_of(" ()\t") != std::string::npos)
        throw InputError(
          path + "/Name",
          "must be non-empty without spaces or parentheses, got '" + body_name +
            "'");
      kernel_choice      = prm.get("Delta kernel");
      forcing_iterations = prm.get_integer("Forcing iterations");
      reference_velocity = prm.get_double("Reference velocity");
      reference_length   = prm.get_double("Reference length");
      the_force_scale    = prm.get_double("Force scale");
      if (!(reference_velocity > 0) || !(reference_length > 0))
        throw InputError(path + "/Reference velocity",
                         "reference velocity and length must be positive");
    }


    template <int dim>
    std::pair<std::string, std::string>
    ImmersedBody<dim>::kernel_and_parameter(
      const std::string &default_kernel) const
    {
      if (kernel_choice == "default" || kernel_choice.empty())
        return {default_kernel, "Coupling/Delta kernel"};
      return {kernel_choice, path + "/Delta kernel"};
    }


    template <int dim>
    void
    ImmersedBody<dim>::select_kernel(const std::string &default_kernel)
    {
      const auto [name, parameter] = kernel_and_parameter(default_kernel);
      kernel                       = name;
      exchange.select_kernel(kernel, parameter);
    }


    template <int dim>
    double
    ImmersedBody<dim>::kernel_reach(
      const Fluid::NavierStokesSolver<dim> &fluid) const
    {
      return 0.5 * exchange.kernel().support() * fluid.grid().h();
    }


    template <int dim>
    void
    ImmersedBody<dim>::check_inside_grid(
      const Fluid::NavierStokesSolver<dim> &fluid,
      const std::string                    &parameter) const
    {
      const double   reach = kernel_reach(fluid);
      const char    *axes  = "xyz";
      const MPI_Comm comm  = fluid.communicator();
      for (unsigned int a = 0; a < dim; ++a)
        {
          const double lo = fluid.grid().origin()[a],
                       hi = lo + fluid.grid().length(a);
          const bool periodic =
            fluid.boundary_type(2 * a) == Fluid::BoundaryType::periodic;
          double xmin = 1e300, xmax = -1e300;
          for (const auto &x : X)
            {
              xmin = std::min(xmin, x[a]);
              xmax = std::max(xmax, x[a]);
            }
          xmin = Utilities::MPI::min(xmin, comm);
          xmax = Utilities::MPI::max(xmax, comm);
          std::ostringstream s;
          s << std::setprecision(6);
          if (xmin < lo || xmax > hi)
            {
              s << "body '" << body_name << "' extends over [" << xmin << ", "
                << xmax << "] along " << axes[a] << ", outside the fluid grid ["
                << lo << ", " << hi << "]; move it into the grid (Fluid/Grid).";
              throw InputError(parameter, s.str());
            }
          if (!periodic && (xmin - lo < reach || hi - xmax < reach))
            {
              s << "body '" << body_name << "' extends over [" << xmin << ", "
                << xmax << "] along " << axes[a]
                << ", closer to the non-periodic boundary of the grid [" << lo
                << ", " << hi << "] than the support of the '" << kernel
                << "' kernel (" << reach
                << "); keep it at least that far from the faces " << axes[a]
                << "- and " << axes[a] << "+.";
              throw InputError(parameter, s.str());
            }
        }
    }


    template <int dim>
    double
    ImmersedBody<dim>::marker_density(
      const Fluid::NavierStokesSolver<dim> &fluid)
    {
      update_exchange(fluid, 0);
      const std::vector<double> ones(X.size(), 1.0);
      double                    density = 0;
      for (unsigned int c = 0; c < dim; ++c)
        {
          std::vector<double> field(fluid.velocity(c).size(), 0.0);
          exchange.spread(c, ones, JxW, field);
          for (const double f : field)
            density = std::max(density, f);
        }
      return Utilities::MPI::max(density, fluid.communicator());
    }


    template <int dim>
    void
    ImmersedBody<dim>::check_marker_density(
      const Fluid::NavierStokesSolver<dim> &fluid,
      const std::string                    &parameter,
      const std::string                    &advice)
    {
      density_at_setup = marker_density(fluid);
      if (density_at_setup >= 2)
        {
          std::ostringstream s;
          s << std::setprecision(3) << "the markers of body '" << body_name
            << "' crowd their weights onto the grid: the marker density "
               "max_x sum_m w_m delta_h(x - X_m) is "
            << density_at_setup
            << " (about 1 for markers at the grid spacing), and at 2 or more "
               "each direct-forcing correction overshoots the slip, which "
               "then grows step after step. "
            << advice;
          throw InputError(parameter, s.str());
        }
    }


    template <int dim>
    void
    ImmersedBody<dim>::set_markers(const Fluid::NavierStokesSolver<dim> &fluid,
                                   std::vector<Point<dim>> &&positions,
                                   std::vector<double>     &&weights)
    {
      AssertThrow(positions.size() == weights.size(), ExcInternalError());
      const bool resized = positions.size() != X.size();
      X                  = std::move(positions);
      JxW                = std::move(weights);
      if (resized)
        for (auto &l : lambda)
          l.assign(X.size(), 0.0);
      n_global_markers =
        Utilities::MPI::sum<std::size_t>(X.size(), fluid.communicator());
      exchange_current = false;
    }


    template <int dim>
    void
    ImmersedBody<dim>::move_markers(std::vector<Point<dim>> &&positions)
    {
      AssertThrow(positions.size() == X.size(), ExcInternalError());
      X                = std::move(positions);
      exchange_current = false;
    }


    template <int dim>
    void
    ImmersedBody<dim>::update_exchange(
      const Fluid::NavierStokesSolver<dim> &fluid,
      const unsigned int                    step)
    {
      // The weights depend on the markers and on the lattice, which moves
      // with a co-moving frame.
      if (exchange_current && exchange_origin == fluid.grid().origin())
        return;
      // The kernel support must stay inside the grid on non-periodic axes:
      // beyond a wall the spread force would land in ghost values that the
      // boundary conditions overwrite.
      const double        reach = kernel_reach(fluid);
      const MPI_Comm      comm  = fluid.communicator();
      std::vector<double> extent(2 * dim);
      for (unsigned int a = 0; a < dim; ++a)
        {
          extent[2 * a]     = 1e300;
          extent[2 * a + 1] = 1e300;
          for (const auto &x : X)
            {
              extent[2 * a]     = std::min(extent[2 * a], x[a]);
              extent[2 * a + 1] = std::min(extent[2 * a + 1], -x[a]);
            }
        }
      Utilities::MPI::min(extent, comm, extent);
      for (unsigned int a = 0; a < dim; ++a)
        if (fluid.boundary_type(2 * a) != Fluid::BoundaryType::periodic)
          {
            const double lo   = fluid.grid().origin()[a],
                         hi   = lo + fluid.grid().length(a);
            const double xmin = extent[2 * a], xmax = -extent[2 * a + 1];
            if (xmin - lo < reach || hi - xmax < reach)
              {
                std::ostringstream s;
                s << std::setprecision(6) << "body '" << body_name
                  << "' reached the boundary "
                  << "xyz"[a] << (xmin - lo < reach ? '-' : '+')
                  << " of the fluid grid: its markers span [" << xmin << ", "
                  << xmax << "] along "
                  << "xyz"[a] << ", and the kernel (" << reach
                  << ") must stay inside [" << lo << ", " << hi
                  << "]. Enlarge the fluid box, or check why the body moves "
                     "there (forces, time step).";
                throw NumericalError(step, fluid.time(), s.str());
              }
          }
      try
        {
          exchange.reinit(fluid, X);
        }
      catch (const ExceptionBase &e)
        {
          // A marker left the grid during the run: a numerical failure, not
          // an input error.
          std::string what = e.what();
          const auto  key  = what.find("marker");
          if (key != std::string::npos)
            what = what.substr(key);
          while (!what.empty() && (what.back() == '\n' || what.back() == ' '))
            what.pop_back();
          throw NumericalError(step,
                               fluid.time(),
                               "body '" + body_name +
                                 "' left the fluid grid: " + what);
        }
      exchange_current = true;
      exchange_origin  = fluid.grid().origin();
    }


    template <int dim>
    void
    ImmersedBody<dim>::spread_multiplier(Fluid::NavierStokesSolver<dim> &fluid,
                                         const unsigned int              step,
                                         const double                    dt)
    {
      update_markers(fluid, dt);
      update_exchange(fluid, step);
      for (unsigned int c = 0; c < dim; ++c)
        exchange.spread(c, lambda[c], JxW, fluid.body_force(c));
    }


    template <int dim>
    void
    ImmersedBody<dim>::correct(Fluid::NavierStokesSolver<dim> &fluid,
                               const unsigned int              step,
                               const double                    dt)
    {
      update_exchange(fluid, step);
      std::vector<Tensor<1, dim>> us;
      target_velocity(fluid, dt, us);

      std::vector<double> u_at_markers, slip(X.size());
      double              max_slip = 0;
      for (unsigned int c = 0; c < dim; ++c)
        {
          auto &u = fluid.velocity(c);
          for (unsigned int it = 0; it < forcing_iterations; ++it)
            {
              exchange.interpolate(c, u, u_at_markers);
              for (std::size_t m = 0; m < X.size(); ++m)
                {
                  slip[m] = us[m][c] - u_at_markers[m];
                  lambda[c][m] += slip[m] / dt;
                  if (it == 0)
                    max_slip = std::max(max_slip, std::abs(slip[m]));
                }
              // u += dt spread(delta_lambda) = spread(slip), straight into u.
              exchange.spread(c, slip, JxW, u);
            }
        }

      // Force and torque: this rank's sums, then all ranks'.
      const double        s      = inertia_scale();
      const Point<dim>    center = torque_center();
      std::vector<double> sums(2 * dim + 6, 0.0);
      for (std::size_t m = 0; m < X.size(); ++m)
        {
          Tensor<1, 3> r, l, v;
          for (unsigned int c = 0; c < dim; ++c)
            {
              r[c] = X[m][c] - center[c];
              l[c] = lambda[c][m];
              v[c] = us[m][c];
              sums[c] += lambda[c][m] * JxW[m];
              sums[dim + c] += us[m][c] * JxW[m] * s;
            }
          const Tensor<1, 3> lr = cross_product_3d(r, l) * JxW[m];
          const Tensor<1, 3> vr = cross_product_3d(r, v) * JxW[m] * s;
          for (unsigned int k = 0; k < 3; ++k)
            {
              sums[2 * dim + k] += lr[k];
              sums[2 * dim + 3 + k] += vr[k];
            }
        }
      const MPI_Comm comm = fluid.communicator();
      if (Utilities::MPI::n_mpi_processes(comm) > 1)
        {
          Utilities::MPI::sum(sums, comm, sums);
          max_slip = Utilities::MPI::max(max_slip, comm);
        }
      last_slip = max_slip;
      Tensor<1, dim> lambda_sum, momentum;
      Tensor<1, 3>   lambda_moment, angular;
      for (unsigned int c = 0; c < dim; ++c)
        lambda_sum[c] = sums[c], momentum[c] = sums[dim + c];
      for (unsigned int k = 0; k < 3; ++k)
        lambda_moment[k] = sums[2 * dim + k],
        angular[k]       = sums[2 * dim + 3 + k];
      if (!have_momentum)
        {
          momentum_old  = momentum;
          angular_old   = angular;
          have_momentum = true;
        }
      the_force    = -lambda_sum + (momentum - momentum_old) / dt;
      the_torque   = -lambda_moment + (angular - angular_old) / dt;
      momentum_old = momentum;
      angular_old  = angular;
    }


    template <int dim>
    void
    ImmersedBody<dim>::save_checkpoint(OutputArchive &ar) const
    {
      ar &X &JxW;
      for (const auto &l : lambda)
        ar &l;
      ar &n_global_markers &the_force &the_torque &momentum_old &angular_old
        &have_momentum &last_slip;
    }


    template <int dim>
    void
    ImmersedBody<dim>::load_checkpoint(InputArchive &ar)
    {
      const std::size_t n = X.size();
      ar &X            &JxW;
      for (auto &l : lambda)
        ar &l;
      ar &n_global_markers &the_force &the_torque &momentum_old &angular_old
        &have_momentum &last_slip;
      AssertThrow(X.size() == n && lambda[0].size() == n,
                  ExcMessage("checkpoint: body '" + body_name + "' has " +
                             std::to_string(X.size()) +
                             " markers on this rank in the checkpoint, " +
                             std::to_string(n) + " in the scene"));
      exchange_current = false;
    }


    template class ImmersedBody<2>;
    template class ImmersedBody<3>;
  } // namespace Coupling
} // namespace fdas

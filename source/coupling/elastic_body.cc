#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <fdas/core/input_error.h>
#include <fdas/coupling/elastic_body.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace fdas
{
  namespace Coupling
  {
    using namespace dealii;

    template <int dim>
    ElasticBody<dim>::ElasticBody(Solid::SolidBody<dim> &solid)
      : body(solid)
    {}


    template <int dim>
    void
    ElasticBody<dim>::declare_parameters(ParameterHandler  &prm,
                                         const std::string &default_name)
    {
      ImmersedBody<dim>::declare_common_parameters(prm, default_name);
      prm.declare_entry(
        "Fluid stress",
        "true",
        Patterns::Bool(),
        "Include the viscous stress of the fictitious fluid inside the solid, "
        "pulled back to the reference configuration, in the solid sub-problem "
        "(the seed paper's Eq. 13); false leaves it out (to measure its "
        "effect; it is 1/Re times the solid's strain rate). The term is "
        "explicit and anti-dissipative: see 'Fluid stress limit'.");
      prm.declare_entry(
        "Fluid stress limit",
        "0.4",
        Patterns::Double(0),
        "Bound on beta = nu dt / (rho_r h^2 + G dt^2) (nu = 1/Re, h the fluid "
        "grid spacing, G the smallest shear modulus) with 'Fluid stress = "
        "true': the explicit fictitious-fluid stress hands energy back to the "
        "solid; measured, every run up to beta = 0.44 was stable and stiff "
        "beams blew up from 0.5 on (doc/stability.md). A fixed step above the "
        "bound is an input error, "
        "a CFL-controlled step above it stops the run before it is taken; 0 "
        "disables the check.");
    }


    template <int dim>
    void
    ElasticBody<dim>::parse_parameters(ParameterHandler  &prm,
                                       const std::string &p)
    {
      this->parse_common_parameters(prm, p);
      solid_section      = p.substr(0, p.rfind('/'));
      with_fluid_stress  = prm.get_bool("Fluid stress");
      fluid_stress_limit = prm.get_double("Fluid stress limit");
    }


    template <int dim>
    MemoryBudget::Item
    ElasticBody<dim>::memory_item(const std::string &default_kernel) const
    {
      const auto [kernel_name, parameter] =
        this->kernel_and_parameter(default_kernel);
      const unsigned int width =
        PluginRegistry<DeltaKernel<dim>>::create(kernel_name, parameter)
          ->support();
      const double cells = double(body.expected_n_cells()) /
                           Utilities::MPI::n_mpi_processes(body.communicator());
      // Per marker and lattice: dim x width offsets and weights (16 bytes
      // each), plus position, weight, multiplier and exchange (about 100
      // bytes). Vertices per cell: 1.2 (2D) and 1.5 (3D) for thin bodies.
      const double lattice = dim * width * 16.;
      const double vertices =
        cells * (dim == 2 ? 1.2 : 1.5) * (dim * lattice + 100);
      const double gauss =
        with_fluid_stress ?
          cells * (1 << dim) * ((dim + 1 + dim * dim) * lattice + 100) :
          0;
      return {"coupling '" + this->name() + "'",
              solid_section + "/Geometry",
              "the coupling of the solid's " +
                std::to_string(std::size_t(cells)) + " cells (on this rank)",
              "use fewer solid cells, a narrower 'Delta kernel', or 'Fluid "
              "stress = false' in " +
                this->path,
              vertices + gauss};
    }


    template <int dim>
    double
    ElasticBody<dim>::fluid_stress_number(
      const Fluid::NavierStokesSolver<dim> &fluid,
      const double                          dt) const
    {
      const double h = fluid.grid().h(), nu = 1. / fluid.reynolds_number();
      return nu * dt /
             (body.density_ratio() * h * h + min_shear_modulus * dt * dt);
    }


    template <int dim>
    std::string
    ElasticBody<dim>::fluid_stress_diagnosis(
      const Fluid::NavierStokesSolver<dim> &fluid,
      const double                          dt) const
    {
      const double beta = fluid_stress_number(fluid, dt);
      if (!with_fluid_stress || fluid_stress_limit == 0 ||
          beta <= fluid_stress_limit)
        return "";
      // beta <= limit for dt <= dt_1 or dt >= dt_2, the roots of
      // limit (rho_r h^2 + G dt^2) = nu dt.
      const double h = fluid.grid().h(), nu = 1. / fluid.reynolds_number();
      const double c = fluid_stress_limit * body.density_ratio() * h * h,
                   a = fluid_stress_limit * min_shear_modulus;
      const double       root = std::sqrt(std::max(0.0, nu * nu - 4 * a * c));
      const double       dt_1 = 2 * c / (nu + root);
      std::ostringstream s;
      s << std::setprecision(4)
        << "the fictitious fluid's viscous stress in the solid sub-problem is "
           "explicit and anti-dissipative, and with nu = 1/Re = "
        << nu << ", dt = " << dt << ", fluid grid spacing h = " << h
        << ", rho_r = " << body.density_ratio()
        << " and smallest shear modulus G = " << min_shear_modulus
        << " its stability number beta = nu dt / (rho_r h^2 + G dt^2) = "
        << beta << " exceeds 'Solid/Immersed body/Fluid stress limit' = "
        << fluid_stress_limit
        << " (stiff beams blew up from 0.5 on, doc/stability.md). Set "
           "'Solid/Immersed body/Fluid stress = false' (the term is 1/Re times "
           "the solid's strain rate), or keep the step below "
        << dt_1;
      if (a > 0)
        s << " or above " << (nu + root) / (2 * a)
          << " (where the solid's stiffness G dt^2 dominates, a smaller step "
             "makes it worse)";
      s << '.';
      return s.str();
    }


    template <int dim>
    void
    ElasticBody<dim>::setup(const Fluid::NavierStokesSolver<dim> &fluid,
                            const std::string &default_kernel)
    {
      this->select_kernel(default_kernel);
      gauss_exchange.select_kernel(this->kernel, this->path + "/Delta kernel");
      if (body.time_integrator().scheme() !=
          Solid::TimeIntegrator::Scheme::implicit)
        throw InputError(
          solid_section + "/Time integrator",
          "a solid in the fluid is advanced by the coupled scheme of the seed "
          "paper (Eq. 13), whose inertia is the implicit one; set "
          "'Time integrator = implicit' (got '" +
            body.integrator_name() + "')");
      // Markers farther apart than 2 h let fluid through between them, and so
      // do markers as far apart as the kernel's support: the grid points
      // midway get no weight from either (the linear hat at exactly 2 h: the
      // FSI2 bar with two cells across blew up within 100 steps). The
      // tolerance absorbs round-off in the vertex coordinates (0.1 = 2.0 -
      // 1.9).
      const double h = fluid.grid().h(), edge = body.maximal_edge_length(),
                   support = 2 * this->kernel_reach(fluid);
      if (edge > 2 * h * (1 + 1e-10) || edge >= support * (1 - 1e-10))
        {
          const bool         gap = edge <= 2 * h * (1 + 1e-10);
          std::ostringstream s;
          s << std::setprecision(4) << "the solid's longest cell edge (" << edge
            << ") is "
            << (gap ? "as long as the support of the '" + this->kernel +
                        "' kernel, 2 h with the fluid grid spacing h = " :
                      "more than twice the fluid grid spacing h = ")
            << h
            << (gap ? ": the grid points midway between two of its vertices, "
                      "the markers of the multiplier, get no weight from "
                      "either, and fluid passes between them. Refine the "
                      "solid mesh to cells shorter than " :
                      ": its vertices, the markers of the multiplier, are so "
                      "far apart that fluid passes between them. Refine the "
                      "solid mesh to cells of at most ")
            << std::min(2 * h, support)
            << (gap ? ", use a coarser fluid grid ('Fluid/Grid/Cells along "
                      "x') or a kernel of wider support ('Coupling/Delta "
                      "kernel = smoothed 2-point')." :
                      " or use a coarser fluid grid ('Fluid/Grid/Cells along "
                      "x').");
          throw InputError(solid_section + "/Geometry", s.str());
        }
      std::vector<Point<dim>> x;
      std::vector<double>     w;
      body.vertex_positions(x);
      body.vertex_weights(w);
      this->set_markers(fluid, std::move(x), std::move(w));
      this->check_inside_grid(fluid, solid_section + "/Geometry");
      // A 2D vertex carries (edge / h)^2 of the grid's weight: cells more
      // than about 1.4 h (2D) or 1.26 h (3D) long over-correct.
      std::ostringstream advice;
      advice << std::setprecision(4) << "The solid's longest cell edge is "
             << body.maximal_edge_length() << " against the fluid grid spacing "
             << h
             << "; refine the solid mesh to cells of about h or less, or "
                "choose a wider kernel ('"
             << this->path
             << "/Delta kernel', "
                "e.g. 'smoothed 2-point').";
      this->check_marker_density(fluid,
                                 solid_section + "/Geometry",
                                 advice.str());
      center = Point<dim>(body.center_of_mass());
      body.set_step_hook(this);

      // The softest material of the mesh bounds the stability number of the
      // explicit fictitious-fluid stress (fluid_stress_number()).
      min_shear_modulus = std::numeric_limits<double>::max();
      for (const auto &cell : body.get_dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
          min_shear_modulus =
            std::min(min_shear_modulus,
                     body.material_model().shear_modulus(cell->material_id()));
      min_shear_modulus =
        Utilities::MPI::min(min_shear_modulus, fluid.communicator());
      if (fluid.cfl_number() == 0)
        {
          const std::string why =
            fluid_stress_diagnosis(fluid, fluid.maximum_time_step());
          if (!why.empty())
            throw InputError(this->path + "/Fluid stress", why);
        }
    }


    template <int dim>
    void
    ElasticBody<dim>::update_markers(const Fluid::NavierStokesSolver<dim> &,
                                     const double dt)
    {
      // The markers of the whole step sit at the predicted midpoint
      // x^n + dt/2 v^n (the seed paper: x^n), with the weights of the
      // current volume w^n. There the chord velocity (x^(n+1) - x^n)/dt of an
      // incompressible motion is divergence-free to O(dt^2); at x^n it
      // compresses at O(dt) (-omega^2 dt for a rotation), a slip that the
      // incompressible fluid cannot take up, so the multiplier would
      // accumulate it step after step and squeeze the solid (a spinning disk
      // slowed by 3 % in 2 time units, faster at smaller dt).
      std::vector<Point<dim>>     x;
      std::vector<Tensor<1, dim>> v;
      body.vertex_positions(x);
      body.vertex_velocities(v);
      for (std::size_t m = 0; m < x.size(); ++m)
        x[m] += 0.5 * dt * v[m];
      body.vertex_weights(this->JxW);
      this->move_markers(std::move(x));
      center = Point<dim>(body.center_of_mass());
    }


    template <int dim>
    void
    ElasticBody<dim>::advance(const Fluid::NavierStokesSolver<dim> &fluid,
                              const unsigned int                    step,
                              const double                          dt)
    {
      // A CFL-controlled step may leave the stable range of the explicit
      // fictitious-fluid stress (a fixed one was checked in setup()).
      const std::string why = fluid_stress_diagnosis(fluid, dt);
      if (!why.empty())
        throw NumericalError(step,
                             fluid.time(),
                             "body '" + this->body_name + "': " + why);
      step_fluid  = &fluid;
      step_number = step;
      try
        {
          body.advance(step, fluid.time(), dt);
        }
      catch (const NumericalError &e)
        {
          step_fluid = nullptr;
          throw NumericalError(step,
                               fluid.time(),
                               "the solid sub-problem of body '" +
                                 this->body_name + "': " + e.description());
        }
      step_fluid = nullptr;
    }


    template <int dim>
    void
    ElasticBody<dim>::add_step_terms(const Solid::SolidBody<dim> &solid,
                                     const double,
                                     const double      dt,
                                     Solid::StepTerms &terms)
    {
      AssertThrow(step_fluid != nullptr,
                  ExcMessage("ElasticBody: the solid stepped outside of the "
                             "coupled step"));
      Timer                                 timer;
      const Fluid::NavierStokesSolver<dim> &fluid = *step_fluid;
      // Eq. 13: inertia rho_r/dt^2 about x^n; u*/dt takes the place of the
      // predictor's v^n. The inertia and the vertex terms use the trapezoidal
      // rule of the multiplier: with the consistent mass instead, a multiplier
      // that alternates between neighbouring vertices (which the spreading
      // does not see) grows by up to (1 - M^-1 W) ~ -8 per step in a soft body
      // (doc/method.md, "Coupled scheme").
      terms.inertia_coefficient = 1. / (dt * dt);
      terms.predictor           = solid.displacement();
      // Newton starts from the extrapolation x^n + dt v^n (the predictor of
      // the inertia stays x^n).
      terms.initial_guess = solid.displacement();
      terms.initial_guess.add(dt, solid.velocity());
      terms.lumped_inertia = true;
      terms.load           = 0;

      // At the vertices (the markers, update_markers()): W0 [u*/dt + (rho_r -
      // 1)(v^n/dt + Fr g)] - w^n lambda^n (W0 the reference masses, w^n the
      // current weights).
      this->update_exchange(fluid, step_number);
      std::array<const std::vector<double> *, dim> u;
      for (unsigned int c = 0; c < dim; ++c)
        u[c] = &fluid.velocity(c);
      std::array<std::vector<double>, dim> u_star;
      this->exchange.interpolate_vector(u, u_star);
      std::vector<double>         masses;
      std::vector<Tensor<1, dim>> v;
      solid.vertex_masses(masses);
      solid.vertex_velocities(v);
      const double          excess = solid.density_ratio() - 1;
      const Tensor<1, dim> &g      = solid.gravity_acceleration();
      const auto           &dofs   = solid.owned_vertex_dofs();
      for (std::size_t m = 0; m < dofs.size(); ++m)
        for (unsigned int c = 0; c < dim; ++c)
          terms.load[dofs[m][c]] +=
            masses[m] * (u_star[c][m] / dt + excess * (v[m][c] / dt + g[c])) -
            this->lambda[c][m] * this->JxW[m];
      terms.load.compress(VectorOperation::add);

      // The fictitious fluid's viscous stress at the Gauss points of x^n.
      if (with_fluid_stress)
        {
          std::vector<Point<dim>>     x;
          std::vector<Tensor<2, dim>> F;
          solid.gauss_point_state(x, F);
          gauss_exchange.reinit(fluid, x, true);
          std::array<std::array<std::vector<double>, dim>, dim> gradient;
          gauss_exchange.interpolate_gradient(u, gradient);
          // J sigma_f F^-T: the viscous stress as a first Piola stress.
          const double                nu = 1. / fluid.reynolds_number();
          std::vector<Tensor<2, dim>> S(x.size());
          for (std::size_t q = 0; q < x.size(); ++q)
            {
              Tensor<2, dim> grad;
              for (unsigned int c = 0; c < dim; ++c)
                for (unsigned int d = 0; d < dim; ++d)
                  grad[c][d] = gradient[c][d][q];
              const Tensor<2, dim> sigma = nu * (grad + transpose(grad));
              S[q] = determinant(F[q]) * sigma * transpose(invert(F[q]));
            }
          solid.add_gauss_point_load({}, S, terms.load);
        }
      terms_time += timer.wall_time();
    }


    template <int dim>
    void
    ElasticBody<dim>::target_velocity(const Fluid::NavierStokesSolver<dim> &,
                                      const double,
                                      std::vector<Tensor<1, dim>> &us) const
    {
      // (x^(n+1) - x^n)/dt: the implicit scheme's v^(n+1).
      body.vertex_velocities(us);
    }


    template <int dim>
    Point<dim>
    ElasticBody<dim>::torque_center() const
    {
      return center;
    }


    template <int dim>
    std::string
    ElasticBody<dim>::description() const
    {
      std::ostringstream s;
      s << std::setprecision(4) << "elastic body '" << this->body_name
        << "': " << this->n_markers()
        << " vertex markers (trapezoidal), kernel '" << this->kernel
        << "', density ratio " << body.density_ratio() << ", longest cell edge "
        << body.maximal_edge_length() << ", marker density "
        << this->density_at_setup
        << (with_fluid_stress ? ", fictitious-fluid stress on" :
                                ", fictitious-fluid stress off");
      return s.str();
    }


    template <int dim>
    void
    ElasticBody<dim>::save_checkpoint(OutputArchive &ar) const
    {
      ImmersedBody<dim>::save_checkpoint(ar);
      ar &center;
    }


    template <int dim>
    void
    ElasticBody<dim>::load_checkpoint(InputArchive &ar)
    {
      ImmersedBody<dim>::load_checkpoint(ar);
      ar &center;
    }


    template class ElasticBody<2>;
    template class ElasticBody<3>;
  } // namespace Coupling
} // namespace fdas

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <fdas/core/input_error.h>
#include <fdas/coupling/elastic_body.h>

#include <iomanip>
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
    ElasticBody<dim>::declare_parameters(ParameterHandler &prm)
    {
      ImmersedBody<dim>::declare_common_parameters(prm, "solid");
      prm.declare_entry(
        "Fluid stress",
        "true",
        Patterns::Bool(),
        "Include the viscous stress of the fictitious fluid inside the solid, "
        "pulled back to the reference configuration, in the solid sub-problem "
        "(the seed paper's Eq. 13); false leaves it out (to measure its "
        "effect; it is 1/Re times the solid's strain rate).");
    }


    template <int dim>
    void
    ElasticBody<dim>::parse_parameters(ParameterHandler  &prm,
                                       const std::string &p)
    {
      this->parse_common_parameters(prm, p);
      with_fluid_stress = prm.get_bool("Fluid stress");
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
          "Solid/Time integrator",
          "a solid in the fluid is advanced by the coupled scheme of the seed "
          "paper (Eq. 13), whose inertia is the implicit one; set "
          "'Time integrator = implicit' (got '" +
            body.integrator_name() + "')");
      // Markers farther apart than 2 h let fluid through between them.
      const double h = fluid.grid().h();
      if (body.maximal_edge_length() > 2 * h)
        {
          std::ostringstream s;
          s << std::setprecision(4) << "the solid's longest cell edge ("
            << body.maximal_edge_length()
            << ") is more than twice the fluid grid spacing h = " << h
            << ": its vertices, the markers of the multiplier, are so far "
               "apart that fluid passes between them. Refine the solid mesh "
               "to cells of at most "
            << 2 * h
            << " or refine the fluid grid ('Fluid/Grid/Cells along x').";
          throw InputError("Solid/Geometry", s.str());
        }
      std::vector<Point<dim>> x;
      std::vector<double>     w;
      body.vertex_positions(x);
      body.vertex_weights(w);
      this->set_markers(fluid, std::move(x), std::move(w));
      this->check_inside_grid(fluid, "Solid/Geometry");
      // A 2D vertex carries (edge / h)^2 of the grid's weight: cells more
      // than about 1.4 h (2D) or 1.26 h (3D) long over-correct.
      std::ostringstream advice;
      advice << std::setprecision(4) << "The solid's longest cell edge is "
             << body.maximal_edge_length() << " against the fluid grid spacing "
             << h
             << "; refine the solid mesh to cells of about h or less, or "
                "choose a wider kernel ('Solid/Immersed body/Delta kernel', "
                "e.g. 'smoothed 2-point').";
      this->check_marker_density(fluid, "Solid/Geometry", advice.str());
      center = Point<dim>(body.center_of_mass());
      body.set_step_hook(this);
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


    template class ElasticBody<2>;
    template class ElasticBody<3>;
  } // namespace Coupling
} // namespace fdas

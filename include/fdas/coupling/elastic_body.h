#ifndef fdas_coupling_elastic_body_h
#define fdas_coupling_elastic_body_h

#include <deal.II/base/parameter_handler.h>

#include <fdas/coupling/immersed_body.h>
#include <fdas/coupling/marker_exchange.h>
#include <fdas/solid/solid_body.h>
#include <fdas/solid/step_hook.h>

#include <string>
#include <vector>

namespace fdas
{
  namespace Coupling
  {
    /**
     * The elastic solid immersed in the fluid: the seed paper's fictitious
     * domain scheme (Sec. 2.2.2; doc/method.md, "Coupled scheme"). The
     * markers of the multiplier are the solid's vertices with their
     * trapezoidal weights w^n in the current configuration. One step:
     *   advance(): the solid sub-problem, Eq. 13, with the implicit scheme,
     *     every term but the stress by the trapezoidal rule of the multiplier
     *     (W0 the lumped reference mass):
     *       rho_r W0 (x^(n+1) - x^n)/dt^2 + f_int(x^(n+1)) =
     *         W0 u*(X)/dt + (rho_r - 1) W0 (v^n/dt + Fr g)
     *         - w^n lambda^n + int J sigma_f F^-T : grad_0 v,
     *     u* interpolated at the markers X, sigma_f = (1/Re)(grad u* + grad
     *     u*^T) the viscous stress of the fictitious fluid at the Gauss points
     *     of x^n, pulled back as a first Piola stress (the paper writes
     *     F^-1 sigma, the same for J = 1); the paper's (rho_r - 1)(x^n -
     *     x^(n-1))/dt^2 is (rho_r - 1) v^n/dt, valid when dt changes;
     *   correct(): Eqs. 15-16 at the same markers, u_s = (x^(n+1) - x^n)/dt.
     * The markers sit at the predicted midpoint X = x^n + dt/2 v^n instead of
     * the paper's x^n (see update_markers()). Held vertices (clamped) have
     * u_s = 0 and hold the fluid like a rigid body's markers.
     */
    template <int dim>
    class ElasticBody : public ImmersedBody<dim>, private Solid::StepHook<dim>
    {
    public:
      /// Wraps @p solid (which must outlive this object).
      explicit ElasticBody(Solid::SolidBody<dim> &solid);

      /// Declares the subsection "Immersed body" entries (current
      /// subsection); @p default_name is the default of 'Name'.
      static void
      declare_parameters(dealii::ParameterHandler &prm,
                         const std::string        &default_name = "solid");

      /// Reads them; @p path names the subsection in errors.
      void
      parse_parameters(dealii::ParameterHandler &prm, const std::string &path);

      /**
       * Checks the solid against the grid (inside it, away from non-periodic
       * faces, vertex spacing at most 2 h and shorter than the kernel's
       * support: InputError naming both spacings)
       * and, for a fixed step, the fictitious-fluid stress against 'Fluid
       * stress limit' (InputError naming 'Fluid stress'), and installs the
       * coupling terms as the solid's step hook. The solid must be set up and
       * use the implicit time integrator.
       */
      void
      setup(const Fluid::NavierStokesSolver<dim> &fluid,
            const std::string                    &default_kernel) override;

      /**
       * This body's item of the scene's memory check (MemoryBudget), before
       * setup(): the kernel weights of its markers (the solid's vertices; with
       * 'Fluid stress' also its Gauss points, with the pressure and the
       * velocity gradient) on this rank's share of the solid's predicted
       * cells, with @p default_kernel where the body's 'Delta kernel' is
       * 'default'.
       */
      MemoryBudget::Item
      memory_item(const std::string &default_kernel) const;

      /// The solid sub-problem (Eq. 13) with u* in @p fluid; a step whose
      /// fictitious-fluid stress exceeds its limit stops before it is taken.
      void
      advance(const Fluid::NavierStokesSolver<dim> &fluid,
              const unsigned int                    step,
              const double                          dt) override;

      /// One line describing the body.
      std::string
      description() const override;

      /// The solid's centre-of-mass velocity (mass-weighted, all ranks).
      dealii::Tensor<1, dim>
      center_of_mass_velocity(const double) const override
      {
        return body.center_of_mass_velocity();
      }

      /// Coupling timing of both marker sets (vertices and Gauss points).
      typename MarkerExchange<dim>::Timing
      coupling_timing() const override
      {
        auto        t = ImmersedBody<dim>::coupling_timing();
        const auto &g = gauss_exchange.timing();
        t.reinit += g.reinit;
        t.interpolation += g.interpolation;
        t.spreading += g.spreading;
        t.n_reinit += g.n_reinit;
        t.n_interpolation += g.n_interpolation;
        t.n_spreading += g.n_spreading;
        return t;
      }

      /// Wall time spent assembling the coupling terms of Eq. 13 (the step
      /// hook: interpolation at vertices and Gauss points, loads) so far.
      double
      step_terms_time() const
      {
        return terms_time;
      }

      /// The wrapped solid.
      const Solid::SolidBody<dim> &
      solid() const
      {
        return body;
      }

      /**
       * The stability number beta = nu dt / (rho_r h^2 + G dt^2) of the
       * explicit fictitious-fluid stress for a step @p dt (nu = 1/Re, h the
       * fluid grid spacing, G the smallest shear modulus of the solid);
       * measured stable up to 0.44, unstable from 0.5 on (doc/stability.md).
       */
      double
      fluid_stress_number(const Fluid::NavierStokesSolver<dim> &fluid,
                          const double                          dt) const;

      /// Adds the torque centre (it moves with the body).
      void
      save_checkpoint(OutputArchive &ar) const override;

      /// Reads it back.
      void
      load_checkpoint(InputArchive &ar) override;

    protected:
      void
      update_markers(const Fluid::NavierStokesSolver<dim> &fluid,
                     const double                          dt) override;

      void
      target_velocity(const Fluid::NavierStokesSolver<dim> &fluid,
                      const double                          dt,
                      std::vector<dealii::Tensor<1, dim>>  &us) const override;

      dealii::Point<dim>
      torque_center() const override;

    private:
      void
      add_step_terms(const Solid::SolidBody<dim> &solid,
                     const double                 t_new,
                     const double                 dt,
                     Solid::StepTerms            &terms) override;

      /// Empty if beta(@p dt) is within 'Fluid stress limit', else why not
      /// and the steps that keep it (for InputError and NumericalError).
      std::string
      fluid_stress_diagnosis(const Fluid::NavierStokesSolver<dim> &fluid,
                             const double                          dt) const;

      Solid::SolidBody<dim> &body;
      bool                   with_fluid_stress  = true;
      double                 fluid_stress_limit = 0.4;
      double                 min_shear_modulus  = 0;
      /// The solid's subsection ("Solid", "Solid 2", ...) for error messages.
      std::string                           solid_section = "Solid";
      MarkerExchange<dim>                   gauss_exchange;
      const Fluid::NavierStokesSolver<dim> *step_fluid  = nullptr;
      unsigned int                          step_number = 0;
      double                                terms_time  = 0;
      dealii::Point<dim>                    center;
    };
  } // namespace Coupling
} // namespace fdas

#endif

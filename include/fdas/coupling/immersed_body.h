#ifndef fdas_coupling_immersed_body_h
#define fdas_coupling_immersed_body_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <fdas/coupling/marker_exchange.h>
#include <fdas/fluid/navier_stokes_solver.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace fdas
{
  namespace Coupling
  {
    /**
     * A body immersed in the fluid and held to its velocity by the
     * direct-forcing multiplier lambda (DESIGN.md, "One time step"; the seed
     * paper's Eqs. 9, 14-16). The step driver calls, for every body and in
     * this order:
     *   1. spread_multiplier(): before the fluid predictor, the body places
     *      its markers for the step (update_markers()) and adds the spread
     *      lambda^n to the fluid's body force;
     *   2. advance(): after the predictor (the fluid holds u*), the body
     *      moves to t^(n+1): the solid sub-problem of an elastic body, the
     *      prescribed motion of a rigid one;
     *   3. correct(): the multiplier sub-problem at the markers,
     *      delta_lambda = (u_s - u*(X))/dt, lambda += delta_lambda,
     *      u^(n+1) = u* + dt spread(delta_lambda), and the force and torque
     *      of the fluid on the body,
     *        F = -sum_m lambda_m w_m + d/dt (s sum_m u_s,m w_m),
     *      the discrete F = -int_B lambda + d/dt int_B u (s = V / sum w, 1
     *      for markers that fill the body).
     * Markers are distributed: each rank holds its own (MarkerExchange sends
     * them to the fluid slabs their kernel touches); forces are summed over
     * the ranks.
     */
    template <int dim>
    class ImmersedBody
    {
    public:
      virtual ~ImmersedBody() = default;

      /**
       * Declares the entries every body has in the current subsection: Name,
       * Delta kernel, Forcing iterations, Reference velocity, Reference
       * length, Force scale.
       */
      static void
      declare_common_parameters(dealii::ParameterHandler &prm,
                                const std::string        &default_name);

      /// Reads them; @p path (e.g. "Rigid bodies/Body 1") names them in
      /// errors.
      void
      parse_common_parameters(dealii::ParameterHandler &prm,
                              const std::string        &path);

      /**
       * Builds the markers and checks them against the grid (InputError
       * before any work). @p default_kernel: 'Coupling/Delta kernel', used
       * if the body's own 'Delta kernel' is 'default'.
       */
      virtual void
      setup(const Fluid::NavierStokesSolver<dim> &fluid,
            const std::string                    &default_kernel) = 0;

      /// Step 1 of a step of size @p dt: adds the spread lambda^n to the
      /// fluid's body force.
      void
      spread_multiplier(Fluid::NavierStokesSolver<dim> &fluid,
                        const unsigned int              step,
                        const double                    dt);

      /// Step 2: moves the body to t^(n+1) = fluid.time() (u* in the fluid).
      virtual void
      advance(const Fluid::NavierStokesSolver<dim> &fluid,
              const unsigned int                    step,
              const double                          dt) = 0;

      /// Step 3: the direct-forcing correction of u and lambda, the force.
      /// The caller refills the fluid's ghosts once after all bodies.
      void
      correct(Fluid::NavierStokesSolver<dim> &fluid,
              const unsigned int              step,
              const double                    dt);

      /// One line describing the body (terminal header).
      virtual std::string
      description() const = 0;

      /// Velocity of the body's centre of mass at time @p t (the current
      /// state); a co-moving frame that follows the body takes it (Eq. 12).
      virtual dealii::Tensor<1, dim>
      center_of_mass_velocity(const double t) const = 0;

      /// Name used in the statistics columns.
      const std::string &
      name() const
      {
        return body_name;
      }

      /// Force of the fluid on the body (of the last correct()).
      const dealii::Tensor<1, dim> &
      force() const
      {
        return the_force;
      }

      /// Torque about torque_center() (z component in 2D; 3 components in
      /// 3D).
      const dealii::Tensor<1, 3> &
      torque() const
      {
        return the_torque;
      }

      /// Largest |u* (X) - u_s| at the markers in the last correct().
      double
      slip() const
      {
        return last_slip;
      }

      /// Force coefficient 2 F / (U_ref^2 L_ref).
      double
      coefficient_scale() const
      {
        return 2.0 /
               (reference_velocity * reference_velocity * reference_length);
      }

      /// Factor applied to force and torque columns (dimensional output).
      double
      force_scale() const
      {
        return the_force_scale;
      }

      /// This rank's markers (positions where the multiplier acts).
      const std::vector<dealii::Point<dim>> &
      markers() const
      {
        return X;
      }

      /// Their weights.
      const std::vector<double> &
      weights() const
      {
        return JxW;
      }

      /// The multiplier at this rank's markers, per component.
      const std::array<std::vector<double>, dim> &
      multiplier() const
      {
        return lambda;
      }

      /// Markers of all ranks.
      std::size_t
      n_markers() const
      {
        return n_global_markers;
      }

      /// Writes the body's state for a checkpoint: markers, multiplier, the
      /// momentum the force's time derivative needs (derived classes add
      /// theirs).
      virtual void
      save_checkpoint(OutputArchive &ar) const;

      /// Reads it back (the kernel weights are recomputed on first use).
      virtual void
      load_checkpoint(InputArchive &ar);

      /// Wall time and calls of the marker exchange (reinit), interpolation
      /// and spreading of all this body's markers so far.
      virtual typename MarkerExchange<dim>::Timing
      coupling_timing() const
      {
        return exchange.timing();
      }

    protected:
      /// Places the markers for a step of size dt (default: they stay).
      virtual void
      update_markers(const Fluid::NavierStokesSolver<dim> &, const double)
      {}

      /// The markers' target velocities u_s at t^(n+1).
      virtual void
      target_velocity(const Fluid::NavierStokesSolver<dim> &fluid,
                      const double                          dt,
                      std::vector<dealii::Tensor<1, dim>>  &us) const = 0;

      /// The point the torque is taken about.
      virtual dealii::Point<dim>
      torque_center() const = 0;

      /// s = V / sum of the weights (1 for markers that fill the body).
      virtual double
      inertia_scale() const
      {
        return 1;
      }

      /// New markers and weights; lambda is reset to zero if their number
      /// changes. Collective.
      void
      set_markers(const Fluid::NavierStokesSolver<dim> &fluid,
                  std::vector<dealii::Point<dim>>     &&positions,
                  std::vector<double>                 &&weights);

      /// Moves the markers (same number and weights).
      void
      move_markers(std::vector<dealii::Point<dim>> &&positions);

      /// Resolves 'Delta kernel = default' and selects it.
      void
      select_kernel(const std::string &default_kernel);

      /// The kernel this body uses ('Delta kernel', or @p default_kernel
      /// where that is 'default') and the parameter that names it, for
      /// errors.
      std::pair<std::string, std::string>
      kernel_and_parameter(const std::string &default_kernel) const;

      /// The kernel reach, half its support in grid spacings times h.
      double
      kernel_reach(const Fluid::NavierStokesSolver<dim> &fluid) const;

      /**
       * The largest marker density max_x sum_m JxW_m delta_h(x - X_m) over the
       * velocity lattices (collective): about 1 where markers fill the body at
       * the grid spacing. One direct-forcing correction multiplies the slip
       * by 1 - J S W, whose largest eigenvalue is bounded by this density:
       * at 2 or more the correction overshoots and the slip grows step after
       * step (markers 1.7 h apart in 2D: 2.8).
       */
      double
      marker_density(const Fluid::NavierStokesSolver<dim> &fluid);

      /**
       * InputError naming @p parameter if marker_density() is 2 or more, with
       * @p advice on how to space the markers closer.
       */
      void
      check_marker_density(const Fluid::NavierStokesSolver<dim> &fluid,
                           const std::string                    &parameter,
                           const std::string                    &advice);

      /**
       * InputError naming @p parameter if any marker (all ranks) lies outside
       * the grid or closer to a non-periodic face than the kernel reach.
       */
      void
      check_inside_grid(const Fluid::NavierStokesSolver<dim> &fluid,
                        const std::string                    &parameter) const;

      std::string  path, body_name, kernel_choice, kernel;
      double       reference_velocity = 1, reference_length = 1;
      double       the_force_scale    = 1;
      unsigned int forcing_iterations = 1;
      /// marker_density() at setup (0 before).
      double density_at_setup = 0;

      std::vector<dealii::Point<dim>>      X;
      std::vector<double>                  JxW;
      std::array<std::vector<double>, dim> lambda;
      std::size_t                          n_global_markers = 0;
      MarkerExchange<dim>                  exchange;

      /// Recomputes the kernel weights if the markers or the grid moved.
      void
      update_exchange(const Fluid::NavierStokesSolver<dim> &fluid,
                      const unsigned int                    step);

    private:
      bool                   exchange_current = false;
      dealii::Point<dim>     exchange_origin;
      dealii::Tensor<1, dim> the_force, momentum_old;
      dealii::Tensor<1, 3>   the_torque, angular_old;
      bool                   have_momentum = false;
      double                 last_slip     = 0;
    };
  } // namespace Coupling
} // namespace fdas

#endif

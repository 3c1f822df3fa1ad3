#ifndef fdas_fluid_navier_stokes_solver_h
#define fdas_fluid_navier_stokes_solver_h

#include <deal.II/base/function.h>
#include <deal.II/base/function_parser.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <fdas/core/checkpoint.h>
#include <fdas/core/memory_budget.h>
#include <fdas/fluid/grid.h>
#include <fdas/fluid/separable_solver.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fdas
{
  namespace Fluid
  {
    /// What a face of the fluid box is.
    enum class BoundaryType
    {
      /// Paired with the opposite face.
      periodic,
      /// Prescribed velocity g(x, t) (no-slip wall, moving lid, inflow).
      velocity,
      /// Convective outflow (normal velocity convected by the mean outflow
      /// speed), otherwise zero normal derivative; pressure p = 0 on the face.
      outflow
    };

    /**
     * Incompressible Navier-Stokes (density 1, viscosity 1/Re) on a MAC
     * staggered grid (u_c on the faces normal to axis c, p at cell centres),
     * in a frame that moves with velocity U(t):
     *   du/dt + div((u - U) u) = -grad p + (1/Re) lap u + f,   div u = 0.
     * One step: Adams-Bashforth 2 convection (Euler on the first step),
     * Crank-Nicolson viscosity solved directly (FFT per axis, a tridiagonal
     * solve across one wall per component), an incremental pressure
     * projection in rotational form whose Poisson problem is the exact
     * discrete div grad, solved by FFTW transforms matched to each axis's
     * boundary pair, so that div u^{n+1} is at round-off.
     *
     * Usage: declare_parameters(prm); (read prm); parse_parameters(prm);
     * set_initial_velocity(u0); [set_initial_pressure(p0)]; then per step
     * fill body_force(c) if needed and call step().
     *
     * In parallel every rank owns a slab of the last axis (FFTW-MPI's split)
     * and stores it with two ghost planes on each side; fields, lattices and
     * unknown_range() refer to this rank's part, reductions (CFL, divergence)
     * are global, and the direct solves transpose the last axis (all-to-all).
     */
    template <int dim>
    class NavierStokesSolver
    {
    public:
      /// @p comm: the ranks sharing the grid (slabs along the last axis).
      explicit NavierStokesSolver(const MPI_Comm comm = MPI_COMM_WORLD);

      /// Declares the subsection "Fluid" (grid, boundaries, time stepping);
      /// without @p with_time_step it has no 'Time step' (a scene's step is
      /// the simulator's top-level one).
      static void
      declare_parameters(dealii::ParameterHandler &prm,
                         const bool                with_time_step = true);

      /// Reads subsection "Fluid", checks it (InputError) and sets up grid,
      /// fields, plans. @p time_step replaces the subsection's 'Time step'
      /// (pass it when that entry was not declared). Before allocating, the
      /// fluid's memory estimate joins @p budget (the scene's other
      /// components; none if null) and the total is checked against the
      /// machine (MemoryBudget::check()).
      void
      parse_parameters(dealii::ParameterHandler   &prm,
                       const std::optional<double> time_step = {},
                       MemoryBudget               *budget    = nullptr);

      /// Samples @p u0 (dim components, lab coordinates, at time()) on the
      /// faces.
      void
      set_initial_velocity(const dealii::Function<dim> &u0);

      /// Samples @p p0 at the cell centres (the pressure at t - dt/2 of the
      /// first step).
      void
      set_initial_pressure(const dealii::Function<dim> &p0);

      /// Replaces the "Frame velocity" expression by a fixed value (the
      /// coupling's U).
      void
      set_frame_velocity(const dealii::Tensor<1, dim> &U);

      /// The frame velocity that the next step uses.
      dealii::Tensor<1, dim>
      frame_velocity() const;

      /// True if the frame may move (a non-zero 'Frame velocity', or a
      /// velocity set by the coupling).
      bool
      moving_frame() const
      {
        return frame_fixed || has_frame_function;
      }

      /**
       * Body force on the lattice of component @p c, added in the predictor
       * of every following step until clear_body_force(); the coupling
       * spreads the multiplier into it.
       */
      std::vector<double> &
      body_force(const unsigned int c)
      {
        return comp[c].force;
      }

      /// Replaces 'Time step' (the largest step; the simulator shortens the
      /// last one).
      void
      set_maximum_time_step(const double dt)
      {
        dt_max = dt;
      }
      /// The largest step ('Time step').
      double
      maximum_time_step() const
      {
        return dt_max;
      }
      /// Sets the body-force fields to zero.
      void
      clear_body_force();

      /// Advances one step of the size choose_time_step() gives; returns it.
      double
      step();

      /**
       * The size of the next step from u^n: 'Time step', or with 'CFL number'
       * the CFL-limited one. Throws NumericalError if u^n is not finite or a
       * fixed step exceeds 'Maximum CFL'. The next advance() must take it.
       */
      double
      choose_time_step();

      /**
       * The fluid sub-problem of one step of size @p dt (from
       * choose_time_step()): predictor right-hand sides (AB2 convection, the
       * explicit viscous half, pressure gradient, body force), frame move,
       * Crank-Nicolson viscous solves, projection. Leaves u* (divergence-free)
       * in velocity(); throws NumericalError if it is not finite.
       */
      void
      advance(const double dt);

      /// Velocity component @p c (with ghost values), on lattice(c).
      const std::vector<double> &
      velocity(const unsigned int c) const
      {
        return comp[c].u;
      }

      /// Writable velocity component (call update_ghosts() after changing it).
      std::vector<double> &
      velocity(const unsigned int c)
      {
        return comp[c].u;
      }

      /// Pressure at t^{n+1/2} on lattice(dim) (cell centres, with ghosts).
      const std::vector<double> &
      pressure() const
      {
        return p;
      }

      /// Lattice of velocity component @p c, or of the pressure for @p c ==
      /// dim.
      const Lattice<dim> &
      lattice(const unsigned int c) const;

      /// Logical range [begin, end) of this rank's unknowns of component @p c
      /// along axis @p a.
      std::pair<int, int>
      unknown_range(const unsigned int c, const unsigned int a) const
      {
        return {comp[c].begin[a], comp[c].end[a]};
      }

      /// Refills boundary values and ghost layers (after writing velocity()).
      void
      update_ghosts();

      /// Maximum over cells of |div u| times h divided by max |u| (relative
      /// divergence).
      double
      relative_divergence() const;

      /// Writes what the next step needs (velocities, convection history,
      /// pressure, time, frame) for a checkpoint.
      void
      save_checkpoint(OutputArchive &ar) const;

      /// Reads it back (the solver set up by the same scene and ranks).
      void
      load_checkpoint(InputArchive &ar);

      /// The grid (spacing, cells, moving origin).
      const Grid<dim> &
      grid() const
      {
        return the_grid;
      }

      /// The ranks sharing the grid (the constructor's communicator).
      MPI_Comm
      communicator() const
      {
        return mpi_comm;
      }

      /// Current time.
      double
      time() const
      {
        return t;
      }

      /// Number of steps taken.
      unsigned int
      step_number() const
      {
        return n_steps;
      }

      /// Size of the last step.
      double
      time_step() const
      {
        return dt_last;
      }

      /// CFL number dt * sum_a max|u_a - U_a| / h of the last step.
      double
      cfl() const
      {
        return cfl_last;
      }

      /// 'CFL number': the target of the adaptive step (0: fixed steps).
      double
      cfl_number() const
      {
        return cfl_target;
      }

      /// sum_a max|u_a - U_a| over the grid for the current velocity (the
      /// CFL number of a step dt is dt times this over h).
      double
      convective_speed() const;

      /**
       * Throws an InputError naming @p parameter if a fixed step @p dt (no
       * 'CFL number') would exceed 'Maximum CFL' for the current (initial)
       * velocity: caught before any work instead of at the first step.
       */
      void
      check_initial_time_step(const double       dt,
                              const std::string &parameter) const;

      /// Reynolds number.
      double
      reynolds_number() const
      {
        return Re;
      }

      /// 'Threads': threads per rank for the fluid's passes (and the
      /// coupling's kernel weights).
      unsigned int
      threads() const
      {
        return n_threads;
      }

      /// The type of face @p f (0: x-, 1: x+, 2: y-, ...).
      BoundaryType
      boundary_type(const unsigned int f) const
      {
        return face_type[f];
      }

      /// Wall and CPU time (s, CPU of the whole process) of the parts of
      /// step(), summed over the steps since construction or
      /// reset_step_timing().
      struct StepTiming
      {
        /// Wall and CPU seconds of one part.
        struct Part
        {
          double wall = 0, cpu = 0;
        };
        /// CFL check, convection (AB2), explicit viscous half, pressure
        /// gradient, force: the predictor right-hand sides.
        Part explicit_terms;
        /// The dim Crank-Nicolson solves (SeparableSolver::solve).
        Part viscous_solves;
        /// The pressure Poisson solve (SeparableSolver::solve).
        Part pressure_solve;
        /// Divergence, pressure update and velocity correction with their
        /// ghost fills.
        Part projection;
        /// The whole step (the rest: frame move, wall values, boundary terms,
        /// copies and ghost fills of the viscous step).
        Part total;
        /// Number of steps timed.
        unsigned int n_steps = 0;
      };

      /// The accumulated part timings of step().
      const StepTiming &
      step_timing() const
      {
        return timing;
      }

      /// Sets the part timings to zero.
      void
      reset_step_timing()
      {
        timing = StepTiming();
      }

      /**
       * The direct solver of the viscous step of component @p c, or of the
       * pressure for @p c == dim. For benchmarks (its transforms alone): its
       * data() is refilled by every step, so using it between steps does not
       * change the results.
       */
      SeparableSolver<dim> &
      separable_solver(const unsigned int c)
      {
        return c < dim ? comp[c].solver : poisson;
      }

      /// Bytes held by the fields and the direct solvers on this rank.
      std::size_t
      memory_consumption() const;

      /// The memory this rank's grid was estimated to need before it was
      /// allocated (checked against the machine's available memory).
      double
      memory_estimate_bytes() const
      {
        return memory_estimate;
      }

    private:
      /// Bytes this rank's grid will need (from the measured bytes per cell).
      double
      estimated_memory() const;

      double memory_estimate = 0;

      /// How the ghost values of a component are made on one side of one axis.
      enum class Closure
      {
        periodic,
        face_dirichlet, // normal component prescribed on the face
        face_neumann,   // normal component, zero normal derivative (outflow)
        cell_quadratic, // tangential, prescribed: quadratic through the wall
                        // value
        cell_linear, // tangential, prescribed: linear (2nd tangential wall in
                     // 3D)
        cell_neumann // tangential, zero normal derivative (outflow)
      };

      struct Component
      {
        Lattice<dim> lat;
        // Unknowns on this rank (the last axis cut to the slab) and the global
        // first one.
        std::array<int, dim>                     begin, end;
        int                                      global_begin = 0;
        std::array<std::array<Closure, 2>, dim>  closure;
        std::vector<double>                      u, conv, conv_old, force;
        std::array<std::vector<double>, 2 * dim> wall;
        SeparableSolver<dim>                     solver;
      };

      void
      setup();
      /// Right-hand sides of the viscous solves (in the solvers' buffers).
      void
      assemble_predictor(const double dt, const dealii::Tensor<1, dim> &U);
      /// Moves the grid origin by U dt and the lattices with it.
      void
      move_frame(const dealii::Tensor<1, dim> &U, const double dt);
      /// Wall values at t + dt, the dim Crank-Nicolson solves, ghost fills.
      void
      solve_viscous(const double dt);
      /// Pressure Poisson solve, pressure update, velocity correction; returns
      /// false if the velocity is not finite.
      bool
      project(const double dt);
      void
      compute_wall_values(const unsigned int c, const double time);
      void
      fill_ghosts(const unsigned int c);
      void
      fill_pressure_ghosts(std::vector<double> &q) const;
      void
      exchange_slab_ghosts(std::vector<double> &v,
                           const Lattice<dim>  &L,
                           const bool           face,
                           const bool           periodic) const;
      std::array<int, dim>
      cells_begin() const;
      std::array<int, dim>
      cells_end() const;
      std::string
      face_name(const unsigned int f) const;

      MPI_Comm                          mpi_comm;
      Grid<dim>                         the_grid;
      double                            Re         = 100;
      double                            dt_max     = 1e-3;
      double                            cfl_target = 0;
      double                            cfl_bound  = 0.6;
      unsigned int                      fftw_flags = FFTW_MEASURE;
      unsigned int                      n_threads  = 1;
      std::array<BoundaryType, 2 * dim> face_type;
      std::array<std::unique_ptr<dealii::FunctionParser<dim>>, 2 * dim>
                                                   face_velocity;
      std::unique_ptr<dealii::FunctionParser<dim>> frame_function,
        force_function;
      bool                   has_force_function = false;
      bool                   has_frame_function = false;
      bool                   frame_fixed        = false;
      dealii::Tensor<1, dim> frame_value;

      std::array<Component, dim>              comp;
      Lattice<dim>                            plat;
      std::vector<double>                     p, phi, div;
      std::array<std::array<Closure, 2>, dim> pclosure;
      SeparableSolver<dim>                    poisson;

      double t = 0, dt_last = 0, dt_old = 0, cfl_last = 0;
      // sum_a max|u_a - U_a| of the last choose_time_step().
      double       speed_at_start = 0;
      unsigned int n_steps        = 0;
      StepTiming   timing;
    };
  } // namespace Fluid
} // namespace fdas

#endif

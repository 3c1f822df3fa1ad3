#ifndef fdas_core_simulator_h
#define fdas_core_simulator_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/timer.h>

#include <fdas/core/memory_budget.h>
#include <fdas/core/output_manifest.h>
#include <fdas/coupling/elastic_body.h>
#include <fdas/coupling/immersed_body.h>
#include <fdas/coupling/rigid_body.h>
#include <fdas/fluid/navier_stokes_solver.h>
#include <fdas/postprocess/interface.h>
#include <fdas/postprocess/statistics.h>
#include <fdas/solid/solid_body.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace fdas
{
  /**
   * Reads a scene, builds only the components it enables and runs the one
   * step driver of every scene (solid only, fluid only, coupled), the
   * seed paper's three sub-problems in the order of DESIGN.md, "One time
   * step" (see run() and doc/architecture.md):
   *   begin_step()             the step size (fixed, or CFL-limited);
   *   fluid_sub_problem()      every immersed body spreads lambda^n, the
   *                            fluid advances to u* (AB2/CN, projection)
   *                            and moves its frame;
   *   solid_sub_problem()      elastic bodies solve Eq. 13 with u*, rigid
   *                            bodies move (in vacuum: the solid alone);
   *   multiplier_sub_problem() direct forcing at the markers: u^(n+1),
   *                            lambda^(n+1), forces;
   *   end_step()               statistics, postprocessors, progress line.
   */
  template <int dim>
  class Simulator
  {
  public:
    /// Parses everything (user mistakes throw InputError before any work).
    Simulator(MPI_Comm comm, dealii::ParameterHandler &prm);

    /**
     * Declares every parameter of a scene (dimension independent), with
     * @p n_rigid_bodies subsections 'Rigid bodies/Body N' and @p n_solids
     * subsections 'Solid', 'Solid 2', ..., 'Solid N' (the command line reads
     * 'Rigid bodies/Number of bodies' and 'Number of solids' first).
     */
    static void
    declare_parameters(dealii::ParameterHandler &prm,
                       const unsigned int        n_rigid_bodies = 1,
                       const unsigned int        n_solids       = 1);

    /// The subsection of solid @p i (0-based): "Solid", "Solid 2", ...
    static std::string
    solid_section(const unsigned int i);

    /// Builds the components, then runs the time loop (from the checkpoint
    /// given to resume_from(), if any).
    void
    run();

    /**
     * Makes run() continue the run whose checkpoint is @p checkpoint_dir
     * (Checkpoint::find() of its output directory) instead of starting at
     * t = 0; the scene must be the one the checkpoint was written with
     * (the command line checks that with Checkpoint::check_scene()).
     */
    void
    resume_from(const std::string &checkpoint_dir);

    /// The first solid (null if the scene has none).
    const Solid::SolidBody<dim> *
    solid() const
    {
      return solid_bodies.empty() ? nullptr : solid_bodies.front().get();
    }
    /// Every elastic solid of the scene, in the order of their subsections.
    const std::vector<std::unique_ptr<Solid::SolidBody<dim>>> &
    solids() const
    {
      return solid_bodies;
    }
    /// The fluid solver (null if the scene has none).
    const Fluid::NavierStokesSolver<dim> *
    fluid() const
    {
      return fluid_solver.get();
    }
    /// The bodies in the fluid, rigid and elastic (empty if none).
    const std::vector<std::unique_ptr<Coupling::ImmersedBody<dim>>> &
    immersed_bodies() const
    {
      return bodies;
    }
    /// The statistics table (all rows so far).
    const Postprocess::Statistics &
    statistics_table() const
    {
      return statistics;
    }
    /// Current time.
    double
    time() const
    {
      return current_time;
    }
    /// Current step number.
    unsigned int
    step() const
    {
      return current_step;
    }
    /// The time step (of the last step; with a CFL-controlled fluid it varies).
    double
    time_step() const
    {
      return step_size;
    }
    /// True during the postprocessing of the last step.
    bool
    is_last_step() const
    {
      return last_step;
    }
    /// Where all files go.
    const std::string &
    output_directory() const
    {
      return output_dir;
    }
    /// The communicator.
    MPI_Comm
    communicator() const
    {
      return mpi_communicator;
    }
    /// True if this rank writes files.
    bool
    is_root() const
    {
      return dealii::Utilities::MPI::this_mpi_process(mpi_communicator) == 0;
    }

  private:
    /// Sets up the components and the postprocessors, creates the output
    /// directory.
    void
    setup();
    /// The size of the next step; sets last_step.
    double
    begin_step();
    /// Spreads every body's multiplier and advances the fluid to u*.
    void
    fluid_sub_problem(const double dt);
    /// Elastic bodies (Eq. 13) and rigid bodies to t^(n+1); the solid alone
    /// in vacuum.
    void
    solid_sub_problem(const double dt);
    /// The direct-forcing correction of every body.
    void
    multiplier_sub_problem(const double dt);
    /// Time, statistics, postprocessors and the progress line.
    void
    end_step(const double dt);
    void
    postprocess();
    void
    print_header() const;
    void
    finish();
    /// Writes a checkpoint if one is due (interval, wall clock, a signal,
    /// the end); throws Interrupted after a signal's checkpoint.
    void
    checkpoint_if_due();
    /// Writes the state of every component into OUTPUT/checkpoint.
    void
    write_checkpoint();
    /// Reads it back (instead of the initial state).
    void
    load_checkpoint();

    MPI_Comm                   mpi_communicator;
    dealii::ConditionalOStream pcout;
    dealii::ConditionalOStream result_out;
    double                     end_time = 1, dt = 1e-3, step_size = 1e-3;
    std::string                output_dir;
    /// The files this run wrote (rank 0), and what its start removed.
    std::unique_ptr<OutputManifest> manifest;
    std::string                     manifest_summary;
    unsigned int           statistics_interval = 1, terminal_interval = 1;
    bool                   quiet = false;
    dealii::Tensor<1, dim> gravity;
    std::vector<std::unique_ptr<Solid::SolidBody<dim>>>       solid_bodies;
    std::unique_ptr<Fluid::NavierStokesSolver<dim>>           fluid_solver;
    std::vector<std::unique_ptr<Coupling::ImmersedBody<dim>>> bodies;
    std::string                                               kernel_name;
    /// The memory estimates of the scene's components, checked before the
    /// fluid and the solids allocate (and printed in the header).
    MemoryBudget memory_budget;
    /// The body the frame follows ('Coupling/Frame follows'; -1: none).
    std::string         frame_target;
    int                 frame_body = -1;
    std::array<bool, 3> frame_axes = {{false, false, false}};
    /// Sets the frame velocity of the next step from the followed body.
    void
                             follow_frame_body();
    unsigned int             n_fixed_steps = 0;
    dealii::Timer            wall_clock;
    std::string              initial_velocity, initial_pressure;
    std::vector<std::string> postprocessor_names;
    std::vector<std::unique_ptr<Postprocess::Interface<dim>>> postprocessors;
    Postprocess::Statistics                                   statistics;
    double                                                    current_time = 0;
    unsigned int                                              current_step = 0;
    bool                                                      last_step = false;
    dealii::TimerOutput                                       timer;
    /// 'Checkpoint' subsection: every N steps, every M minutes, at the end.
    unsigned int checkpoint_interval  = 0;
    double       checkpoint_minutes   = 0;
    bool         checkpoint_at_end    = false;
    unsigned int n_checkpoints        = 0;
    double       last_checkpoint_wall = 0;
    /// Every parameter of the scene (a complete .prm; kept in checkpoints).
    std::string scene_parameters;
    /// The checkpoint to resume from ("" for a new run).
    std::string resume_directory;
  };
} // namespace fdas

#endif

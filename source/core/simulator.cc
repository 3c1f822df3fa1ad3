#include <deal.II/base/function_parser.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fdas/core/checkpoint.h>
#include <fdas/core/input_error.h>
#include <fdas/core/memory_estimate.h>
#include <fdas/core/parsed_function.h>
#include <fdas/core/simulator.h>
#include <fdas/solid/diagnostics.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace fdas
{
  using namespace dealii;

  namespace
  {
    // The signal that asked the run to stop (0: none).
    volatile std::sig_atomic_t stop_signal = 0;

    void
    request_stop(int signal)
    {
      stop_signal = signal;
    }

    // SIGTERM and SIGINT set stop_signal while a time loop runs; the
    // handlers in place before come back afterwards.
    class StopSignals
    {
    public:
      StopSignals()
        : old_term(std::signal(SIGTERM, request_stop))
        , old_int(std::signal(SIGINT, request_stop))
      {
        stop_signal = 0;
      }
      ~StopSignals()
      {
        std::signal(SIGTERM, old_term);
        std::signal(SIGINT, old_int);
      }

    private:
      void (*old_term)(int);
      void (*old_int)(int);
    };
  } // namespace

  template <int dim>
  std::string
  Simulator<dim>::solid_section(const unsigned int i)
  {
    return i == 0 ? std::string("Solid") : "Solid " + std::to_string(i + 1);
  }

  template <int dim>
  void
  Simulator<dim>::declare_parameters(ParameterHandler  &prm,
                                     const unsigned int n_rigid_bodies,
                                     const unsigned int n_solids)
  {
    prm.declare_entry("Dimension",
                      "2",
                      Patterns::Integer(2, 3),
                      "Space dimension of the scene: 2 (plane strain) or 3.");
    prm.declare_entry("End time",
                      "1",
                      Patterns::Double(0),
                      "Final time of the run.");
    prm.declare_entry(
      "Time step",
      "1e-3",
      Patterns::Double(0),
      "Time step dt > 0: the fixed step, or with 'Fluid/CFL number' > 0 the "
      "largest step (the fluid then chooses dt = min(Time step, CFL number * h / "
      "sum max|u|)). This is the only time step of a scene (subsection Fluid "
      "has none).");
    prm.declare_entry("Enable solid",
                      "true",
                      Patterns::Bool(),
                      "Build the elastic solid (subsection Solid) and any "
                      "further solids ('Number of solids').");
    prm.declare_entry(
      "Number of solids",
      "1",
      Patterns::Integer(1),
      "Elastic solids of the scene (with 'Enable solid'): the first is "
      "described in subsection 'Solid', the others in 'Solid 2' ... 'Solid "
      "N', each with every entry of 'Solid' (this listing shows 'Solid' "
      "only). With several, each one's 'Immersed body/Name' labels its "
      "statistics columns and output files, in the fluid and in vacuum.");
    prm.declare_entry(
      "Enable fluid",
      "false",
      Patterns::Bool(),
      "Build the fluid (subsection Fluid) and the rigid bodies in it "
      "(subsection Rigid bodies). With 'Enable solid' too, the elastic solid "
      "is immersed in the fluid (the seed paper's fictitious-domain scheme; "
      "its coupling in 'Solid/Immersed body').");

    prm.enter_subsection("Physics");
    prm.declare_entry(
      "Froude number",
      "0",
      Patterns::Double(0),
      "Fr = g L_c / U_c^2; 0 means no gravity (and no gravity terms).");
    prm.declare_entry(
      "Gravity direction",
      "0, -1, 0",
      Patterns::List(Patterns::Double(), 2, 3),
      "Direction of gravity (normalized; the first dim components are used).");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    prm.declare_entry(
      "Directory",
      "fdas-output",
      Patterns::DirectoryName(),
      "Where statistics, ParaView files and plots go (created "
      "after the input has been checked). A run lists the files "
      "it writes in DIRECTORY/fdas-files.txt and first removes "
      "those an earlier run listed there, and only those. Not "
      "'output': the deal.II test driver reserves that name.");
    prm.declare_entry("Verbosity",
                      "normal",
                      Patterns::Selection("quiet|normal"),
                      "quiet: only result lines and errors on the terminal "
                      "(tests); normal: header, progress lines, timing table.");
    prm.declare_entry(
      "Statistics interval",
      "1",
      Patterns::Integer(1),
      "Add a statistics row (and run postprocessors) every N steps.");
    prm.declare_entry("Terminal interval",
                      "10",
                      Patterns::Integer(1),
                      "Print a progress line every N steps.");
    prm.leave_subsection();

    prm.enter_subsection("Checkpoint");
    prm.declare_entry(
      "Interval",
      "0",
      Patterns::Integer(0),
      "Write a checkpoint (OUTPUT/checkpoint) every N steps; 0: none on a "
      "schedule. SIGTERM or SIGINT always ends the step, writes one and stops; "
      "'fdas --resume OUTPUT' continues the run (doc/restart.md).");
    prm.declare_entry("Wall-clock interval",
                      "0",
                      Patterns::Double(0),
                      "Also write one when this many minutes of wall-clock "
                      "time have passed since the last (0: never).");
    prm.declare_entry("At end",
                      "false",
                      Patterns::Bool(),
                      "Write one after the last step (a run that a larger "
                      "'End time' can extend with --resume).");
    prm.leave_subsection();

    for (unsigned int i = 0; i < std::max(n_solids, 1u); ++i)
      {
        Solid::SolidBody<dim>::declare_parameters(prm, solid_section(i));
        prm.enter_subsection(solid_section(i));
        prm.enter_subsection("Immersed body");
        Coupling::ElasticBody<dim>::declare_parameters(
          prm, i == 0 ? std::string("solid") : "solid" + std::to_string(i + 1));
        prm.leave_subsection();
        prm.leave_subsection();
      }

    Fluid::NavierStokesSolver<dim>::declare_parameters(prm, false);
    prm.enter_subsection("Fluid");
    prm.declare_entry(
      "Initial velocity",
      dim == 2 ? "0; 0" : "0; 0; 0",
      Patterns::Anything(),
      "Initial velocity u0(x, y, [z]) (dim expressions separated by ';', "
      "lab coordinates, pi known), sampled on the faces at t = 0.");
    prm.declare_entry(
      "Initial pressure",
      "0",
      Patterns::Anything(),
      "Pressure at t = -dt/2 (the incremental projection's start value), "
      "expression in x, y, [z].");
    prm.leave_subsection();

    prm.enter_subsection("Coupling");
    Coupling::KernelInterpolation<dim>::declare_parameters(prm);
    prm.declare_entry(
      "Frame follows",
      "",
      Patterns::Anything(),
      "Name of an immersed body (rigid or elastic) that the fluid's frame "
      "follows: each step moves the grid with the body's centre-of-mass "
      "velocity at the start of the step (the seed paper's co-moving frame, "
      "Eq. 12), so a swimmer stays in a short box. Empty: the frame moves with "
      "'Fluid/Frame velocity' (zero by default). The solid and the statistics "
      "stay in lab coordinates (com_x, ...; frame_origin_x gives the grid's "
      "position).");
    prm.declare_entry(
      "Frame axes",
      "x, y, z",
      Patterns::MultipleSelection("x|y|z"),
      "Axes along which the frame follows the body (the others stay at rest), "
      "e.g. 'x' for a swimmer along x; z is ignored in 2D.");
    prm.leave_subsection();

    prm.enter_subsection("Rigid bodies");
    prm.declare_entry(
      "Number of bodies",
      "0",
      Patterns::Integer(0),
      "Rigid bodies with prescribed velocity in the fluid (direct forcing), "
      "described in subsections 'Body 1' ... 'Body N' (any number; this "
      "listing shows one).");
    for (unsigned int b = 1; b <= std::max(n_rigid_bodies, 1u); ++b)
      {
        prm.enter_subsection("Body " + std::to_string(b));
        Coupling::RigidBody<dim>::declare_parameters(prm);
        prm.leave_subsection();
      }
    prm.leave_subsection();

    prm.enter_subsection("Postprocess");
    prm.declare_entry(
      "List of postprocessors",
      "solid statistics",
      Patterns::MultipleSelection(
        PluginRegistry<Postprocess::Interface<dim>>::pattern_string()),
      PluginRegistry<Postprocess::Interface<dim>>::documentation(
        "postprocessors to run (comma-separated); only these run"));
    PluginRegistry<Postprocess::Interface<dim>>::declare_parameters(prm);
    prm.leave_subsection();
  }

  template <int dim>
  Simulator<dim>::Simulator(MPI_Comm comm, ParameterHandler &prm)
    : mpi_communicator(comm)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
    , result_out(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
    , timer(pcout, TimerOutput::never, TimerOutput::wall_times)
  {
    end_time = prm.get_double("End time");
    dt       = prm.get_double("Time step");
    if (!(dt > 0))
      throw InputError("Time step",
                       "must be positive, got " + prm.get("Time step"));
    if (dt > end_time && end_time > 0)
      throw InputError("Time step",
                       "is larger than 'End time' (" + prm.get("End time") +
                         "); choose a smaller time step");

    prm.enter_subsection("Physics");
    {
      const double fr = prm.get_double("Froude number");
      const auto   g  = Utilities::string_to_double(
        Utilities::split_string_list(prm.get("Gravity direction")));
      if (g.size() < dim)
        throw InputError("Physics/Gravity direction",
                         "needs " + std::to_string(dim) + " components");
      Tensor<1, dim> dir;
      for (unsigned int d = 0; d < dim; ++d)
        dir[d] = g[d];
      if (fr > 0)
        {
          if (dir.norm() == 0)
            throw InputError("Physics/Gravity direction",
                             "is the zero vector; give a direction or set "
                             "'Froude number = 0'");
          gravity = fr * dir / dir.norm();
        }
    }
    prm.leave_subsection();

    prm.enter_subsection("Output");
    output_dir          = prm.get("Directory");
    quiet               = (prm.get("Verbosity") == "quiet");
    statistics_interval = prm.get_integer("Statistics interval");
    terminal_interval   = prm.get_integer("Terminal interval");
    prm.leave_subsection();
    if (output_dir.empty())
      throw InputError("Output/Directory", "must not be empty");
    if (std::filesystem::path(output_dir).filename() == "output")
      throw InputError("Output/Directory",
                       "'output' is reserved by the deal.II test driver; "
                       "choose another name");
    pcout.set_condition(!quiet && Utilities::MPI::this_mpi_process(comm) == 0);

    prm.enter_subsection("Checkpoint");
    checkpoint_interval = prm.get_integer("Interval");
    checkpoint_minutes  = prm.get_double("Wall-clock interval");
    checkpoint_at_end   = prm.get_bool("At end");
    prm.leave_subsection();
    {
      std::ostringstream text;
      prm.print_parameters(text, ParameterHandler::ShortPRM);
      scene_parameters = text.str();
    }

    const bool want_solid = prm.get_bool("Enable solid");
    const bool want_fluid = prm.get_bool("Enable fluid");
    if (!want_solid && !want_fluid)
      throw InputError(
        "Enable fluid",
        "the scene enables neither the solid ('Enable solid = false') nor "
        "the fluid; set 'Enable solid = true' or 'Enable fluid = true'");
    step_size = dt;

    if (want_solid)
      for (int i = 0; i < prm.get_integer("Number of solids"); ++i)
        {
          const std::string section = solid_section(i);
          auto solid = std::make_unique<Solid::SolidBody<dim>>(comm, pcout);
          try
            {
              solid->parse_parameters(prm, section);
            }
          catch (const InputError &e)
            {
              throw e.in_section("Solid", section);
            }
          solid->set_gravity(gravity);
          prm.enter_subsection(section);
          prm.enter_subsection("Immersed body");
          solid->set_name(prm.get("Name"));
          prm.leave_subsection();
          prm.leave_subsection();
          // The name goes into column and file names (in vacuum too).
          if (solid->name().empty() ||
              solid->name().find_first_of(" ()\t/") != std::string::npos)
            throw InputError(section + "/Immersed body/Name",
                             "must be non-empty without spaces, '/' or "
                             "parentheses, got '" +
                               solid->name() + "'");
          for (const auto &other : solid_bodies)
            if (other->name() == solid->name())
              throw InputError(section + "/Immersed body/Name",
                               "'" + solid->name() +
                                 "' is also the name of another solid; "
                                 "names label the statistics columns and "
                                 "output files of each solid");
          memory_budget.add(solid->memory_item(section));
          solid_bodies.push_back(std::move(solid));
        }

    // A scene without fluid checks its solids here (the fluid checks the
    // whole scene before it allocates).
    if (!want_fluid)
      memory_budget.check(comm);

    prm.enter_subsection("Rigid bodies");
    const unsigned int n_bodies = prm.get_integer("Number of bodies");
    prm.leave_subsection();
    if (!want_fluid && n_bodies > 0)
      throw InputError(
        "Rigid bodies/Number of bodies",
        "rigid bodies are obstacles in the fluid; set 'Enable fluid = true' "
        "or 'Number of bodies = 0'");

    if (want_fluid)
      {
        prm.enter_subsection("Fluid");
        initial_velocity = prm.get("Initial velocity");
        initial_pressure = prm.get("Initial pressure");
        prm.leave_subsection();

        prm.enter_subsection("Coupling");
        kernel_name = prm.get("Delta kernel");
        prm.leave_subsection();
        // The solids' coupling joins the memory check before the fluid
        // allocates its grid.
        std::vector<std::unique_ptr<Coupling::ImmersedBody<dim>>> elastic;
        for (unsigned int i = 0; i < solid_bodies.size(); ++i)
          {
            prm.enter_subsection(solid_section(i));
            prm.enter_subsection("Immersed body");
            auto body =
              std::make_unique<Coupling::ElasticBody<dim>>(*solid_bodies[i]);
            body->parse_parameters(prm, solid_section(i) + "/Immersed body");
            memory_budget.add(body->memory_item(kernel_name));
            elastic.push_back(std::move(body));
            prm.leave_subsection();
            prm.leave_subsection();
          }

        // One time step for the scene: the top-level 'Time step'.
        fluid_solver = std::make_unique<Fluid::NavierStokesSolver<dim>>(comm);
        fluid_solver->parse_parameters(prm, dt, &memory_budget);

        const std::string vars = (dim == 2 ? "x,y" : "x,y,z");
        fluid_solver->set_initial_velocity(*parse_function<dim>(
          "Fluid/Initial velocity", initial_velocity, dim, vars));
        fluid_solver->set_initial_pressure(*parse_function<dim>(
          "Fluid/Initial pressure", initial_pressure, 1, vars));
        fluid_solver->check_initial_time_step(step_size, "Time step");

        prm.enter_subsection("Coupling");
        frame_target = prm.get("Frame follows");
        for (const auto &a :
             Utilities::split_string_list(prm.get("Frame axes")))
          if (static_cast<unsigned int>(a[0] - 'x') < dim)
            frame_axes[a[0] - 'x'] = true;
        prm.leave_subsection();
        if (!frame_target.empty())
          {
            prm.enter_subsection("Fluid");
            const std::string expression = prm.get("Frame velocity");
            prm.leave_subsection();
            for (const auto &u : Utilities::split_string_list(expression, ';'))
              if (u != "0" && u != "0.0" && u != "0.")
                throw InputError("Coupling/Frame follows",
                                 "the frame cannot both follow body '" +
                                   frame_target +
                                   "' and move with 'Fluid/Frame velocity' = " +
                                   expression + "; remove one of the two");
          }
        prm.enter_subsection("Rigid bodies");
        for (unsigned int b = 1; b <= n_bodies; ++b)
          {
            const std::string name = "Body " + std::to_string(b);
            prm.enter_subsection(name);
            auto body = std::make_unique<Coupling::RigidBody<dim>>();
            body->parse_parameters(prm, "Rigid bodies/" + name);
            bodies.push_back(std::move(body));
            prm.leave_subsection();
          }
        prm.leave_subsection();
        for (auto &body : elastic)
          bodies.push_back(std::move(body));
        for (unsigned int b = 0; b < bodies.size(); ++b)
          for (unsigned int o = 0; o < b; ++o)
            if (bodies[o]->name() == bodies[b]->name())
              throw InputError(
                b < n_bodies ?
                  "Rigid bodies/Body " + std::to_string(b + 1) + "/Name" :
                  solid_section(b - n_bodies) + "/Immersed body/Name",
                "'" + bodies[b]->name() + "' is also the name of body " +
                  std::to_string(o + 1) +
                  "; names label the statistics columns");
        if (!frame_target.empty())
          {
            std::string names;
            for (unsigned int b = 0; b < bodies.size(); ++b)
              {
                if (bodies[b]->name() == frame_target)
                  frame_body = b;
                names += (b ? ", '" : "'") + bodies[b]->name() + "'";
              }
            if (frame_body < 0)
              throw InputError("Coupling/Frame follows",
                               "there is no body named '" + frame_target +
                                 "'; the bodies of this scene are " +
                                 (names.empty() ? std::string("none") : names));
          }
      }

    prm.enter_subsection("Postprocess");
    postprocessor_names =
      Utilities::split_string_list(prm.get("List of postprocessors"));
    for (const auto &name : postprocessor_names)
      {
        postprocessors.push_back(
          PluginRegistry<Postprocess::Interface<dim>>::create(
            name, "Postprocess/List of postprocessors"));
        prm.enter_subsection(name);
        postprocessors.back()->parse_parameters(prm);
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  template <int dim>
  void
  Simulator<dim>::postprocess()
  {
    // The solids' energy bound holds whichever postprocessors are listed.
    for (const auto &solid : solid_bodies)
      Solid::check_energy(*solid,
                          Solid::compute_diagnostics(*solid),
                          current_step,
                          current_time);
    statistics.add_value("step", current_step);
    statistics.add_value("time", current_time);
    for (auto &p : postprocessors)
      p->execute(*this, statistics);
    statistics.end_row();
    if (is_root())
      statistics.append(output_dir + "/statistics.txt");
  }

  template <int dim>
  void
  Simulator<dim>::print_header() const
  {
    pcout << "fdas: " << dim << "D scene, "
          << Utilities::MPI::n_mpi_processes(mpi_communicator)
          << " MPI rank(s)\n";
    {
      // Collective (maxima over the ranks).
      const std::string estimate = memory_budget.summary(mpi_communicator);
      pcout << "  memory per rank, estimated before allocating: " << estimate
            << "; "
            << memory_string(available_memory_per_rank(mpi_communicator))
            << " available\n";
    }
    for (const auto &solid : solid_bodies)
      pcout << "  solid"
            << (solid_bodies.size() > 1 ? " '" + solid->name() + "'" : "")
            << ": " << solid->n_cells() << " cells, " << solid->n_dofs()
            << " dofs; " << solid->description() << '\n';
    if (solid_bodies.empty())
      pcout << "  solid: none\n";
    if (fluid_solver)
      {
        const auto &g = fluid_solver->grid();
        pcout << "  fluid: Re = " << fluid_solver->reynolds_number()
              << ", grid ";
        for (unsigned int a = 0; a < dim; ++a)
          pcout << g.n_cells(a) << (a + 1 < dim ? " x " : "");
        pcout << " = " << g.n_total_cells() << " cells, h = " << g.h()
              << ", box [";
        for (unsigned int a = 0; a < dim; ++a)
          pcout << g.origin()[a] << (a + 1 < dim ? ", " : "");
        pcout << "] + [";
        for (unsigned int a = 0; a < dim; ++a)
          pcout << g.length(a) << (a + 1 < dim ? ", " : "");
        pcout << "]\n  fluid memory in use: "
              << memory_string(dealii::Utilities::MPI::max(
                   double(fluid_solver->memory_consumption()),
                   mpi_communicator))
              << " of vectors and solvers per rank\n  boundaries:";
        const char *names[] = {"x-", "x+", "y-", "y+", "z-", "z+"};
        for (unsigned int f = 0; f < 2 * dim; ++f)
          {
            const auto t = fluid_solver->boundary_type(f);
            pcout << ' ' << names[f] << ' '
                  << (t == Fluid::BoundaryType::periodic ? "periodic" :
                      t == Fluid::BoundaryType::velocity ? "velocity" :
                                                           "outflow")
                  << (f + 1 < 2 * dim ? "," : "");
          }
        pcout << "\n  immersed bodies: " << bodies.size() << '\n';
        for (const auto &b : bodies)
          pcout << "    " << b->description() << '\n';
        if (frame_body >= 0)
          {
            pcout << "  frame: follows body '" << frame_target
                  << "' (centre-of-mass velocity of the previous step) along";
            for (unsigned int c = 0; c < dim; ++c)
              if (frame_axes[c])
                pcout << ' ' << "xyz"[c];
            pcout << '\n';
          }
        else if (fluid_solver->moving_frame())
          pcout << "  frame: moves with 'Fluid/Frame velocity'\n";
      }
    else
      pcout << "  fluid: none (solid-only scene)\n";
    pcout << "  gravity: "
          << (gravity.norm() > 0 ?
                (fluid_solver ?
                   (!solid_bodies.empty() ?
                      "on the solid's excess mass (rho_r - 1); the fluid's "
                      "weight is absorbed in the pressure" :
                      "absorbed in the pressure (fluid of constant density)") :
                   "on") :
                "off")
          << "; dt = " << dt;
    if (fluid_solver)
      pcout << " (largest step; CFL-controlled if 'Fluid/CFL number' > 0)";
    pcout << ", end time = " << end_time;
    // Say where the run will stop when the steps do not land on End time.
    if (fluid_solver)
      {
        const double n = end_time / dt;
        if (fluid_solver->cfl_number() > 0 ||
            std::abs(n - std::round(n)) > 1e-8 * std::max(1.0, n))
          pcout << " (the run stops with the first step that reaches it, at "
                   "most one step beyond; steps are not shortened to land on "
                   "it, which would put a spike into the body forces)";
      }
    else if (std::abs(n_fixed_steps * dt - end_time) > 1e-9 * end_time)
      pcout << " (not a multiple of the time step: the run ends at t = "
            << n_fixed_steps * dt << " after " << n_fixed_steps << " steps)";
    pcout << "\n  postprocessors: ";
    for (const auto &n : postprocessor_names)
      pcout << n << (&n == &postprocessor_names.back() ? "" : ", ");
    pcout << "\n  output directory: " << output_dir << " (" << manifest_summary
          << ")\n"
          << std::endl;
  }

  template <int dim>
  void
  Simulator<dim>::run()
  {
    setup();
    if (resume_directory.empty())
      {
        print_header();
        postprocess();
      }
    else
      {
        load_checkpoint();
        print_header();
        pcout << "resumed from " << resume_directory << " at step "
              << current_step << ", t = " << current_time << "\n"
              << std::endl;
      }
    // SIGTERM and SIGINT end the step in progress, which then writes a
    // checkpoint (checkpoint_if_due()).
    const StopSignals signals;
    while (!last_step)
      {
        ++current_step;
        const double dt = begin_step();
        if (fluid_solver)
          fluid_sub_problem(dt);
        solid_sub_problem(dt);
        if (fluid_solver)
          multiplier_sub_problem(dt);
        end_step(dt);
        checkpoint_if_due();
      }
    finish();
  }


  template <int dim>
  void
  Simulator<dim>::resume_from(const std::string &checkpoint_dir)
  {
    resume_directory = checkpoint_dir;
  }


  template <int dim>
  void
  Simulator<dim>::checkpoint_if_due()
  {
    // A test delivers the signal at a given step (doc/restart.md).
    static const char *test_step = std::getenv("FDAS_TEST_SIGNAL_AT_STEP");
    if (test_step && std::to_string(current_step) == test_step)
      std::raise(SIGTERM);
    // Every rank takes the same decision (a signal may reach one rank only).
    int flags[2] = {int(stop_signal),
                    checkpoint_minutes > 0 &&
                      wall_clock.wall_time() - last_checkpoint_wall >=
                        60 * checkpoint_minutes};
    MPI_Allreduce(MPI_IN_PLACE, flags, 2, MPI_INT, MPI_MAX, mpi_communicator);
    const bool due =
      flags[0] != 0 || flags[1] != 0 ||
      (checkpoint_interval > 0 && current_step % checkpoint_interval == 0) ||
      (last_step && checkpoint_at_end);
    if (!due)
      return;
    {
      TimerOutput::Scope t(timer, "checkpoint");
      write_checkpoint();
    }
    if (flags[0] != 0)
      {
        const int          signal = flags[0];
        std::ostringstream s;
        s << "stopped by " << (signal == SIGINT ? "SIGINT" : "SIGTERM")
          << " after step " << current_step << " (t = " << current_time
          << "); checkpoint in " << output_dir << '/'
          << Checkpoint::current_name << "; continue with: fdas --resume "
          << output_dir;
        throw Interrupted(signal, s.str());
      }
  }


  template <int dim>
  void
  Simulator<dim>::write_checkpoint()
  {
    std::ostringstream state;
    {
      OutputArchive                   ar(state);
      ar &current_step &current_time &step_size;
      for (const auto &solid : solid_bodies)
        solid->save_checkpoint(ar);
      if (fluid_solver)
        fluid_solver->save_checkpoint(ar);
      for (const auto &b : bodies)
        b->save_checkpoint(ar);
      ar &statistics;
      for (const auto &p : postprocessors)
        p->save_checkpoint(ar);
    }
    std::ostringstream info;
    info << std::setprecision(17) << "step " << current_step << "\ntime "
         << current_time << "\nranks "
         << Utilities::MPI::n_mpi_processes(mpi_communicator) << '\n';
    Checkpoint::write(mpi_communicator,
                      output_dir,
                      state.str(),
                      {{"parameters.prm", scene_parameters},
                       {"info.txt", info.str()}},
                      ++n_checkpoints);
    last_checkpoint_wall = wall_clock.wall_time();
  }


  template <int dim>
  void
  Simulator<dim>::load_checkpoint()
  {
    TimerOutput::Scope t(timer, "resume");
    std::istringstream state(
      Checkpoint::read_state(mpi_communicator, resume_directory));
    InputArchive                    ar(state);
    ar &current_step &current_time &step_size;
    for (auto &solid : solid_bodies)
      solid->load_checkpoint(ar);
    if (fluid_solver)
      fluid_solver->load_checkpoint(ar);
    for (auto &b : bodies)
      b->load_checkpoint(ar);
    ar &statistics;
    for (auto &p : postprocessors)
      p->load_checkpoint(*this, ar);
    // The statistics file gets exactly the checkpoint's rows.
    if (is_root())
      statistics.append(output_dir + "/statistics.txt");
    if (fluid_solver)
      last_step = current_time >= end_time - 1e-9 * std::max(dt, 1e-300);
    else
      last_step = (current_step >= n_fixed_steps);
  }


  template <int dim>
  void
  Simulator<dim>::setup()
  {
    {
      TimerOutput::Scope t(timer, "setup");
      for (unsigned int i = 0; i < solid_bodies.size(); ++i)
        try
          {
            solid_bodies[i]->setup();
          }
        catch (const InputError &e)
          {
            throw e.in_section("Solid", solid_section(i));
          }
      // The estimates again, now with the cell counts of the meshes (a mesh
      // file's is known only now), for the header.
      for (unsigned int i = 0; i < solid_bodies.size(); ++i)
        memory_budget.add(solid_bodies[i]->memory_item(solid_section(i)));
      for (const auto &b : bodies)
        if (const auto e =
              dynamic_cast<const Coupling::ElasticBody<dim> *>(b.get()))
          memory_budget.add(e->memory_item(kernel_name));
      // Bodies check themselves against the grid (the elastic one needs its
      // mesh).
      for (auto &b : bodies)
        b->setup(*fluid_solver, kernel_name);
      follow_frame_body();
      // Postprocessors check what needs the mesh (e.g. probe points).
      for (auto &p : postprocessors)
        p->initialize(*this);
    }
    // All input checked: only now create the output directory (rank 0; all
    // ranks learn whether it could).
    std::string problem;
    if (is_root())
      {
        std::error_code error;
        std::filesystem::create_directories(output_dir, error);
        if (error || !std::filesystem::is_directory(output_dir))
          problem = "cannot create the directory '" + output_dir + "' (" +
                    (error ? error.message() :
                             std::string("a file of that name exists")) +
                    "); choose a path where a directory can be made";
        else
          {
            const std::string probe = output_dir + "/.fdas-write-test";
            if (!std::ofstream(probe))
              problem = "cannot write into '" + output_dir +
                        "'; choose a writable directory";
            std::filesystem::remove(probe, error);
          }
      }
    problem = Utilities::MPI::broadcast(mpi_communicator, problem, 0);
    if (!problem.empty())
      throw InputError("Output/Directory", problem);
    // Files an earlier run wrote here go before this one writes any; a
    // resumed run continues the list of the run it continues.
    if (is_root())
      {
        manifest = std::make_unique<OutputManifest>();
        if (resume_directory.empty())
          {
            Checkpoint::remove_all(output_dir);
            manifest_summary = manifest->start(output_dir);
          }
        else
          manifest_summary = manifest->resume(output_dir);
      }
    current_step = 0;
    if (fluid_solver)
      last_step = (end_time <= 1e-9 * std::max(dt, 1e-300));
    else
      {
        n_fixed_steps = static_cast<unsigned int>(std::round(end_time / dt));
        last_step     = (n_fixed_steps == 0);
      }
    wall_clock.restart();
  }


  template <int dim>
  double
  Simulator<dim>::begin_step()
  {
    if (!fluid_solver)
      {
        // Fixed steps: t^n = n dt (no accumulation of round-off).
        last_step = (current_step == n_fixed_steps);
        return dt;
      }
    // Fixed steps land on the end time; a CFL-controlled run ends with the
    // first step that reaches it (it may overshoot by less than one step).
    // Never shorten a step to land exactly: the multiplier increment (u_s -
    // u*(X))/dt divides the residual slip of the previous correction by dt,
    // so a sliver of a step would put a spike into the body forces.
    // The frame of this step moves with the body's velocity at t^n (the CFL
    // number measures u - U).
    follow_frame_body();
    const double remaining = end_time - current_time;
    fluid_solver->set_maximum_time_step(
      std::abs(remaining - dt) < 1e-8 * dt ? remaining : dt);
    TimerOutput::Scope t(timer, "fluid");
    const double       size = fluid_solver->choose_time_step();
    // A CFL-controlled step that collapses means the velocity is blowing up.
    if (size < 1e-4 * dt && remaining > 1e-4 * dt)
      {
        std::ostringstream s;
        s << "the CFL-controlled time step collapsed to " << size
          << " (1e-4 of 'Time step' = " << dt << "; CFL " << fluid_solver->cfl()
          << "): the velocity grows without bound. "
          << "Refine the grid, lower 'Fluid/CFL number', or check the "
          << "boundary conditions (backflow at an outflow face is a common "
          << "cause).";
        throw NumericalError(current_step, current_time, s.str());
      }
    const double tol = 1e-9 * std::max(dt, 1e-300);
    last_step        = (current_time + size >= end_time - tol);
    return size;
  }


  template <int dim>
  void
  Simulator<dim>::follow_frame_body()
  {
    if (frame_body < 0)
      return;
    const Tensor<1, dim> v =
      bodies[frame_body]->center_of_mass_velocity(current_time);
    Tensor<1, dim> U;
    for (unsigned int c = 0; c < dim; ++c)
      if (frame_axes[c])
        U[c] = v[c];
    fluid_solver->set_frame_velocity(U);
  }


  template <int dim>
  void
  Simulator<dim>::fluid_sub_problem(const double dt)
  {
    Fluid::NavierStokesSolver<dim> &fluid = *fluid_solver;
    if (!bodies.empty())
      {
        TimerOutput::Scope t(timer, "coupling");
        fluid.clear_body_force();
        for (auto &b : bodies)
          b->spread_multiplier(fluid, current_step, dt);
      }
    TimerOutput::Scope t(timer, "fluid");
    fluid.advance(dt);
  }


  template <int dim>
  void
  Simulator<dim>::solid_sub_problem(const double dt)
  {
    TimerOutput::Scope t(timer, "solid");
    if (fluid_solver)
      for (auto &b : bodies)
        b->advance(*fluid_solver, current_step, dt);
    else
      for (auto &solid : solid_bodies)
        solid->advance(current_step, current_step * dt, dt);
  }


  template <int dim>
  void
  Simulator<dim>::multiplier_sub_problem(const double dt)
  {
    if (bodies.empty())
      return;
    TimerOutput::Scope t(timer, "coupling");
    for (auto &b : bodies)
      b->correct(*fluid_solver, current_step, dt);
    fluid_solver->update_ghosts();
  }


  template <int dim>
  void
  Simulator<dim>::end_step(const double dt)
  {
    step_size = dt;
    if (fluid_solver)
      {
        current_time = fluid_solver->time();
        if (last_step &&
            std::abs(current_time - end_time) <= 1e-9 * std::max(dt, 1e-300))
          current_time = end_time;
      }
    else
      current_time = current_step * dt;
    if (current_step % statistics_interval == 0 || last_step)
      {
        TimerOutput::Scope t(timer, "postprocess");
        postprocess();
        if (manifest)
          manifest->update();
      }
    if (current_step % terminal_interval == 0 || last_step)
      {
        const double elapsed = wall_clock.wall_time();
        const double eta =
          current_time > 0 ?
            std::max(0.0, elapsed / current_time * (end_time - current_time)) :
            0;
        pcout << "step " << std::setw(6) << current_step
              << "  t = " << std::setw(9) << std::setprecision(5)
              << current_time << "  dt = " << std::setw(10) << step_size;
        if (fluid_solver)
          pcout << "  CFL " << std::setw(6) << std::setprecision(3)
                << fluid_solver->cfl() << "  div " << std::setw(9)
                << std::setprecision(2) << fluid_solver->relative_divergence();
        if (!solid_bodies.empty())
          {
            unsigned int newton = 0;
            for (const auto &solid : solid_bodies)
              newton = std::max(newton, solid->last_newton_iterations());
            pcout << "  Newton " << newton;
          }
        pcout << "  wall " << std::setprecision(3) << elapsed << " s  ETA "
              << eta << " s" << std::endl;
      }
  }


  template <int dim>
  void
  Simulator<dim>::finish()
  {
    const unsigned int n_steps = current_step;
    for (auto &p : postprocessors)
      {
        std::ostringstream s;
        try
          {
            p->finalize(*this, statistics, s);
          }
        catch (...)
          {
            result_out << s.str() << std::flush;
            throw;
          }
        result_out << s.str();
      }
    if (manifest)
      manifest->update();
    if (!quiet)
      {
        for (const auto &solid : solid_bodies)
          {
            const auto &ls = solid->linear_solver();
            pcout << "\nsolid"
                  << (solid_bodies.size() > 1 ? " '" + solid->name() + "'" : "")
                  << ": " << solid->newton_solver().total_iterations
                  << " Newton iterations in " << n_steps << " steps ("
                  << solid->newton_solver().n_tangents
                  << " tangents); assembly " << solid->assembly_time
                  << " s, linear solver '" << ls.method() << "' "
                  << ls.setup_time + ls.solve_time << " s (setup "
                  << ls.setup_time << " s";
            if (ls.n_iterations > 0)
              pcout << ", " << ls.n_iterations << " iterations";
            pcout << ")";
            for (const auto &b : bodies)
              if (const auto *e =
                    dynamic_cast<const Coupling::ElasticBody<dim> *>(b.get()))
                if (&e->solid() == solid.get())
                  pcout << "; coupling terms " << e->step_terms_time() << " s";
            pcout << "; tangent assembly " << solid->tangent_assembly_time
                  << " s";
            if (ls.n_cholesky + ls.n_lu > 0)
              pcout << "; factorizations " << ls.n_cholesky << " Cholesky, "
                    << ls.n_lu << " LU";
            if (ls.method() == "lagged-direct")
              pcout << (ls.n_mumps > 0 ?
                          "; factorizations " + std::to_string(ls.n_mumps) +
                            " MUMPS" :
                          std::string())
                    << "; solves " << ls.n_exact_solves
                    << " with the tangent's factor, " << ls.n_lagged_solves
                    << " preconditioned by an earlier one";
            pcout << "\n";
          }
        if (fluid_solver)
          pcout << "\nfluid: " << n_steps << " steps to t = " << current_time
                << '\n';
        if (!bodies.empty())
          {
            typename Coupling::MarkerExchange<dim>::Timing t;
            for (const auto &b : bodies)
              {
                const auto bt = b->coupling_timing();
                t.reinit += bt.reinit;
                t.interpolation += bt.interpolation;
                t.spreading += bt.spreading;
              }
            pcout << "coupling: marker exchange (search, weights) " << t.reinit
                  << " s, interpolation " << t.interpolation << " s, spreading "
                  << t.spreading << " s\n";
          }
        timer.print_summary();
      }
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace fdas

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fdas/core/input_error.h>
#include <fdas/core/simulator.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace fdas
{
  using namespace dealii;

  template <int dim>
  void
  Simulator<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Dimension",
                      "2",
                      Patterns::Integer(2, 3),
                      "Space dimension of the scene: 2 (plane strain) or 3.");
    prm.declare_entry("End time", "1", Patterns::Double(0), "Final time of the run.");
    prm.declare_entry("Time step", "1e-3", Patterns::Double(0), "Fixed time step dt > 0.");
    prm.declare_entry("Enable solid",
                      "true",
                      Patterns::Bool(),
                      "Build the elastic solid (subsection Solid).");

    prm.enter_subsection("Physics");
    prm.declare_entry("Froude number",
                      "0",
                      Patterns::Double(0),
                      "Fr = g L_c / U_c^2; 0 means no gravity (and no gravity terms).");
    prm.declare_entry("Gravity direction",
                      "0, -1, 0",
                      Patterns::List(Patterns::Double(), 2, 3),
                      "Direction of gravity (normalized; the first dim components are used).");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    prm.declare_entry("Directory",
                      "fdas-output",
                      Patterns::DirectoryName(),
                      "Where statistics, ParaView files and plots go (created "
                      "after the input has been checked). Not 'output': the "
                      "deal.II test driver reserves that name.");
    prm.declare_entry("Verbosity",
                      "normal",
                      Patterns::Selection("quiet|normal"),
                      "quiet: only result lines and errors on the terminal "
                      "(tests); normal: header, progress lines, timing table.");
    prm.declare_entry("Statistics interval",
                      "1",
                      Patterns::Integer(1),
                      "Add a statistics row (and run postprocessors) every N steps.");
    prm.declare_entry("Terminal interval",
                      "10",
                      Patterns::Integer(1),
                      "Print a progress line every N steps.");
    prm.leave_subsection();

    Solid::SolidBody<dim>::declare_parameters(prm);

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
      throw InputError("Time step", "must be positive, got " + prm.get("Time step"));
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

    if (prm.get_bool("Enable solid"))
      {
        solid_body = std::make_unique<Solid::SolidBody<dim>>(comm, pcout);
        solid_body->parse_parameters(prm);
        solid_body->set_gravity(gravity);
      }
    else
      throw InputError("Enable solid",
                       "a scene without a solid needs the fluid, which this "
                       "version does not have yet; set 'Enable solid = true'");

    prm.enter_subsection("Postprocess");
    postprocessor_names =
      Utilities::split_string_list(prm.get("List of postprocessors"));
    for (const auto &name : postprocessor_names)
      {
        postprocessors.push_back(PluginRegistry<Postprocess::Interface<dim>>::create(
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
  Simulator<dim>::run()
  {
    Timer wall;
    {
      TimerOutput::Scope t(timer, "setup");
      if (solid_body)
        solid_body->setup();
      // Postprocessors check what needs the mesh (e.g. probe points).
      for (auto &p : postprocessors)
        p->initialize(*this);
    }
    // All input checked: only now create the output directory.
    if (is_root())
      std::filesystem::create_directories(output_dir);
    MPI_Barrier(mpi_communicator);

    pcout << "fdas: " << dim << "D scene, "
          << Utilities::MPI::n_mpi_processes(mpi_communicator) << " MPI rank(s)\n";
    if (solid_body)
      pcout << "  solid: " << solid_body->n_cells() << " cells, "
            << solid_body->n_dofs() << " dofs; " << solid_body->description() << '\n';
    pcout << "  fluid: none (solid-only scene)\n";
    pcout << "  gravity: " << (gravity.norm() > 0 ? "on" : "off")
          << "; dt = " << dt << ", end time = " << end_time << '\n';
    pcout << "  postprocessors: ";
    for (const auto &n : postprocessor_names)
      pcout << n << (&n == &postprocessor_names.back() ? "" : ", ");
    pcout << "\n  output directory: " << output_dir << "\n" << std::endl;

    const unsigned int n_steps =
      static_cast<unsigned int>(std::round(end_time / dt));
    postprocess();
    for (current_step = 1; current_step <= n_steps; ++current_step)
      {
        const double t_new = current_step * dt;
        {
          TimerOutput::Scope t(timer, "solid");
          solid_body->advance(current_step, t_new, dt);
        }
        current_time = t_new;
        last_step    = (current_step == n_steps);
        if (current_step % statistics_interval == 0 || current_step == n_steps)
          {
            TimerOutput::Scope t(timer, "postprocess");
            postprocess();
          }
        if (current_step % terminal_interval == 0 || current_step == n_steps)
          {
            const double elapsed = wall.wall_time();
            const double eta     = elapsed / current_step * (n_steps - current_step);
            pcout << "step " << std::setw(6) << current_step << "  t = " << std::setw(9)
                  << std::setprecision(5) << current_time << "  dt = " << dt
                  << "  Newton " << solid_body->last_newton_iterations()
                  << "  wall " << std::setprecision(3) << elapsed << " s  ETA "
                  << eta << " s" << std::endl;
          }
      }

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
    if (!quiet)
      {
        pcout << "\nsolid: " << solid_body->total_newton_iterations
              << " Newton iterations in " << n_steps << " steps; assembly "
              << solid_body->assembly_time << " s, linear solver "
              << solid_body->linear_solver_time << " s\n";
        timer.print_summary();
      }
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace fdas

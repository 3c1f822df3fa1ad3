#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fdas/core/checkpoint.h>
#include <fdas/core/command_line.h>
#include <fdas/core/input_error.h>
#include <fdas/core/simulator.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace fdas
{
  namespace
  {
    void
    print_help(std::ostream &out)
    {
      out
        << "fdas: fictitious domain / active strain fluid-structure interaction\n\n"
           "usage:\n"
           "  fdas SCENE.prm              run a scene (mpirun -np N fdas SCENE.prm for MPI)\n"
           "  fdas --print-parameters [2|3]\n"
           "                              print every parameter of a 2D (default) or\n"
           "                              3D scene with its default and documentation\n"
           "  fdas --print-parameters FILE.prm\n"
           "                              the same with the values FILE.prm sets\n"
           "  fdas --resume DIR [SCENE.prm]\n"
           "                              continue the run whose output directory is\n"
           "                              DIR from its checkpoint (DIR/checkpoint), with\n"
           "                              the scene saved there or SCENE.prm, which may\n"
           "                              differ only in End time, Output/Verbosity,\n"
           "                              Output/Terminal interval, Fluid/Threads and\n"
           "                              Checkpoint/* (doc/restart.md)\n"
           "  fdas --help                 this text\n\n"
           "Scenes ship in prm/ (quickstart.prm, paper/, benchmarks/); the dimension\n"
           "is the scene's parameter 'Dimension'. Output goes to 'Output/Directory'\n"
           "(statistics.txt, solid.pvd for ParaView). Exit codes: 0 success, 1 input\n"
           "error, 2 numerical failure, 3 other error, 4 benchmark check failed,\n"
           "128 + N stopped by signal N (SIGTERM 143, SIGINT 130) after writing a\n"
           "checkpoint.\n";
    }

    // deal.II's exception text carries the library's file and line; keep the
    // part meant for the user, on one line.
    std::string
    user_message(const std::string &what)
    {
      std::string out = brief_deal_ii_message(what);
      // The numbered subsections exist only as many times as the scene says.
      const std::string missing = "no such subsection to be entered: ";
      const auto        m       = out.find(missing);
      if (m != std::string::npos)
        {
          const std::string name = out.substr(m + missing.size());
          if (name.rfind("Solid ", 0) == 0)
            out += "; a scene with more than one solid says how many with "
                   "the top-level 'Number of solids' (subsections 'Solid', "
                   "'Solid 2', ...)";
          else if (name.rfind("Body ", 0) == 0)
            out += "; rigid bodies 'Body 1' ... 'Body N' need 'Rigid "
                   "bodies/Number of bodies = N'";
        }
      // A scene has one time step; no subsection declares one.
      if (out.find("No entry with name <Time step>") != std::string::npos)
        {
          if (!out.empty() && out.back() == '.')
            out.pop_back();
          out += "; a scene's only time step is the top-level 'Time step' "
                 "(also the fluid's): move it there";
        }
      return out;
    }

    // A file that deal.II would read as "all defaults" (empty, no 'set'
    // line, a directory) or as garbage (binary) must not start a run.
    void
    check_parameter_file(const std::string &file)
    {
      const std::string fix =
        "; give the path of a .prm file, e.g. prm/quickstart.prm";
      if (std::filesystem::is_directory(file))
        throw InputError("(command line)",
                         "'" + file + "' is a directory, not a parameter file" +
                           fix);
      std::ifstream in(file, std::ios::binary);
      if (!in)
        throw InputError("(command line)",
                         "cannot open the parameter file '" + file + "'" + fix);
      const std::string text((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
      std::size_t       control = 0;
      for (const unsigned char c : text.substr(0, 4096))
        control += (c == 0 || (c < 32 && c != '\n' && c != '\r' && c != '\t'));
      if (control > 0)
        throw InputError("(command line)",
                         "'" + file +
                           "' is not a parameter file (it holds binary data)" +
                           fix);
      std::istringstream lines(text);
      std::string        line;
      while (std::getline(lines, line))
        {
          const auto first = line.find_first_not_of(" \t");
          if (first != std::string::npos && line.compare(first, 4, "set ") == 0)
            return;
        }
      throw InputError("(command line)",
                       "'" + file + "' has no 'set' line" +
                         (text.find_first_not_of(" \t\r\n") ==
                              std::string::npos ?
                            std::string(" (it is empty)") :
                            std::string()) +
                         "; a scene sets at least 'Dimension', 'End time' and "
                         "its components (see prm/ and 'fdas "
                         "--print-parameters'), so nothing would run as meant");
    }

    /// What a scene file fixes before its parameters can be declared.
    struct SceneShape
    {
      int          dim            = 2;
      unsigned int n_rigid_bodies = 0;
      unsigned int n_solids       = 1;
    };

    // First pass over a scene: only the dimension and how many rigid-body
    // and solid subsections to declare; the second pass checks everything.
    SceneShape
    read_scene_shape(const std::string &file)
    {
      dealii::ParameterHandler prm;
      prm.declare_entry("Dimension", "2", dealii::Patterns::Integer(2, 3), "");
      prm.declare_entry("Number of solids",
                        "1",
                        dealii::Patterns::Integer(1),
                        "");
      prm.enter_subsection("Rigid bodies");
      prm.declare_entry("Number of bodies",
                        "0",
                        dealii::Patterns::Integer(0),
                        "");
      prm.leave_subsection();
      prm.parse_input(file, "", /*skip_undefined=*/true);
      SceneShape shape;
      shape.dim = prm.get_integer("Dimension");
      prm.enter_subsection("Rigid bodies");
      shape.n_rigid_bodies = prm.get_integer("Number of bodies");
      prm.leave_subsection();
      shape.n_solids = prm.get_integer("Number of solids");
      return shape;
    }

    // Every parameter of a dim-dimensional scene with its documentation,
    // as deal.II writes a parameter file: the defaults, or with @p file the
    // values that scene sets (deal.II notes the default beside each).
    template <int dim>
    void
    print_parameters(std::ostream      &out,
                     const bool         root,
                     const std::string &file           = "",
                     const unsigned int n_rigid_bodies = 1,
                     const unsigned int n_solids       = 1)
    {
      dealii::ParameterHandler prm;
      Simulator<dim>::declare_parameters(prm, n_rigid_bodies, n_solids);
      if (!file.empty())
        prm.parse_input(file);
      else
        // The listing of the 3D defaults is a 3D scene (the declared
        // default dimension is 2).
        prm.set("Dimension", std::to_string(dim));
      if (root)
        {
          out << "# fdas: every parameter of a " << dim
              << "D scene with its documentation"
              << (file.empty() ? " and default" : " and its value in " + file)
              << ".\n"
                 "# Plugin names come from the registries; each plugin has its "
                 "own\n"
                 "# subsection named after it. This listing is a valid .prm "
                 "file.\n";
          prm.print_parameters(out, dealii::ParameterHandler::PRM);
        }
    }

    // A new run, or with @p checkpoint the continuation of the run in
    // @p directory: the scene @p file must then be the checkpoint's
    // (parameters.prm there, or the user's file, checked against it).
    template <int dim>
    void
    run_scene(const std::string &file,
              const unsigned int n_rigid_bodies,
              const unsigned int n_solids,
              const std::string &directory  = "",
              const std::string &checkpoint = "")
    {
      dealii::ParameterHandler prm;
      Simulator<dim>::declare_parameters(prm, n_rigid_bodies, n_solids);
      prm.parse_input(file);
      if (!checkpoint.empty())
        {
          prm.enter_subsection("Output");
          prm.set("Directory", directory);
          prm.leave_subsection();
          std::ostringstream current;
          prm.print_parameters(current, dealii::ParameterHandler::ShortPRM);
          Checkpoint::check_scene(Checkpoint::read_file(checkpoint,
                                                        "parameters.prm"),
                                  current.str());
          // The same transforms as the interrupted run (FFTW_MEASURE).
          Checkpoint::import_fftw_wisdom(MPI_COMM_WORLD, checkpoint);
        }
      Simulator<dim> simulator(MPI_COMM_WORLD, prm);
      if (!checkpoint.empty())
        simulator.resume_from(checkpoint);
      simulator.run();
    }

    // fdas --resume DIR [SCENE.prm]
    void
    resume_run(const std::vector<std::string> &args)
    {
      const std::string &directory = args[1];
      if (!std::filesystem::is_directory(directory))
        throw InputError("--resume",
                         "'" + directory +
                           "' is not a directory; give the output directory "
                           "('Output/Directory') of the run to continue");
      const std::string checkpoint = Checkpoint::find(directory);
      if (checkpoint.empty())
        throw InputError(
          "--resume",
          "there is no checkpoint in '" + directory + "' (no " +
            Checkpoint::current_name +
            "/ with state.bin and parameters.prm); a run writes one every "
            "'Checkpoint/Interval' steps and when stopped by SIGTERM or SIGINT");
      const std::string file =
        args.size() == 3 ? args[2] : checkpoint + "/parameters.prm";
      if (args.size() == 3)
        check_parameter_file(file);
      const SceneShape shape = read_scene_shape(file);
      if (shape.dim == 2)
        run_scene<2>(
          file, shape.n_rigid_bodies, shape.n_solids, directory, checkpoint);
      else
        run_scene<3>(
          file, shape.n_rigid_bodies, shape.n_solids, directory, checkpoint);
    }
  } // namespace

  int
  run_command_line(const std::vector<std::string> &args,
                   std::ostream                   &out,
                   std::ostream                   &err)
  {
    const bool root =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    const bool print_request =
      args.size() == 2 && args[0] == "--print-parameters";
    const bool resume_request =
      (args.size() == 2 || args.size() == 3) && args[0] == "--resume";
    if ((args.size() != 1 && !print_request && !resume_request) ||
        args[0] == "--help" || args[0] == "-h")
      {
        if (root)
          print_help(args.size() == 1 ? out : err);
        return args.size() == 1 ? 0 : 1;
      }
    const std::string &arg = args[0];
    try
      {
        if (arg == "--print-parameters")
          {
            // The defaults of a dimension (2 unless given), or a scene's
            // values with the defaults of its dimension.
            const std::string what = args.size() == 2 ? args[1] : "2";
            if (what == "2" || what == "3")
              {
                if (what == "2")
                  print_parameters<2>(out, root);
                else
                  print_parameters<3>(out, root);
                return 0;
              }
            check_parameter_file(what);
            const SceneShape shape = read_scene_shape(what);
            if (shape.dim == 2)
              print_parameters<2>(
                out, root, what, shape.n_rigid_bodies, shape.n_solids);
            else
              print_parameters<3>(
                out, root, what, shape.n_rigid_bodies, shape.n_solids);
            return 0;
          }
        if (resume_request)
          {
            resume_run(args);
            return 0;
          }
        if (arg == "--resume")
          throw InputError("--resume",
                           "needs the output directory of the run to "
                           "continue: fdas --resume DIR [SCENE.prm]");
        check_parameter_file(arg);
        const SceneShape shape = read_scene_shape(arg);
        if (shape.dim == 2)
          run_scene<2>(arg, shape.n_rigid_bodies, shape.n_solids);
        else
          run_scene<3>(arg, shape.n_rigid_bodies, shape.n_solids);
      }
    catch (const InputError &e)
      {
        if (root)
          err << "fdas: " << e.what() << std::endl;
        return 1;
      }
    catch (const NumericalError &e)
      {
        if (root)
          err << "fdas: " << e.what() << std::endl;
        return 2;
      }
    catch (const Interrupted &e)
      {
        if (root)
          err << "fdas: " << e.what() << std::endl;
        return 128 + e.signal();
      }
    catch (const CheckFailed &e)
      {
        if (root)
          err << "fdas: " << e.what() << std::endl;
        return 4;
      }
    catch (const dealii::ExceptionBase &e)
      {
        if (root)
          err << "fdas: input error: " << user_message(e.what()) << std::endl;
        return 1;
      }
    catch (const std::exception &e)
      {
        if (root)
          err << "fdas: error: " << e.what() << std::endl;
        return 3;
      }
    return 0;
  }
} // namespace fdas

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fdas/core/command_line.h>
#include <fdas/core/input_error.h>
#include <fdas/core/simulator.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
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
           "  fdas --print-parameters     print every parameter with its default,\n"
           "                              pattern and documentation\n"
           "  fdas --help                 this text\n\n"
           "Scenes ship in prm/ (quickstart.prm, paper/, benchmarks/); the dimension\n"
           "is the scene's parameter 'Dimension'. Output goes to 'Output/Directory'\n"
           "(statistics.txt, solid.pvd for ParaView). Exit codes: 0 success, 1 input\n"
           "error, 2 numerical failure, 3 other error, 4 benchmark check failed.\n";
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
      return out;
    }

    // One entry: documentation, pattern, then "set name = default"; the
    // result is itself a valid parameter file.
    void
    print_tree(const boost::property_tree::ptree &tree,
               std::ostream                      &out,
               const std::string                 &indent)
    {
      for (const auto &[name, node] : tree)
        if (node.count("value") && node.count("pattern_description"))
          {
            std::istringstream doc(node.get<std::string>("documentation"));
            std::string        paragraph;
            while (std::getline(doc, paragraph))
              for (const auto &line :
                   dealii::Utilities::break_text_into_lines(paragraph,
                                                            76 - indent.size()))
                out << indent << "# " << line << '\n';
            out << indent
                << "# Pattern: " << node.get<std::string>("pattern_description")
                << '\n'
                << indent << "set " << name << " = "
                << node.get<std::string>("default_value") << "\n\n";
          }
      for (const auto &[name, node] : tree)
        if (!(node.count("value") && node.count("pattern_description")))
          {
            out << indent << "subsection " << name << "\n";
            print_tree(node, out, indent + "  ");
            out << indent << "end\n\n";
          }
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

    template <int dim>
    void
    run_scene(const std::string &file,
              const unsigned int n_rigid_bodies,
              const unsigned int n_solids)
    {
      dealii::ParameterHandler prm;
      Simulator<dim>::declare_parameters(prm, n_rigid_bodies, n_solids);
      prm.parse_input(file);
      Simulator<dim> simulator(MPI_COMM_WORLD, prm);
      simulator.run();
    }
  } // namespace

  int
  run_command_line(const std::vector<std::string> &args,
                   std::ostream                   &out,
                   std::ostream                   &err)
  {
    const bool root =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    if (args.size() != 1 || args[0] == "--help" || args[0] == "-h")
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
            dealii::ParameterHandler prm;
            Simulator<2>::declare_parameters(prm);
            std::stringstream json;
            prm.print_parameters(json, dealii::ParameterHandler::JSON);
            boost::property_tree::ptree tree;
            boost::property_tree::read_json(json, tree);
            if (root)
              {
                out
                  << "# fdas: every parameter with its documentation, pattern and default.\n"
                     "# Plugin names come from the registries; each plugin has its own\n"
                     "# subsection named after it. This listing is a valid .prm file.\n\n";
                print_tree(tree, out, "");
              }
            return 0;
          }
        check_parameter_file(arg);
        // First pass reads only the dimension and how many rigid-body and
        // solid subsections to declare; the second checks everything.
        dealii::ParameterHandler dim_prm;
        dim_prm.declare_entry("Dimension",
                              "2",
                              dealii::Patterns::Integer(2, 3),
                              "");
        dim_prm.declare_entry("Number of solids",
                              "1",
                              dealii::Patterns::Integer(1),
                              "");
        dim_prm.enter_subsection("Rigid bodies");
        dim_prm.declare_entry("Number of bodies",
                              "0",
                              dealii::Patterns::Integer(0),
                              "");
        dim_prm.leave_subsection();
        dim_prm.parse_input(arg, "", /*skip_undefined=*/true);
        dim_prm.enter_subsection("Rigid bodies");
        const unsigned int n_rigid = dim_prm.get_integer("Number of bodies");
        dim_prm.leave_subsection();
        const unsigned int n_solids = dim_prm.get_integer("Number of solids");
        if (dim_prm.get_integer("Dimension") == 2)
          run_scene<2>(arg, n_rigid, n_solids);
        else
          run_scene<3>(arg, n_rigid, n_solids);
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

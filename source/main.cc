// fdas: run a scene from a .prm file.
#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fdas/core/input_error.h>
#include <fdas/core/simulator.h>

#include <fstream>
#include <iostream>
#include <string>

namespace
{
  void
  print_help()
  {
    std::cout
      << "fdas: fictitious domain / active strain fluid-structure interaction\n\n"
         "usage:\n"
         "  fdas SCENE.prm                run a scene (mpirun -np N fdas SCENE.prm for MPI)\n"
         "  fdas --print-parameters       print every parameter with its default,\n"
         "                                pattern and documentation\n"
         "  fdas --help                   this text\n\n"
         "Scenes ship in prm/ (quickstart.prm, paper/, benchmarks/); the dimension\n"
         "is the parameter 'Dimension' of the scene. Output goes to the directory\n"
         "'Output/Directory' (default fdas-output): statistics.txt, solid.pvd.\n";
  }

  // deal.II's exception text carries file/line of the library; keep the part
  // meant for the user.
  std::string
  user_message(const std::string &what)
  {
    const std::string key = "Additional information:";
    const auto        pos = what.find(key);
    std::string       msg = (pos == std::string::npos) ? what : what.substr(pos + key.size());
    const auto        st  = msg.find("Stacktrace:");
    if (st != std::string::npos)
      msg = msg.substr(0, st);
    std::string out;
    bool        space = false;
    for (const char c : msg)
      {
        if (c == '\n' || c == ' ' || c == '\t')
          space = !out.empty();
        else
          {
            if (space)
              out += ' ';
            out += c;
            space = false;
          }
      }
    while (!out.empty() && (out.back() == '-' || out.back() == ' '))
      out.pop_back();
    return out;
  }

  template <int dim>
  void
  run(dealii::ParameterHandler &prm, const std::string &file)
  {
    fdas::Simulator<dim>::declare_parameters(prm);
    prm.parse_input(file);
    fdas::Simulator<dim> simulator(MPI_COMM_WORLD, prm);
    simulator.run();
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  dealii::deallog.depth_console(0);

  if (argc != 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
    {
      if (root)
        print_help();
      return argc == 2 ? 0 : 1;
    }
  const std::string arg = argv[1];
  try
    {
      if (arg == "--print-parameters")
        {
          dealii::ParameterHandler prm;
          fdas::Simulator<2>::declare_parameters(prm);
          if (root)
            prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
          return 0;
        }
      if (!std::ifstream(arg))
        throw fdas::InputError("(command line)",
                               "cannot open the parameter file '" + arg +
                                 "'; give the path of a .prm file, e.g. prm/quickstart.prm");

      // First pass: only the dimension, everything else skipped.
      dealii::ParameterHandler dim_prm;
      dim_prm.declare_entry("Dimension", "2", dealii::Patterns::Integer(2, 3), "");
      dim_prm.parse_input(arg, "", /*skip_undefined=*/true);
      dealii::ParameterHandler prm;
      if (dim_prm.get_integer("Dimension") == 2)
        run<2>(prm, arg);
      else
        run<3>(prm, arg);
    }
  catch (const fdas::InputError &e)
    {
      if (root)
        std::cerr << "fdas: " << e.what() << std::endl;
      return 1;
    }
  catch (const fdas::NumericalError &e)
    {
      if (root)
        std::cerr << "fdas: " << e.what() << std::endl;
      return 2;
    }
  catch (const dealii::ExceptionBase &e)
    {
      if (root)
        std::cerr << "fdas: input error: " << user_message(e.what()) << std::endl;
      return 1;
    }
  catch (const std::exception &e)
    {
      if (root)
        std::cerr << "fdas: error: " << e.what() << std::endl;
      return 3;
    }
  return 0;
}

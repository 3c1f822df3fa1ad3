// fdas: run a scene from a .prm file (see fdas --help).
#include <deal.II/base/mpi.h>

#include <fdas/core/command_line.h>

#include <iostream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  return fdas::run_command_line(std::vector<std::string>(argv + 1, argv + argc),
                                std::cout,
                                std::cerr);
}

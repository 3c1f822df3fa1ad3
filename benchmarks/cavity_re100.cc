// Lid-driven cavity at Re = 100 against Ghia et al. (1982) on n x n cells
// (argument, default 128): prints the benchmark result line.
//   make cavity_re100 && ./benchmarks/cavity_re100 128
#include <chrono>
#include <iostream>

#include "../tests/fluid_cavity.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int n     = argc > 1 ? std::stoi(argv[1]) : 128;
  const auto         start = std::chrono::steady_clock::now();
  const CavityResult r =
    run_cavity(n,
               std::string(FDAS_SOURCE_DIR) + "/tests/data/ghia_re100.csv",
               1e-6,
               80,
               argc > 2,
               "measure");
  const double wall =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return 0;
  std::cout << "cells = " << n << "^2, steps = " << r.steps
            << ", t = " << r.time << ", |du/dt| = " << r.change_rate
            << ", wall time = " << wall << " s, steps/s = " << r.steps / wall
            << std::endl;
  std::cout << "result: max deviation from Ghia u(0.5,y) v(x,0.5) = "
            << r.max_deviation << " reference = none relative_error = none"
            << std::endl;
  return 0;
}

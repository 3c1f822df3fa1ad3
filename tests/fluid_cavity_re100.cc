// Lid-driven cavity, Re = 100, 64 x 64 cells, run to steady state
// (max |du/dt| < 1e-5): maximum deviation from Ghia et al. (1982) over the
// tabulated interior points of u(0.5, y) and v(x, 0.5) below 0.01 of the lid
// speed (finer grids: benchmarks/cavity_re100.cc; see doc/fluid.md).
#include "../tests/fluid_cavity.h"
#include "../tests/tests.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log;
  const CavityResult                       r =
    run_cavity(64, std::string(SOURCE_DIR) + "/data/ghia_re100.csv");
  dealii::deallog << std::setprecision(3) << "64^2: steady (|du/dt| < 1e-5): "
                  << (r.change_rate < 1e-5 ? "yes" : "no")
                  << ", max deviation from Ghia = " << r.max_deviation
                  << std::endl;
  check(r.change_rate < 1e-5, "steady state reached");
  check(r.max_deviation < 0.01, "max deviation from Ghia < 0.01 at 64^2");
  return n_failed_checks() != 0;
}

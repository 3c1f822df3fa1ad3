// Wall time per fluid step for a periodic 2D, a walled 2D (cavity) and a 3D
// box: steps/s to compare with the ideal projection step in DESIGN.md.
//   make fluid_step_timing && [mpirun -np 2] ./benchmarks/fluid_step_timing
//   [nx] [threads]
#include <chrono>
#include <iostream>

#include "../tests/fluid_common.h"

using namespace dealii;

namespace
{
  template <int dim>
  void
  time_case(const std::string &name,
            const std::string &box,
            const unsigned int nx,
            const std::string &walls,
            const unsigned int threads)
  {
    std::string text =
      "subsection Fluid\n set Reynolds number = 100\n set Time step = 1e-4\n"
      " set FFTW threads = " +
      std::to_string(threads) + "\n subsection Grid\n  set Box size = " + box +
      "\n  set Cells along x = " + std::to_string(nx) + "\n end\n" + walls +
      "end\n";
    auto                s = make_solver<dim>(text);
    LambdaFunction<dim> u0([](const Point<dim> &x, unsigned int c, double) {
      return std::sin(2 * M_PI * x[(c + 1) % dim]) * 0.5;
    });
    s->set_initial_velocity(u0);
    s->step();
    const unsigned int n     = 20;
    const auto         start = std::chrono::steady_clock::now();
    for (unsigned int i = 0; i < n; ++i)
      s->step();
    const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << name << ": " << n / wall << " steps/s (" << 1e3 * wall / n
                << " ms/step)" << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int               nx = argc > 1 ? std::stoi(argv[1]) : 1024;
  const unsigned int               threads = argc > 2 ? std::stoi(argv[2]) : 1;
  std::string                      walls;
  for (const std::string f : {"x-", "x+", "y-", "y+"})
    walls += " subsection Boundary " + f +
             "\n  set Type = velocity\n  set Velocity = " +
             (f == "y+" ? "1; 0" : "0; 0") + "\n end\n";
  time_case<2>("2D periodic " + std::to_string(nx) + "x" +
                 std::to_string(nx / 4),
               "4, 1",
               nx,
               "",
               threads);
  time_case<2>("2D walls    " + std::to_string(nx) + "x" +
                 std::to_string(nx / 4),
               "4, 1",
               nx,
               walls,
               threads);
  time_case<3>("3D periodic " + std::to_string(nx / 8) + "^3",
               "1, 1, 1",
               nx / 8,
               "",
               threads);
  return 0;
}

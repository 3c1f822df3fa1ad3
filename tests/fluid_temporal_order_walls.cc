// Second order in time with walls and time-dependent boundary data: a 32^2
// cavity (Re = 100) whose lid moves with u = sin(2 t) (also a 3D 12^3 box with
// the lid at y = 1 moving along x and z), started from rest, to T = 0.5 with
// dt = 0.02, 0.01, 0.005 against a dt = 0.02/16 run on the same grid. Checks
// the incremental (rotational) pressure projection and the boundary time
// levels of the Crank-Nicolson step: observed order >= 1.9. Also a 2D
// channel (2 x 1, 16 x 8 cells) with an unsteady inflow at x = 0 and
// outflow at x = 2, for the outflow closures.
#include <cmath>

#include "../tests/fluid_common.h"
#include "../tests/tests.h"

using namespace dealii;

namespace
{
  template <int dim>
  std::unique_ptr<fdas::Fluid::NavierStokesSolver<dim>>
  run(const unsigned int n, const double dt, const bool channel)
  {
    const char *ax = "xyz";
    std::string text =
      "subsection Fluid\n set Reynolds number = 100\n set Time step = " +
      num(dt) +
      "\n set FFTW planning = estimate\n subsection Grid\n  set Box size = " +
      std::string(channel  ? "2, 1" :
                  dim == 2 ? "1, 1" :
                             "1, 1, 1") +
      "\n  set Cells along x = " + std::to_string(n) + "\n end\n";
    for (unsigned int a = 0; a < dim; ++a)
      for (unsigned int k = 0; k < 2; ++k)
        {
          const bool  lid  = (a == 1 && k == 1);
          std::string g    = dim == 2 ?
                               (lid ? "sin(2*t); 0" : "0; 0") :
                               (lid ? "sin(2*t); 0; 0.5*sin(3*t)" : "0; 0; 0");
          std::string type = "velocity";
          if (channel && a == 1)
            g = "0; 0";
          if (channel && a == 0)
            {
              g    = "4*y*(1-y)*sin(3*t); 0.2*sin(pi*y)*sin(2*t)";
              type = (k == 0 ? "velocity" : "outflow");
            }
          text += std::string(" subsection Boundary ") + ax[a] +
                  (k ? "+" : "-") + "\n  set Type = " + type +
                  "\n  set Velocity = " + g + "\n end\n";
        }
    text += "end\n";
    auto                s = make_solver<dim>(text);
    LambdaFunction<dim> zero(
      [](const Point<dim> &, unsigned int, double) { return 0.0; });
    s->set_initial_velocity(zero);
    for (unsigned int i = 0; i < std::lround(0.5 / dt); ++i)
      s->step();
    return s;
  }

  template <int dim>
  void
  orders(const unsigned int n, const bool channel = false)
  {
    auto                ref = run<dim>(n, 0.02 / 16, channel);
    std::vector<double> e;
    for (const double dt : {0.02, 0.01, 0.005})
      {
        auto   s = run<dim>(n, dt, channel);
        double m = 0;
        for (unsigned int c = 0; c < dim; ++c)
          for (std::size_t i = 0; i < s->velocity(c).size(); ++i)
            m = std::max(m, std::abs(s->velocity(c)[i] - ref->velocity(c)[i]));
        e.push_back(Utilities::MPI::max(m, MPI_COMM_WORLD));
      }
    for (unsigned int i = 1; i < e.size(); ++i)
      {
        const double order = std::log2(e[i - 1] / e[i]);
        deallog << dim
                << (channel ? "D channel, unsteady inflow, outflow" :
                              "D cavity with moving lid")
                << ": temporal order = " << std::fixed << std::setprecision(2)
                << order << std::defaultfloat << std::endl;
        check(order >= 1.9, "observed temporal order >= 1.9");
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  orders<2>(32);
  orders<3>(12);
  orders<2>(16, true);
  return n_failed_checks() != 0;
}

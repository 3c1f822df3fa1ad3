// 3D spatial convergence on a truly three-dimensional exact solution: the
// Arnold-Beltrami-Childress (ABC) flow with A = B = C = 1 on the periodic box
// [0, 2 pi]^3, u = (sin z + cos y, sin x + cos z, sin y + cos x) exp(-t/Re),
// p = -|u|^2/2 (a Beltrami field: the nonlinear term is a gradient). Re = 10,
// T = 0.5, 12, 24, 48 cells with dt = 0.08 h (time error also O(h^2)).
#include <cmath>

#include "../tests/fluid_common.h"
#include "../tests/tests.h"

using namespace dealii;

namespace
{
  const double Re = 10, T = 0.5;

  double
  abc(const Point<3> &x, const unsigned int c)
  {
    switch (c)
      {
        case 0:
          return std::sin(x[2]) + std::cos(x[1]);
        case 1:
          return std::sin(x[0]) + std::cos(x[2]);
        default:
          return std::sin(x[1]) + std::cos(x[0]);
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  deallog << std::setprecision(4);

  LambdaFunction<3> u_exact([](const Point<3> &x, unsigned int c, double t) {
    return abc(x, c) * std::exp(-t / Re);
  });
  LambdaFunction<3> p_exact(
    [](const Point<3> &x, unsigned int, double) {
      double s = 0;
      for (unsigned int c = 0; c < 3; ++c)
        s += abc(x, c) * abc(x, c);
      return -0.5 * s;
    },
    1);

  std::vector<double> e;
  for (unsigned int n : {12u, 24u, 48u})
    {
      const double       h     = 2 * M_PI / n;
      const double       L     = 2 * M_PI;
      const unsigned int steps = std::ceil(T / (0.08 * h));
      const double       dt    = T / steps;
      auto               s     = make_solver<3>(
        "subsection Fluid\n set Reynolds number = " + num(Re) +
        "\n set Time step = " + num(dt) +
        "\n set FFTW planning = estimate\n subsection Grid\n  set Box size = " +
        num(L) + ", " + num(L) + ", " + num(L) +
        "\n  set Cells along x = " + std::to_string(n) + "\n end\nend\n");
      u_exact.set_time(0);
      s->set_initial_velocity(u_exact);
      s->set_initial_pressure(p_exact);
      double cfl = 0;
      for (unsigned int i = 0; i < steps; ++i)
        {
          s->step();
          cfl = std::max(cfl, s->cfl());
        }
      e.push_back(velocity_error(*s, u_exact));
      deallog << "n = " << n << " steps = " << steps
              << " max CFL = " << std::setprecision(2) << cfl
              << std::setprecision(4) << " error = " << e.back()
              << " relative divergence below 1e-12: "
              << (s->relative_divergence() < 1e-12 ? "yes" : "no") << std::endl;
    }
  for (unsigned int i = 1; i < e.size(); ++i)
    {
      const double order = std::log2(e[i - 1] / e[i]);
      deallog << "spatial order = " << std::fixed << std::setprecision(2)
              << order << std::defaultfloat << std::setprecision(4)
              << std::endl;
      check(order >= 1.9, "observed spatial order >= 1.9");
    }
  return n_failed_checks() != 0;
}

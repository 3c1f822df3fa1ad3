// 2D Taylor-Green vortex on the periodic box [0, 2 pi]^2 (Re = 10, T = 1):
// max-norm velocity error against the closed form. Space: 16, 32, 64 cells
// with dt = 0.2 h (so the time error shrinks like h^2 as well). Time: 32
// cells, dt = 0.05, 0.025, 0.0125 against a dt = 0.05/16 run on the same grid.
#include <cmath>

#include "../tests/fluid_common.h"
#include "../tests/tests.h"

using namespace dealii;

namespace
{
  const double Re = 10, T = 1;

  std::string
  prm_text(const unsigned int n, const double dt)
  {
    return "subsection Fluid\n set Reynolds number = " + num(Re) +
           "\n set Time step = " + num(dt) +
           "\n set FFTW planning = estimate\n"
           " subsection Grid\n  set Box size = " +
           num(2 * M_PI) + ", " + num(2 * M_PI) +
           "\n  set Cells along x = " + std::to_string(n) + "\n end\nend\n";
  }

  LambdaFunction<2>
  exact_velocity()
  {
    return LambdaFunction<2>([](const Point<2> &x, unsigned int c, double t) {
      const double F = std::exp(-2.0 * t / Re);
      return c == 0 ? -std::cos(x[0]) * std::sin(x[1]) * F :
                      std::sin(x[0]) * std::cos(x[1]) * F;
    });
  }

  LambdaFunction<2>
  exact_pressure()
  {
    return LambdaFunction<2>(
      [](const Point<2> &x, unsigned int, double t) {
        const double F = std::exp(-2.0 * t / Re);
        return -0.25 * (std::cos(2 * x[0]) + std::cos(2 * x[1])) * F * F;
      },
      1);
  }

  std::unique_ptr<fdas::Fluid::NavierStokesSolver<2>>
  run(const unsigned int n, const double dt)
  {
    auto s  = make_solver<2>(prm_text(n, dt));
    auto u0 = exact_velocity();
    auto p0 = exact_pressure();
    s->set_initial_velocity(u0);
    s->set_initial_pressure(p0);
    const unsigned int steps = std::lround(T / dt);
    for (unsigned int i = 0; i < steps; ++i)
      s->step();
    return s;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  deallog << std::setprecision(4);

  // Spatial order.
  std::vector<double> e;
  for (unsigned int n : {16u, 32u, 64u})
    {
      const double h = 2 * M_PI / n;
      auto         s = run(n, T / std::ceil(T / (0.2 * h)));
      auto         u = exact_velocity();
      e.push_back(velocity_error(*s, u));
      deallog << "space n = " << n << " error = " << e.back()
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

  // Temporal order against a fine-step run on the same grid.
  auto                ref = run(32, 0.05 / 16);
  std::vector<double> et;
  for (double dt : {0.05, 0.025, 0.0125})
    {
      auto   s = run(32, dt);
      double m = 0;
      for (unsigned int c = 0; c < 2; ++c)
        for (std::size_t i = 0; i < s->velocity(c).size(); ++i)
          m = std::max(m, std::abs(s->velocity(c)[i] - ref->velocity(c)[i]));
      et.push_back(Utilities::MPI::max(m, MPI_COMM_WORLD));
      deallog << "time dt = " << dt
              << " difference to reference = " << et.back() << std::endl;
    }
  for (unsigned int i = 1; i < et.size(); ++i)
    {
      const double order = std::log2(et[i - 1] / et[i]);
      deallog << "temporal order = " << std::fixed << std::setprecision(2)
              << order << std::defaultfloat << std::setprecision(4)
              << std::endl;
      check(order >= 1.9, "observed temporal order >= 1.9");
    }
  return n_failed_checks() != 0;
}

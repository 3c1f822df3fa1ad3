// A Taylor-Green vortex (Re = 10, periodic [0, 2 pi]^2, 32^2 cells) carried by
// a uniform stream W = (4h, 2h) per unit time, to T = 1:
//  (1) computed in the lab frame (U = 0), initial u = W + TG;
//  (2) computed in the frame moving with U = W (origin += W dt), same u;
//  (3) the vortex at rest (W = 0) in the lab frame.
// Asserts: the frame origin moved by W T; (2) - W equals (3) to round-off
// (the convecting velocity is u - U and the exact projection makes the scheme
// Galilean invariant); (1) and (2) agree at the same physical points within
// the discretization error, and both match the exact solution.
#include <cmath>

#include "../tests/fluid_common.h"
#include "../tests/tests.h"

using namespace dealii;

namespace
{
  const unsigned int n = 32;
  const double       L = 2 * M_PI, h = L / n, Re = 10, T = 1, dt = 0.02;
  const double       W[2] = {4 * h, 2 * h};

  double
  tg(const Point<2> &x, const unsigned int c, const double t)
  {
    const double F = std::exp(-2.0 * t / Re);
    return c == 0 ? -std::cos(x[0]) * std::sin(x[1]) * F :
                    std::sin(x[0]) * std::cos(x[1]) * F;
  }

  std::unique_ptr<fdas::Fluid::NavierStokesSolver<2>>
  run(const double stream, const bool moving)
  {
    std::string text = "subsection Fluid\n set Reynolds number = " + num(Re) +
                       "\n set Time step = " + num(dt) +
                       "\n set FFTW planning = estimate\n";
    if (moving)
      text += " set Frame velocity = " + num(W[0]) + "; " + num(W[1]) + "\n";
    text += " subsection Grid\n  set Box size = " + num(L) + ", " + num(L) +
            "\n  set Cells along x = " + std::to_string(n) + "\n end\nend\n";
    auto              s = make_solver<2>(text);
    LambdaFunction<2> u0([&](const Point<2> &x, unsigned int c, double) {
      return stream * W[c] + tg(x, c, 0);
    });
    LambdaFunction<2> p0(
      [](const Point<2> &x, unsigned int, double) {
        return -0.25 * (std::cos(2 * x[0]) + std::cos(2 * x[1]));
      },
      1);
    s->set_initial_velocity(u0);
    s->set_initial_pressure(p0);
    for (unsigned int i = 0; i < std::lround(T / dt); ++i)
      s->step();
    return s;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  deallog << std::setprecision(2);

  auto lab    = run(1, false);
  auto moving = run(1, true);
  auto rest   = run(0, false);

  const Point<2> o = moving->grid().origin();
  check(std::abs(o[0] - W[0] * T) < 1e-12 && std::abs(o[1] - W[1] * T) < 1e-12,
        "frame origin moved by W T");

  double galilean = 0, lab_vs_moving = 0, e_lab = 0, e_moving = 0;
  for (unsigned int c = 0; c < 2; ++c)
    {
      const auto         Lm = moving->lattice(c), Ll = lab->lattice(c);
      std::array<int, 2> l;
      for (l[1] = 0; l[1] < int(n); ++l[1])
        for (l[0] = 0; l[0] < int(n); ++l[0])
          {
            const double um = moving->velocity(c)[Lm.index(l)];
            galilean =
              std::max(galilean,
                       std::abs(um - W[c] - rest->velocity(c)[Lm.index(l)]));
            // The same physical point on the lab grid: index shifted by (4, 2).
            const std::array<int, 2> k{
              {(l[0] + 4) % int(n), (l[1] + 2) % int(n)}};
            lab_vs_moving =
              std::max(lab_vs_moving,
                       std::abs(um - lab->velocity(c)[Ll.index(k)]));
            const Point<2> x  = Lm.position(l);
            Point<2>       xs = x;
            for (unsigned int a = 0; a < 2; ++a)
              xs[a] -= W[a] * T;
            const double exact = W[c] + tg(xs, c, T);
            e_moving           = std::max(e_moving, std::abs(um - exact));
            e_lab =
              std::max(e_lab, std::abs(lab->velocity(c)[Ll.index(k)] - exact));
          }
    }
  deallog << "error against the exact solution: lab frame " << e_lab
          << ", moving frame " << e_moving << std::endl;
  deallog << "max difference lab vs moving frame at the same points: "
          << lab_vs_moving << std::endl;
  check(galilean < 1e-12,
        "moving-frame velocity minus W equals the vortex at rest to round-off",
        std::to_string(galilean));
  check(lab_vs_moving < 5e-3,
        "lab and moving frame agree within 5e-3 (discretization error)");
  check(e_lab < 5e-3 && e_moving < 5e-3,
        "both frames within 5e-3 of the exact solution");
  return n_failed_checks() != 0;
}

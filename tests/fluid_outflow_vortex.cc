// The convective outflow condition (doc/fluid.md, "Outflow"), 2D, each run
// compared with the same run in a box twice as long (the same grid where the
// boxes overlap), in which nothing reaches the outflow face before the end:
//  (a) Wake: channel [0, 10] x [0, 4.1], no-slip walls, inflow the parabolic
//      profile (mean 1) with a 90 % Gaussian deficit at mid-height, fluttered
//      by v = 0.02 sin(2 t), Re = 200, h = 0.1, dt = 0.02, T = 20. The sheared
//      outflow is what made Turek-Hron CFD3 blow up: with the zero-gradient
//      outflow alone (no convective term on the face) the face velocity
//      grows to 2.1 by t = 10 and the run stops there with a NumericalError
//      (CFL above the bound; measured), so T = 20 (twice that) tells the two
//      apart; up to T = 40 the convective outflow kept max |u| on the face at
//      1.1 and the difference below 0.0015. Asserted: it reaches T, the
//      largest velocity on the outflow face stays below 1.6 (the inflow peak
//      is 1.5), and the velocity in x < 8 differs from the long box by less
//      than 0.01.
//  (b) Vortex: uniform stream u = 1 (inflow at x = 0, periodic in y) in
//      [0, 6] x [-2, 2] plus a shielded vortex psi = A exp(-r^2 / rc^2),
//      rc = 0.5, centre (4, 0), peak swirl 1.5, so that part of the outflow
//      face has backflow (u = -0.5) while it leaves; Re = 100, h = 1/16,
//      dt = 0.005, T = 4 (the vortex has left: the difference peaks at
//      t = 2.5, the energy is below 1 % from t = 3.5). Asserted: in x < 5
//      (upstream of the face by 2 rc) the velocity differs from the long box by
//      less than 0.1 at every sampled time, and the perturbation energy left at
//      T is below 1 % of the initial one. (Near the face the difference reaches
//      0.7 while the vortex crosses it: p = 0 on the face is a local
//      condition.) The zero-gradient outflow alone passes (b) as well (0.053,
//      and 2.3e-6 at t = 6).
#include <fdas/core/input_error.h>

#include <cmath>

#include "../tests/fluid_common.h"
#include "../tests/tests.h"

using namespace dealii;
using Solver = fdas::Fluid::NavierStokesSolver<2>;

namespace
{
  // Largest velocity difference between @p s and @p l on the unknowns of @p s
  // with x < x_max, and the energy (1/2) sum |u - u_ref|^2 h^2 of @p s.
  std::pair<double, double>
  compare(const Solver  &s,
          const Solver  &l,
          const double   x_max,
          const Point<2> u_ref = Point<2>())
  {
    double     diff = 0, energy = 0;
    const auto h2 = s.grid().h() * s.grid().h();
    for_each_unknown(
      s,
      [&](unsigned int              c,
          const std::array<int, 2> &idx,
          std::size_t               i,
          const Point<2>           &x) {
        const double v = s.velocity(c)[i];
        if (x[0] < x_max)
          diff = std::max(diff,
                          std::abs(v - l.velocity(c)[l.lattice(c).index(idx)]));
        energy += 0.5 * (v - u_ref[c]) * (v - u_ref[c]) * h2;
      });
    return {Utilities::MPI::max(diff, MPI_COMM_WORLD),
            Utilities::MPI::sum(energy, MPI_COMM_WORLD)};
  }

  // Largest |u| on the outflow face x = length.
  double
  face_speed(const Solver &s, const double length)
  {
    double m = 0;
    for_each_unknown(s,
                     [&](unsigned int c,
                         const std::array<int, 2> &,
                         std::size_t     i,
                         const Point<2> &x) {
                       if (c == 0 && std::abs(x[0] - length) < 1e-9)
                         m = std::max(m, std::abs(s.velocity(c)[i]));
                     });
    return Utilities::MPI::max(m, MPI_COMM_WORLD);
  }

  std::string
  box(const double       length,
      const double       y0,
      const double       height,
      const unsigned int cells_per_unit)
  {
    return " subsection Grid\n  set Lower corner = 0, " + num(y0) +
           "\n  set Box size = " + num(length) + ", " + num(height) +
           "\n  set Cells along x = " +
           std::to_string(int(std::lround(cells_per_unit * length))) +
           "\n end\n subsection Boundary x+\n  set Type = outflow\n end\n";
  }

  void
  wake()
  {
    const std::string profile =
      "1.5*y*(4.1-y)/(2.05*2.05)*(1-0.9*exp(-(y-2)^2/0.25))";
    auto make = [&](const double length) {
      auto s = make_solver<2>(
        "subsection Fluid\n set Reynolds number = 200\n set Time step = 0.02\n"
        " set FFTW planning = estimate\n" +
        box(length, 0, 4.1, 10) +
        " subsection Boundary x-\n  set Type = velocity\n  set Velocity = " +
        profile +
        "; 0.02*sin(2*t)\n end\n subsection Boundary y-\n  set Type = velocity\n"
        " end\n subsection Boundary y+\n  set Type = velocity\n end\nend\n");
      LambdaFunction<2> u0([](const Point<2> &x, unsigned int c, double) {
        const double y = x[1];
        return c == 0 ? 1.5 * y * (4.1 - y) / (2.05 * 2.05) *
                          (1 - 0.9 * std::exp(-(y - 2) * (y - 2) / 0.25)) :
                        0.0;
      });
      s->set_initial_velocity(u0);
      return s;
    };
    auto   s = make(10), l = make(20);
    bool   reached  = true;
    double max_face = 0, max_diff = 0;
    try
      {
        for (unsigned int k = 1; k <= 2; ++k)
          {
            while (s->time() < 10.0 * k - 1e-9)
              {
                s->step();
                l->step();
              }
            const double fs = face_speed(*s, 10), d = compare(*s, *l, 8).first;
            max_face = std::max(max_face, fs);
            max_diff = std::max(max_diff, d);
            deallog << "wake t = " << std::lround(s->time())
                    << std::setprecision(2) << ": max |u| on the outflow face "
                    << fs << ", difference from the long box in x < 8 " << d
                    << std::endl;
          }
      }
    catch (const fdas::NumericalError &e)
      {
        reached = false;
        deallog << "wake: " << e.what() << std::endl;
      }
    check(reached, "wake: the run reaches T = 20");
    check(reached && max_face < 1.6,
          "wake: max |u| on the outflow face below 1.6",
          std::to_string(max_face));
    check(reached && max_diff < 0.01,
          "wake: difference from the long box in x < 8 below 0.01",
          std::to_string(max_diff));
  }

  void
  vortex()
  {
    const double rc = 0.5, x0 = 4,
                 A = 1.5 * rc / (std::sqrt(2.0) * std::exp(-0.5));
    auto make      = [&](const double length) {
      auto s = make_solver<2>(
        "subsection Fluid\n set Reynolds number = 100\n set Time step = 0.005\n"
             " set FFTW planning = estimate\n" +
        box(length, -2, 4, 16) +
        " subsection Boundary x-\n  set Type = velocity\n  set Velocity = 1; 0\n"
             " end\nend\n");
      LambdaFunction<2> u0([&](const Point<2> &x, unsigned int c, double) {
        const double dx = x[0] - x0, dy = x[1];
        const double e = A * std::exp(-(dx * dx + dy * dy) / (rc * rc));
        // u = 1 + d psi/dy, v = -d psi/dx
        return c == 0 ? 1 - 2 * dy / (rc * rc) * e : 2 * dx / (rc * rc) * e;
      });
      s->set_initial_velocity(u0);
      return s;
    };
    auto           s = make(6), l = make(12);
    const Point<2> stream(1, 0);
    const double   e0       = compare(*s, *l, 5, stream).second;
    double         max_diff = 0, energy = e0;
    for (unsigned int k = 1; k <= 8; ++k)
      {
        while (s->time() < 0.5 * k - 1e-9)
          {
            s->step();
            l->step();
          }
        double d;
        std::tie(d, energy) = compare(*s, *l, 5, stream);
        max_diff            = std::max(max_diff, d);
        deallog << "vortex t = " << std::fixed << std::setprecision(1)
                << s->time() << std::defaultfloat << std::setprecision(2)
                << ": difference from the long box in x < 5 " << d
                << ", perturbation energy / initial " << energy / e0
                << std::endl;
      }
    check(max_diff < 0.1,
          "vortex: difference from the long box in x < 5 below 0.1",
          std::to_string(max_diff));
    check(energy < 0.01 * e0,
          "vortex: perturbation energy at T = 4 below 1 % of the initial");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  wake();
  vortex();
  return n_failed_checks() != 0;
}

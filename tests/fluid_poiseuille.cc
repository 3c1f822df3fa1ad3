// Plane Poiseuille flow u = 4 y (1 - y), walls at y = 0 and 1 (Re = 10):
// the MAC scheme with the quadratic wall closure is exact for it, so the
// steady state must stay exact to round-off for 20 steps:
//  (a) periodic in x, driven by the body force f_x = 8/Re (2D and 3D, z
//  periodic); (b) parabolic inflow at x = 0, outflow (p = 0) at x = 2, p =
//  (8/Re)(2 - x).
// Plus the decaying no-slip modes u = sin(pi y) exp(-pi^2 t) (2D channel) and
// u = sin(pi y) sin(pi z) exp(-2 pi^2 t) (3D duct: the second tangential wall
// axis uses the linear closure), Re = 1, T = 0.1, dt = h^2/4: spatial order
// >= 1.9 on the finest pair of 16, 32, 64 (2D) and 8, 16, 32 (3D) cells across.
#include <cmath>

#include "../tests/fluid_common.h"
#include "../tests/tests.h"

using namespace dealii;

namespace
{
  const double Re = 10;

  template <int dim>
  void
  run(const bool inflow)
  {
    std::string text =
      "subsection Fluid\n set Reynolds number = 10\n set Time step = 0.01\n"
      " set FFTW planning = estimate\n";
    text += std::string(" set Body force = ") + (inflow ? "0" : "0.8") +
            (dim == 2 ? "; 0\n" : "; 0; 0\n");
    text += std::string(" subsection Grid\n  set Box size = ") +
            (dim == 2 ? "2, 1" : "2, 1, 0.5") +
            "\n  set Cells along x = 32\n end\n";
    const std::string zero = dim == 2 ? "0; 0" : "0; 0; 0";
    text +=
      " subsection Boundary y-\n  set Type = velocity\n  set Velocity = " +
      zero + "\n end\n";
    text +=
      " subsection Boundary y+\n  set Type = velocity\n  set Velocity = " +
      zero + "\n end\n";
    if (inflow)
      {
        text +=
          std::string(
            " subsection Boundary x-\n  set Type = velocity\n  set Velocity = 4*y*(1-y); 0") +
          (dim == 3 ? "; 0" : "") + "\n end\n";
        text += " subsection Boundary x+\n  set Type = outflow\n end\n";
      }
    text += "end\n";
    auto s = make_solver<dim>(text);

    LambdaFunction<dim> u([](const Point<dim> &x, unsigned int c, double) {
      return c == 0 ? 4 * x[1] * (1 - x[1]) : 0.0;
    });
    LambdaFunction<dim> p([](const Point<dim> &x,
                             unsigned int,
                             double) { return 8 / Re * (2 - x[0]); },
                          1);
    s->set_initial_velocity(u);
    if (inflow)
      s->set_initial_pressure(p);
    for (unsigned int i = 0; i < 20; ++i)
      s->step();
    const double e  = velocity_error(*s, u);
    double       ep = 0;
    if (inflow)
      {
        // The cells of this rank: its slab of the last axis.
        const auto L  = s->lattice(dim);
        const int  k0 = L.first_index[dim - 1],
                  k1  = k0 + L.n_stored[dim - 1] - 2 * L.n_ghost;
        std::array<int, dim> l;
        for (l[0] = 0; l[0] < 32; ++l[0])
          for (l[1] = (dim == 2 ? k0 : 0); l[1] < (dim == 2 ? k1 : 16); ++l[1])
            {
              if constexpr (dim == 3)
                l[2] = k0;
              ep = std::max(ep,
                            std::abs(s->pressure()[L.index(l)] -
                                     p.value(L.position(l))));
            }
        ep = Utilities::MPI::max(ep, MPI_COMM_WORLD);
      }
    const std::string name =
      std::to_string(dim) + "D " +
      (inflow ? "inflow/outflow" : "periodic with body force");
    deallog << name
            << ": velocity error below 1e-12: " << (e < 1e-12 ? "yes" : "no")
            << ", pressure error below 1e-10: " << (ep < 1e-10 ? "yes" : "no")
            << std::endl;
    check(e < 1e-12 && ep < 1e-10,
          "Poiseuille exact to round-off (" + name + ")",
          "velocity error " + std::to_string(e) + " pressure error " +
            std::to_string(ep));
  }
  template <int dim>
  void
  decay_mode()
  {
    std::vector<double>             e;
    const std::vector<unsigned int> sizes =
      (dim == 2 ? std::vector<unsigned int>{16, 32, 64} :
                  std::vector<unsigned int>{8, 16, 32});
    for (const unsigned int n : sizes)
      {
        const double h = 1.0 / n;
        const double dt =
          0.1 / std::ceil(
                  0.1 / (0.25 * h * h)); // CN time error O(h^4), far below h^2
        std::string text =
          "subsection Fluid\n set Reynolds number = 1\n set Time step = " +
          num(dt) +
          "\n set FFTW planning = estimate\n subsection Grid\n  set Box size = " +
          (dim == 2 ? "0.25, 1" : "0.25, 1, 1") +
          "\n  set Cells along x = " + std::to_string(n / 4) + "\n end\n";
        const std::string zero = dim == 2 ? "0; 0" : "0; 0; 0";
        for (unsigned int a = 1; a < dim; ++a)
          for (const std::string side : {"-", "+"})
            text += std::string(" subsection Boundary ") + "xyz"[a] + side +
                    "\n  set Type = velocity\n  set Velocity = " + zero +
                    "\n end\n";
        text += "end\n";
        auto                s = make_solver<dim>(text);
        LambdaFunction<dim> u(
          [](const Point<dim> &x, unsigned int c, double t) {
            if (c != 0)
              return 0.0;
            double v = std::sin(M_PI * x[1]);
            if (dim == 3)
              v *= std::sin(M_PI * x[dim - 1]);
            return v * std::exp(-(dim - 1) * M_PI * M_PI * t);
          });
        s->set_initial_velocity(u);
        while (s->time() < 0.1 - 1e-12)
          s->step();
        e.push_back(velocity_error(*s, u));
        deallog << "n = " << n << " error = " << std::setprecision(4)
                << e.back() << std::endl;
      }
    for (unsigned int i = 1; i < e.size(); ++i)
      {
        const double order = std::log2(e[i - 1] / e[i]);
        deallog << dim << (dim == 2 ? "D channel" : "D duct")
                << " decay mode: spatial order = " << std::fixed
                << std::setprecision(2) << order << std::defaultfloat
                << std::endl;
        // The wall rows add an O(h^3) term (the quadratic closure errs by u'''
        // h^3): the order approaches 2 from below, so the finest pair is
        // checked.
        if (i + 1 == e.size())
          check(order >= 1.9,
                "observed spatial order on the finest pair >= 1.9");
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  run<2>(false);
  run<2>(true);
  run<3>(false);
  run<3>(true);
  decay_mode<2>();
  decay_mode<3>();
  return n_failed_checks() != 0;
}

// Plane Poiseuille flow u = 4 y (1 - y), walls at y = 0 and 1 (Re = 10):
// the MAC scheme with the quadratic wall closure is exact for it, so the
// steady state must stay exact to round-off for 20 steps:
//  (a) periodic in x, driven by the body force f_x = 8/Re (2D and 3D, z periodic);
//  (b) parabolic inflow at x = 0, outflow (p = 0) at x = 2, p = (8/Re)(2 - x).
#include "../tests/fluid_common.h"
#include "../tests/tests.h"

#include <cmath>

using namespace dealii;

namespace
{
  const double Re = 10;

  template <int dim>
  void
  run(const bool inflow)
  {
    std::string text = "subsection Fluid\n set Reynolds number = 10\n set Time step = 0.01\n"
                       " set FFTW planning = estimate\n";
    text += std::string(" set Body force = ") + (inflow ? "0" : "0.8") + (dim == 2 ? "; 0\n" : "; 0; 0\n");
    text += std::string(" subsection Grid\n  set Box size = ") + (dim == 2 ? "2, 1" : "2, 1, 0.5") +
            "\n  set Cells along x = 32\n end\n";
    const std::string zero = dim == 2 ? "0; 0" : "0; 0; 0";
    text += " subsection Boundary y-\n  set Type = velocity\n  set Velocity = " + zero + "\n end\n";
    text += " subsection Boundary y+\n  set Type = velocity\n  set Velocity = " + zero + "\n end\n";
    if (inflow)
      {
        text += std::string(" subsection Boundary x-\n  set Type = velocity\n  set Velocity = 4*y*(1-y); 0") +
                (dim == 3 ? "; 0" : "") + "\n end\n";
        text += " subsection Boundary x+\n  set Type = outflow\n end\n";
      }
    text += "end\n";
    auto s = make_solver<dim>(text);

    LambdaFunction<dim> u([](const Point<dim> &x, unsigned int c, double) {
      return c == 0 ? 4 * x[1] * (1 - x[1]) : 0.0;
    });
    LambdaFunction<dim> p([](const Point<dim> &x, unsigned int, double) { return 8 / Re * (2 - x[0]); }, 1);
    s->set_initial_velocity(u);
    if (inflow)
      s->set_initial_pressure(p);
    for (unsigned int i = 0; i < 20; ++i)
      s->step();
    const double e = velocity_error(*s, u);
    double       ep = 0;
    if (inflow)
      {
        // The cells of this rank: its slab of the last axis.
        const auto           L  = s->lattice(dim);
        const int            k0 = L.first_index[dim - 1], k1 = k0 + L.n_stored[dim - 1] - 2 * L.n_ghost;
        std::array<int, dim> l;
        for (l[0] = 0; l[0] < 32; ++l[0])
          for (l[1] = (dim == 2 ? k0 : 0); l[1] < (dim == 2 ? k1 : 16); ++l[1])
            {
              if constexpr (dim == 3)
                l[2] = k0;
              ep = std::max(ep, std::abs(s->pressure()[L.index(l)] - p.value(L.position(l))));
            }
        ep = Utilities::MPI::max(ep, MPI_COMM_WORLD);
      }
    const std::string name = std::to_string(dim) + "D " + (inflow ? "inflow/outflow" : "periodic with body force");
    deallog << name << ": velocity error below 1e-12: " << (e < 1e-12 ? "yes" : "no")
            << ", pressure error below 1e-10: " << (ep < 1e-10 ? "yes" : "no") << std::endl;
    check(e < 1e-12 && ep < 1e-10, "Poiseuille exact to round-off (" + name + ")",
          "velocity error " + std::to_string(e) + " pressure error " + std::to_string(ep));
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
  return n_failed_checks() != 0;
}

// After every step the discrete divergence (exact MAC div of the projected
// velocity, boundary faces included) is at round-off, for every supported
// boundary pair on every axis: all 25 combinations in 2D (24 x 16 cells) and
// six in 3D (12 x 10 x 8 cells). Start: a pseudo-random, not divergence-free
// field; boundary data time dependent, with normal components that carry no
// net flux (so that closed boxes are admissible).
#include <cmath>

#include "../tests/fluid_common.h"
#include "../tests/tests.h"

using namespace dealii;

namespace
{
  const std::vector<std::pair<std::string, std::array<std::string, 2>>> pairs =
    {{"periodic-periodic", {{"periodic", "periodic"}}},
     {"velocity-velocity", {{"velocity", "velocity"}}},
     {"velocity-outflow", {{"velocity", "outflow"}}},
     {"outflow-velocity", {{"outflow", "velocity"}}},
     {"outflow-outflow", {{"outflow", "outflow"}}}};

  template <int dim>
  bool
  run(const std::array<unsigned int, dim> &which,
      const std::array<unsigned int, dim> &cells)
  {
    const char       *ax = "xyz";
    const std::string g =
      dim == 2 ? "0.3*sin(2*y+t); 0.2*cos(3*x)+0.1*t" :
                 "0.3*sin(2*y+z+t); 0.2*cos(3*x)+0.1*t; 0.1*sin(x-y)+0.2*t";
    std::string text =
      "subsection Fluid\n set Reynolds number = 50\n set Time step = 0.001\n"
      " set FFTW planning = estimate\n subsection Grid\n  set Box size = ";
    for (unsigned int a = 0; a < dim; ++a)
      text += (a ? ", " : "") + num(cells[a] / double(cells[0]));
    text += "\n  set Cells along x = " + std::to_string(cells[0]) + "\n end\n";
    for (unsigned int a = 0; a < dim; ++a)
      for (unsigned int k = 0; k < 2; ++k)
        text += std::string(" subsection Boundary ") + ax[a] + (k ? "+" : "-") +
                "\n  set Type = " + pairs[which[a]].second[k] +
                "\n  set Velocity = " + g + "\n end\n";
    text += "end\n";
    auto s = make_solver<dim>(text);

    LambdaFunction<dim> random([](const Point<dim> &x, unsigned int c, double) {
      double d = 1.7 * c;
      for (unsigned int a = 0; a < dim; ++a)
        d += x[a] * (a == 0 ? 12.9898 : a == 1 ? 78.233 : 37.719);
      const double v = std::sin(d) * 43758.5453;
      return 2 * (v - std::floor(v)) - 1;
    });
    s->set_initial_velocity(random);
    bool   ok   = true;
    double umax = 0;
    for (unsigned int i = 0; i < 3; ++i)
      {
        s->step();
        ok = ok && s->relative_divergence() < 1e-12;
      }
    for (unsigned int c = 0; c < dim; ++c)
      for (const double v : s->velocity(c))
        umax = std::max(umax, std::abs(v));
    std::string name;
    for (unsigned int a = 0; a < dim; ++a)
      name += std::string(a ? ", " : "") + ax[a] + ": " + pairs[which[a]].first;
    check(ok && umax > 0.05 && std::isfinite(umax),
          "relative divergence < 1e-12 after each of 3 steps (" + name + ")");
    return ok;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  for (unsigned int i = 0; i < pairs.size(); ++i)
    for (unsigned int j = 0; j < pairs.size(); ++j)
      run<2>({{i, j}}, {{24, 16}});
  const std::vector<std::array<unsigned int, 3>> combos3 = {{{0, 0, 0}},
                                                            {{1, 1, 1}},
                                                            {{2, 0, 1}},
                                                            {{0, 3, 4}},
                                                            {{4, 1, 0}},
                                                            {{1, 2, 3}}};
  for (const auto &w : combos3)
    run<3>(w, {{12, 10, 8}});
  return n_failed_checks() != 0;
}

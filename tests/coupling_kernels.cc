// Delta kernels and marker interpolation / spreading:
//  - 1D: sum_j phi(r - j) = 1 and sum_j (r - j) phi(r - j) = 0 for random r,
//    the smoothed 2-point second moment 1/4, Peskin's weights at r = 1/2;
//  - 2D and 3D tensor products on a face lattice (periodic box) and a cell
//    lattice (non-periodic box): interpolation of constant and linear fields
//    is exact, and <spread F, u>_grid = <F, interpolate u>_markers (the
//    adjoint identity, weights JxW) to round-off. On several ranks the last
//    axis is split into slabs (owner-computes spreading, summed interpolation).
#include <deal.II/base/utilities.h>

#include <fdas/coupling/kernel_interpolation.h>
#include <fdas/fluid/grid.h>

#include <random>

#include "../tests/tests.h"

using namespace dealii;
using namespace fdas;

namespace
{
  std::mt19937                           rng(42);
  std::uniform_real_distribution<double> uniform(0, 1);

  void
  check_1d(const std::string &name)
  {
    auto   k  = PluginRegistry<Coupling::DeltaKernel<2>>::create(name, "test");
    double e0 = 0, e1 = 0, e2 = 0, m2 = -1, e_sq = 0;
    bool   vanishes = true;
    for (unsigned int i = 0; i < 50; ++i)
      {
        const double r  = uniform(rng);
        double       s0 = 0, s1 = 0, s2 = 0;
        for (int j = -4; j <= 4; ++j)
          {
            const double w = k->phi(r - j);
            s0 += w, s1 += (r - j) * w, s2 += (r - j) * (r - j) * w;
          }
        e0 = std::max(e0, std::abs(s0 - 1));
        e1 = std::max(e1, std::abs(s1));
        if (m2 >= 0)
          e2 = std::max(e2, std::abs(s2 - m2));
        m2 = s2;
        if (name == "Peskin 4-point")
          {
            double sq = 0;
            for (int j = -4; j <= 4; ++j)
              sq += k->phi(r - j) * k->phi(r - j);
            e_sq = std::max(e_sq, std::abs(sq - 0.375));
          }
        // Zero outside the support.
        vanishes = vanishes && k->phi(0.5 * k->support() + 1e-9 + r) == 0 &&
                   k->phi(-0.5 * k->support() - 1e-9 - r) == 0;
      }
    deallog << name << " (support " << k->support() << "):" << std::endl;
    check(vanishes, name + " vanishes outside its support");
    check(e0 < 1e-14, name + " sum of weights = 1 for 50 random shifts");
    check(e1 < 1e-14, name + " first moment = 0 for 50 random shifts");
    if (name == "smoothed 2-point")
      check(e2 < 1e-14 && std::abs(m2 - 0.25) < 1e-14,
            name + " second moment constant 1/4");
    if (name == "Peskin 4-point")
      {
        const double a = (2 - std::sqrt(2.0)) / 8, b = (2 + std::sqrt(2.0)) / 8;
        check(std::abs(k->phi(1.5) - a) < 1e-15 &&
                std::abs(k->phi(0.5) - b) < 1e-15,
              name + " weights {a, b, b, a} at r = 1/2");
        check(e_sq < 1e-14, name + " sum of phi^2 = 3/8 for 50 random shifts");
      }
  }

  template <int dim>
  void
  check_tensor(const std::string &name, const bool face_lattice_periodic)
  {
    Fluid::Grid<dim> grid;
    Point<dim>       lower;
    Tensor<1, dim>   size;
    for (unsigned int a = 0; a < dim; ++a)
      lower[a] = -0.3 + 0.1 * a, size[a] = 1.0 + 0.25 * a;
    grid.initialize(lower, size, 8);
    std::array<bool, dim> periodic;
    periodic.fill(face_lattice_periodic);
    // Periodic: velocity component 0 on its faces; non-periodic: cell centres.
    const Fluid::Lattice<dim> L =
      grid.lattice(face_lattice_periodic ? 0 : dim, periodic);

    std::vector<Point<dim>> markers(40);
    std::vector<double>     JxW(markers.size()), F(markers.size());
    for (std::size_t m = 0; m < markers.size(); ++m)
      {
        for (unsigned int a = 0; a < dim; ++a)
          markers[m][a] = lower[a] + size[a] * uniform(rng);
        JxW[m] = 0.01 + 0.02 * uniform(rng);
        F[m]   = 2 * uniform(rng) - 1;
      }
    Coupling::KernelInterpolation<dim> interp;
    interp.select_kernel(name);
    interp.reinit(L, markers, MPI_COMM_WORLD); // the same markers on every rank

    // Fields sampled at every stored point (ghosts included).
    std::vector<double> one(L.size()), lin(L.size()), rnd(L.size());
    for (std::size_t i = 0; i < L.size(); ++i)
      {
        std::array<int, dim> l;
        std::size_t          r = i;
        for (unsigned int a = 0; a < dim; ++a)
          l[a] = int(r % L.n_stored[a]) - int(L.n_ghost) + L.first_index[a],
          r /= L.n_stored[a];
        const Point<dim> x = L.position(l);
        one[i]             = 1;
        lin[i]             = 0.5;
        for (unsigned int a = 0; a < dim; ++a)
          lin[i] += (0.7 + 0.3 * a) * x[a];
        // A field of the position only: the same on every rank (no draws from
        // rng).
        double hsh = 0.3;
        for (unsigned int a = 0; a < dim; ++a)
          hsh += (a == 0 ? 12.9898 : a == 1 ? 78.233 : 37.719) * l[a];
        const double v = std::sin(hsh) * 43758.5453;
        rnd[i]         = 2 * (v - std::floor(v)) - 1;
      }
    std::vector<double> v;
    interp.interpolate(one, v);
    double e_one = 0;
    for (const double x : v)
      e_one = std::max(e_one, std::abs(x - 1));
    double e_lin = 0;
    if (!face_lattice_periodic) // a linear field is not periodic
      {
        interp.interpolate(lin, v);
        for (std::size_t m = 0; m < markers.size(); ++m)
          {
            double exact = 0.5;
            for (unsigned int a = 0; a < dim; ++a)
              exact += (0.7 + 0.3 * a) * markers[m][a];
            e_lin = std::max(e_lin, std::abs(v[m] - exact));
          }
      }
    std::vector<double> f(L.size(), 0.0);
    interp.spread(F, JxW, f);
    interp.interpolate(rnd, v);
    double lhs = 0, rhs = 0;
    for (std::size_t i = 0; i < L.size(); ++i)
      lhs += f[i] * rnd[i] * std::pow(L.h, dim);
    lhs = Utilities::MPI::sum(lhs, MPI_COMM_WORLD);
    for (std::size_t m = 0; m < markers.size(); ++m)
      rhs += F[m] * v[m] * JxW[m];
    // Spreading conserves the total force (sum of weights 1), no loss across
    // periodic faces.
    double total_grid = 0, total_markers = 0;
    for (std::size_t i = 0; i < L.size(); ++i)
      total_grid += f[i] * std::pow(L.h, dim);
    total_grid = Utilities::MPI::sum(total_grid, MPI_COMM_WORLD);
    for (std::size_t m = 0; m < markers.size(); ++m)
      total_markers += F[m] * JxW[m];

    const std::string what =
      name + " " + std::to_string(dim) + "D " +
      (face_lattice_periodic ? "periodic face lattice" : "cell lattice");
    check(e_one < 1e-14, what + ": constant field interpolated exactly");
    if (!face_lattice_periodic)
      check(e_lin < 1e-13, what + ": linear field interpolated exactly");
    check(std::abs(lhs - rhs) < 1e-14 * (std::abs(lhs) + 1e-3),
          what + ": <spread F, u>_grid = <F, interpolate u>_markers",
          std::to_string(lhs - rhs));
    check(std::abs(total_grid - total_markers) < 1e-14,
          what + ": total force conserved by spreading");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  for (const std::string name :
       {"linear hat", "smoothed 2-point", "Peskin 4-point"})
    {
      check_1d(name);
      for (const bool periodic : {true, false})
        {
          check_tensor<2>(name, periodic);
          check_tensor<3>(name, periodic);
        }
    }
  return n_failed_checks() != 0;
}

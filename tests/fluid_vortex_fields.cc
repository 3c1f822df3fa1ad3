// The cell-centre vortex diagnostics that 'fluid visualization' writes
// (fluid_fields.h: cell_vorticity, cell_velocity_gradient, swirling_strength
// = lambda_ci), on analytic velocities sampled on the MAC faces, 2D and 3D:
//  (a) solid-body rotation u = Omega x r (3D about a skew axis), walls with
//      the exact velocity (the ghost closures are exact for linear fields):
//      lambda_ci = |Omega| and omega = 2 Omega on every cell to round-off, and
//      the curl of the velocity gradient is the vorticity;
//  (b) shear u = (g y, 0[, 0]), periodic in x [and z], walls in y:
//      lambda_ci = 0 exactly, omega_z = -g (omega_x = omega_y = 0);
//  (c) 2D: a Lamb-Oseen vortex v(r) = Gamma/(2 pi r) (1 - exp(-r^2/d^2));
//      3D: a Burgers vortex (the same swirl, strain -a r/2 radially and a z
//      along its axis) whose axis is tilted against the grid; exact
//      omega = Gamma/(pi d^2) exp(-r^2/d^2) along the axis and lambda_ci =
//      sqrt(max(0, v v'/r)) (the strain does not change it): the max errors
//      over the core r < d (lambda_ci falls to 0 like a square root at
//      r = 1.12 d, where no method is pointwise second order) fall at second
//      order, checked in [1.8, 2.2] on 32, 64, 128 (2D) and 16, 32, 64 (3D)
//      cells across.
// Every field is read with its ghost layers, across the slabs too (mpirun=2:
// the slab boundary runs through the vortex cores).
#include <deal.II/physics/transformations.h>

#include <fdas/postprocess/fluid_fields.h>

#include <cmath>

#include "../tests/fluid_common.h"
#include "../tests/tests.h"

using namespace dealii;
using fdas::Postprocess::cell_velocity_gradient;
using fdas::Postprocess::cell_vorticity;
using fdas::Postprocess::swirling_strength;

namespace
{
  /// Parameter text of a solver on [-0.5, 0.5]^dim with n cells along x;
  /// @p boundaries: the face subsections.
  template <int dim>
  std::string
  solver_text(const unsigned int n, const std::string &boundaries)
  {
    return std::string("subsection Fluid\n set FFTW planning = estimate\n"
                       " subsection Grid\n  set Lower corner = ") +
           (dim == 2 ? "-0.5, -0.5" : "-0.5, -0.5, -0.5") +
           "\n  set Box size = " + (dim == 2 ? "1, 1" : "1, 1, 1") +
           "\n  set Cells along x = " + std::to_string(n) + "\n end\n" +
           boundaries + "end\n";
  }

  /// Face subsections: the axes in @p walls get Type = velocity with the
  /// expression @p velocity, the others stay periodic.
  template <int dim>
  std::string
  walls(const std::string &axes, const std::string &velocity)
  {
    std::string t;
    for (const char a : axes)
      for (const char side : {'-', '+'})
        t += std::string(" subsection Boundary ") + a + side +
             "\n  set Type = velocity\n  set Velocity = " + velocity +
             "\n end\n";
    return t;
  }

  /// Calls f(l, x) for every cell l of this rank (x: its centre).
  template <int dim, typename F>
  void
  for_each_cell(const fdas::Fluid::NavierStokesSolver<dim> &s, F &&f)
  {
    std::array<int, dim> lo, hi;
    fdas::Postprocess::cells<dim>(s, lo, hi);
    const auto &P = s.lattice(dim);
    fdas::Fluid::for_each_index<dim>(
      lo, hi, [&](const std::array<int, dim> &l) { f(l, P.position(l)); });
  }

  constexpr unsigned int
  n_vorticity(const int dim)
  {
    return dim == 2 ? 1 : 3;
  }

  /// A number for a failure message.
  std::string
  sci(const double x)
  {
    std::ostringstream s;
    s << std::setprecision(3) << x;
    return s.str();
  }

  std::string
  yes(const bool b)
  {
    return b ? "yes" : "no";
  }

  // (a) Solid-body rotation.
  template <int dim>
  void
  rotation()
  {
    // 2D: Omega about z; 3D: a skew axis.
    const Tensor<1, 3> Omega =
      dim == 2 ? Tensor<1, 3>({0, 0, 1.5}) : Tensor<1, 3>({0.3, -0.7, 1.1});
    const std::string  expr = dim == 2 ?
                                "-1.5*y; 1.5*x" :
                                "-0.7*z - 1.1*y; 1.1*x - 0.3*z; 0.3*y + 0.7*x";
    const unsigned int n    = 16;
    auto               s    = make_solver<dim>(
      solver_text<dim>(n, walls<dim>(dim == 2 ? "xy" : "xyz", expr)));
    LambdaFunction<dim> u([&](const Point<dim> &p, unsigned int c, double) {
      Tensor<1, 3> r;
      for (unsigned int d = 0; d < dim; ++d)
        r[d] = p[d];
      return cross_product_3d(Omega, r)[c];
    });
    s->set_initial_velocity(u);
    double e_lambda = 0, e_omega = 0, e_curl = 0, lambda_min = 1e300,
           lambda_max = 0;
    for_each_cell<dim>(
      *s, [&](const std::array<int, dim> &l, const Point<dim> &) {
        const auto   G      = cell_velocity_gradient<dim>(*s, l);
        const double lambda = swirling_strength<dim>(G);
        lambda_min          = std::min(lambda_min, lambda);
        lambda_max          = std::max(lambda_max, lambda);
        e_lambda = std::max(e_lambda, std::abs(lambda - Omega.norm()));
        for (unsigned int k = 0; k < n_vorticity(dim); ++k)
          {
            const unsigned int kk = (dim == 2 ? 2 : k);
            const double       w  = cell_vorticity<dim>(*s, l, k);
            e_omega = std::max(e_omega, std::abs(w - 2 * Omega[kk]));
            const unsigned int i = (dim == 2 ? 0 : (k + 1) % 3),
                               j = (dim == 2 ? 1 : (k + 2) % 3);
            e_curl = std::max(e_curl, std::abs(G[j][i] - G[i][j] - w));
          }
      });
    e_lambda           = Utilities::MPI::max(e_lambda, MPI_COMM_WORLD);
    e_omega            = Utilities::MPI::max(e_omega, MPI_COMM_WORLD);
    e_curl             = Utilities::MPI::max(e_curl, MPI_COMM_WORLD);
    lambda_min         = Utilities::MPI::min(lambda_min, MPI_COMM_WORLD);
    lambda_max         = Utilities::MPI::max(lambda_max, MPI_COMM_WORLD);
    const double scale = Omega.norm();
    deallog << dim << "D rotation, |Omega| = " << scale << ", " << n
            << " cells across: lambda_ci in [" << lambda_min << ", "
            << lambda_max << "]" << std::endl;
    check(e_lambda < 1e-13 * scale,
          std::to_string(dim) + "D rotation: lambda_ci = |Omega| to 1e-13",
          "(" + sci(e_lambda / scale) + ")");
    check(e_omega < 1e-13 * scale,
          std::to_string(dim) + "D rotation: omega = 2 Omega to 1e-13",
          "(" + sci(e_omega / scale) + ")");
    check(e_curl < 1e-13 * scale,
          std::to_string(dim) +
            "D rotation: curl of the velocity gradient = vorticity to 1e-13",
          "(" + sci(e_curl / scale) + ")");
  }

  // (b) Shear.
  template <int dim>
  void
  shear()
  {
    const double       g = 0.8;
    const unsigned int n = 16;
    auto               s = make_solver<dim>(
      solver_text<dim>(n,
                       walls<dim>("y", dim == 2 ? "0.8*y; 0" : "0.8*y; 0; 0")));
    LambdaFunction<dim> u([&](const Point<dim> &p, unsigned int c, double) {
      return c == 0 ? g * p[1] : 0.0;
    });
    s->set_initial_velocity(u);
    double lambda_max = 0, e_z = 0, w_xy = 0;
    for_each_cell<dim>(
      *s, [&](const std::array<int, dim> &l, const Point<dim> &) {
        lambda_max            = std::max(lambda_max,
                              std::abs(swirling_strength<dim>(
                                cell_velocity_gradient<dim>(*s, l))));
        const unsigned int kz = (dim == 2 ? 0 : 2);
        e_z = std::max(e_z, std::abs(cell_vorticity<dim>(*s, l, kz) + g));
        for (unsigned int k = 0; k + 1 < n_vorticity(dim); ++k)
          w_xy = std::max(w_xy, std::abs(cell_vorticity<dim>(*s, l, k)));
      });
    lambda_max = Utilities::MPI::max(lambda_max, MPI_COMM_WORLD);
    e_z        = Utilities::MPI::max(e_z, MPI_COMM_WORLD);
    w_xy       = Utilities::MPI::max(w_xy, MPI_COMM_WORLD);
    deallog << dim << "D shear, g = " << g << ", " << n
            << " cells across: max lambda_ci = " << lambda_max << std::endl;
    check(lambda_max == 0,
          std::to_string(dim) + "D shear: lambda_ci = 0 exactly");
    check(e_z < 1e-13 * g,
          std::to_string(dim) + "D shear: omega_z = -g to 1e-13",
          "(" + sci(e_z / g) + ")");
    if (dim == 3)
      check(w_xy == 0, "3D shear: omega_x = omega_y = 0 exactly");
  }

  // (c) Lamb-Oseen (2D) and Burgers (3D) vortices.
  const double Gamma = 2 * M_PI, delta = 0.15, a = 1.0;

  /// v/r and v v'/r of the swirl at radius^2 @p r2 (no cancellation at
  /// small r).
  std::pair<double, double>
  swirl(const double r2)
  {
    const double s  = r2 / (delta * delta);
    const double F  = s < 1e-12 ? 1 - 0.5 * s : -std::expm1(-s) / s; // (1-E)/s
    const double c  = Gamma / (2 * M_PI * delta * delta);
    const double w  = c * F;                       // v / r
    const double dv = c * (-F + 2 * std::exp(-s)); // v'
    return {w, w * dv};
  }

  template <int dim>
  void
  vortex()
  {
    // The vortex axis: through c, along Q e_z (3D).
    Point<dim> c;
    c[0] = 0.03;
    c[1] = -0.02;
    Tensor<2, 3> Q;
    for (unsigned int k = 0; k < 3; ++k)
      Q[k][k] = 1;
    if (dim == 3)
      {
        c[2] = 0.01;
        Q    = Physics::Transformations::Rotations::rotation_matrix_3d(
          Point<3>(1, 1, 0) / std::sqrt(2.), 0.6);
      }
    auto local = [&](const Point<dim> &p) {
      Tensor<1, 3> x;
      for (unsigned int k = 0; k < dim; ++k)
        x[k] = p[k] - c[k];
      return transpose(Q) * x;
    };
    LambdaFunction<dim> u([&](const Point<dim> &p, unsigned int k, double) {
      const Tensor<1, 3> xi = local(p);
      const double       w  = swirl(xi[0] * xi[0] + xi[1] * xi[1]).first;
      Tensor<1, 3>       v({-w * xi[1], w * xi[0], 0});
      if (dim == 3)
        v += Tensor<1, 3>({-0.5 * a * xi[0], -0.5 * a * xi[1], a * xi[2]});
      return (Q * v)[k];
    });
    const std::string   name = dim == 2 ? "Lamb-Oseen" : "Burgers";
    deallog << dim << "D " << name << " vortex, Gamma = 2 pi, d = " << delta
            << (dim == 3 ? ", a = 1, axis tilted 0.6 rad about (1, 1, 0)" : "")
            << ": max error over the core r < d" << std::endl;
    std::vector<double> e_lambda, e_omega;
    for (const unsigned int n :
         (dim == 2 ? std::vector<unsigned int>{32, 64, 128} :
                     std::vector<unsigned int>{16, 32, 64}))
      {
        auto s = make_solver<dim>(solver_text<dim>(n, ""));
        s->set_initial_velocity(u);
        double el = 0, ew = 0, lambda_min = 1e300;
        for_each_cell<dim>(
          *s, [&](const std::array<int, dim> &l, const Point<dim> &x) {
            const Tensor<1, 3> xi = local(x);
            const double       r2 = xi[0] * xi[0] + xi[1] * xi[1];
            // The core, away from the periodic seams of the box.
            if (r2 >= delta * delta || xi.norm() > 0.35)
              return;
            const auto [w, vdv] = swirl(r2);
            (void)w;
            const double lambda_ex = std::sqrt(std::max(0.0, vdv));
            const double omega_z =
              Gamma / (M_PI * delta * delta) * std::exp(-r2 / (delta * delta));
            const double lambda =
              swirling_strength<dim>(cell_velocity_gradient<dim>(*s, l));
            lambda_min = std::min(lambda_min, lambda);
            el         = std::max(el, std::abs(lambda - lambda_ex));
            for (unsigned int k = 0; k < n_vorticity(dim); ++k)
              {
                const double exact = (dim == 2 ? omega_z : Q[k][2] * omega_z);
                ew =
                  std::max(ew, std::abs(cell_vorticity<dim>(*s, l, k) - exact));
              }
          });
        e_lambda.push_back(Utilities::MPI::max(el, MPI_COMM_WORLD));
        e_omega.push_back(Utilities::MPI::max(ew, MPI_COMM_WORLD));
        lambda_min = Utilities::MPI::min(lambda_min, MPI_COMM_WORLD);
        deallog << "  n = " << n
                << ": lambda_ci error = " << std::setprecision(4)
                << e_lambda.back() << ", vorticity error = " << e_omega.back()
                << " (peak lambda_ci = " << Gamma / (2 * M_PI * delta * delta)
                << ", omega = " << Gamma / (M_PI * delta * delta)
                << "), lambda_ci > 0 in the core: " << yes(lambda_min > 0)
                << std::setprecision(8) << std::endl;
      }
    for (unsigned int i = 1; i < e_lambda.size(); ++i)
      {
        const double ol = std::log2(e_lambda[i - 1] / e_lambda[i]),
                     ow = std::log2(e_omega[i - 1] / e_omega[i]);
        deallog << "  order lambda_ci = " << std::fixed << std::setprecision(2)
                << ol << ", order vorticity = " << ow << std::defaultfloat
                << std::setprecision(8) << std::endl;
        check(ol >= 1.8 && ol <= 2.2,
              std::to_string(dim) + "D " + name +
                ": lambda_ci order in [1.8, 2.2]");
        check(ow >= 1.8 && ow <= 2.2,
              std::to_string(dim) + "D " + name +
                ": vorticity order in [1.8, 2.2]");
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  rotation<2>();
  rotation<3>();
  shear<2>();
  shear<3>();
  vortex<2>();
  vortex<3>();
  return n_failed_checks() != 0;
}

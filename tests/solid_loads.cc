// External loads of a solid ('Solid/Loads'), quasi-static, neo-Hookean
// W = (G/2)(tr C - dim) - G ln J + (lambda_0/2)(ln J)^2, G = 1,
// lambda_0 = 10.
//
// 1. Uniaxial tension by dead tractions: a free block (rigid modes pinned)
//    with T = +-0.6 e_x on its ends deforms homogeneously; the stretches
//    solve P_11 = G(l1 - 1/l1) + lambda_0 ln J / l1 = T and
//    P_22 = G(l2 - 1/l2) + lambda_0 ln J / l2 = 0 with J = l1 l2^(dim-1)
//    (Newton, to round-off). Q1 is exact for a homogeneous deformation, so
//    the computed stretches match to the solver tolerance (checked 1e-8),
//    in 2D (plane strain) and 3D. A body force b = T/L along x on the block
//    held at x = 0 gives about half the end displacement of the traction T
//    (exactly half in linear elasticity without the clamp's lateral
//    restraint; measured 0.39 and 0.40): checked between 0.3 and 0.7, which
//    a wrong sign or a missing factor fails.
// 2. A thick-walled cylinder (2D plane strain ring, R_i = 0.5, R_o = 1)
//    under an internal follower pressure p = 0.3: the radial displacement
//    of the inner surface against the finite-strain solution of the radial
//    equilibrium equation dP_rr/dR + (P_rr - P_tt)/R = 0 with
//    sigma_rr(R_i) = -p, P_rr(R_o) = 0 (shooting with RK4 on 4000 steps,
//    converged to 1e-10 by halving), for 2, 3 and 4 refinements of a
//    12-cell ring: the error falls by 4 per refinement (second order: flat
//    faces on the circle and Q1; measured 8.1e-3, 2.1e-3, 5.1e-4) and is
//    below 1e-3 relative on the finest mesh. A dead traction of
//    the same size (not following the surface) gives a different answer:
//    the pressure's rotation with the surface matters at this strain.
// 3. The tangent with follower pressure, dead traction and body force
//    against central differences of the residual (e = 1e-6), in 2D and 3D,
//    at a deformed state: relative difference below 1e-6 (measured 4e-11 and
//    5e-11; with the pressure's load stiffness left out of the tangent the
//    2D difference is 1.9e-2).
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fdas/core/simulator.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>

#include "tests.h"

namespace
{
  const double G = 1, lambda0 = 10;

  /// First Piola stress P_ii of a diagonal F with stretches l_i.
  double
  piola(const double l, const double J)
  {
    return G * (l - 1 / l) + lambda0 * std::log(J) / l;
  }

  /// Exact uniaxial stretches (l1, l2) under the traction T.
  std::pair<double, double>
  uniaxial(const int dim, const double T)
  {
    double l1 = 1, l2 = 1;
    for (unsigned int it = 0; it < 100; ++it)
      {
        const auto residual = [&](const double a, const double b) {
          const double J = a * std::pow(b, dim - 1);
          return std::make_pair(piola(a, J) - T, piola(b, J));
        };
        const auto   r  = residual(l1, l2);
        const double e  = 1e-7;
        const auto   r1 = residual(l1 + e, l2), r2 = residual(l1, l2 + e);
        const double a11 = (r1.first - r.first) / e,
                     a12 = (r2.first - r.first) / e,
                     a21 = (r1.second - r.second) / e,
                     a22 = (r2.second - r.second) / e;
        const double det = a11 * a22 - a12 * a21;
        l1 -= (a22 * r.first - a12 * r.second) / det;
        l2 -= (-a21 * r.first + a11 * r.second) / det;
        if (std::abs(r.first) + std::abs(r.second) < 1e-15)
          break;
      }
    return {l1, l2};
  }

  std::string
  material()
  {
    return R"(
  subsection Material model
    set Model name = neo-Hookean
    subsection neo-Hookean
      set Shear modulus      = 1
      set Volumetric penalty = 10
    end
  end
)";
  }

  template <int dim>
  std::string
  block_scene(const std::string &loads, const std::string &hold)
  {
    std::ostringstream s;
    s << "set Dimension = " << dim << R"(
set End time  = 1
set Time step = 0.25
subsection Output
  set Directory = loads-test-output
  set Verbosity = quiet
end
subsection Solid
  set Time integrator = quasi-static
)" << hold
      << material() << R"(
  subsection Geometry
    set Model name = box
    subsection box
      set Origin                 = )"
      << (dim == 2 ? "0, 0" : "0, 0, 0") << R"(
      set Length                 = 1
      set Thickness              = 0.5
      set Width                  = 0.5
      set Cells along length     = 4
      set Cells across thickness = 2
      set Cells across width     = 2
    end
  end
  subsection Loads
)" << loads
      << R"(
  end
end
)";
    return s.str();
  }

  template <int dim>
  std::unique_ptr<fdas::Simulator<dim>>
  run(const std::string &text)
  {
    dealii::ParameterHandler prm;
    fdas::Simulator<dim>::declare_parameters(prm);
    prm.parse_input_from_string(text);
    auto simulator =
      std::make_unique<fdas::Simulator<dim>>(MPI_COMM_WORLD, prm);
    simulator->run();
    std::filesystem::remove_all("loads-test-output");
    return simulator;
  }

  template <int dim>
  void
  uniaxial_tension()
  {
    const double T     = 0.6;
    const auto   exact = uniaxial(dim, T);
    const auto   sim   = run<dim>(
      block_scene<dim>(dim == 2 ?
                             "set Dead traction = 0: -0.6*t; 0 | 1: 0.6*t; 0" :
                             "set Dead traction = 0: -0.6*t; 0; 0 | 1: 0.6*t; 0; 0",
                       "set Pin rigid body modes = true"));
    const auto        &solid = *sim->solid();
    dealii::Point<dim> a, b, c;
    b[0] = 1;
    c[1] = 0.5;
    const double l1 =
      1 + (solid.point_displacement(b)[0] - solid.point_displacement(a)[0]);
    const double l2 =
      1 +
      (solid.point_displacement(c)[1] - solid.point_displacement(a)[1]) / 0.5;
    dealii::deallog << dim << "D uniaxial T = 0.6: exact stretches "
                    << exact.first << ' ' << exact.second << std::endl;
    check(std::abs(l1 - exact.first) < 1e-8 &&
            std::abs(l2 - exact.second) < 1e-8,
          std::to_string(dim) +
            "D dead traction: homogeneous stretches = closed form (1e-8)",
          std::to_string(l1) + " " + std::to_string(l2));

    // The same total load as a body force b = T / L on a block clamped at
    // x = 0: the stretch grows from T at the clamp to 0 at the free end, so
    // the end displacement lies between those of tractions 0 and T.
    const auto sim2 =
      run<dim>(block_scene<dim>(dim == 2 ? "set Body force = 0.6*t; 0" :
                                           "set Body force = 0.6*t; 0; 0",
                                "set Clamped boundary ids = 0"));
    const double ratio =
      sim2->solid()->point_displacement(b)[0] / (exact.first - 1);
    dealii::deallog << dim << "D body force T/L, clamped: end displacement / "
                    << "that of the traction T = " << ratio << std::endl;
    check(ratio > 0.3 && ratio < 0.7,
          std::to_string(dim) +
            "D body force: end displacement about half that of the end "
            "traction of the same total (0.3 ... 0.7)");
  }

  /// Inner radial displacement of the ring by shooting on the radial
  /// equilibrium equation, with @p n RK4 steps.
  double
  ring_reference(const double p, const unsigned int n)
  {
    const double A = 0.5, B = 1;
    // State (r, l_r); l_t = r / R, J = l_r l_t (plane strain: l_z = 1).
    const auto dP =
      [](const double lr, const double lt, double &dr, double &dt) {
        const double J = lr * lt;
        dr = G * (1 + 1 / (lr * lr)) + lambda0 * (1 - std::log(J)) / (lr * lr);
        dt = lambda0 / (lr * lt);
      };
    const auto rhs = [&](const double R,
                         const double r,
                         const double lr,
                         double      &dr_dR,
                         double      &dlr_dR) {
      const double lt = r / R, J = lr * lt;
      double       Pr_lr, Pr_lt;
      dP(lr, lt, Pr_lr, Pr_lt);
      const double Prr = piola(lr, J), Ptt = piola(lt, J);
      dr_dR  = lr;
      dlr_dR = (-(Prr - Ptt) / R - Pr_lt * (lr - lt) / R) / Pr_lr;
    };
    // For an inner radius a: l_r at R = A from sigma_rr = P_rr / l_t = -p,
    // integrate, return P_rr(B).
    const auto shoot = [&](const double a) {
      const double lt = a / A;
      double       lr = 1;
      for (unsigned int it = 0; it < 100; ++it)
        {
          double d1, d2;
          dP(lr, lt, d1, d2);
          const double f = piola(lr, lr * lt) + p * lt;
          lr -= f / d1;
          if (std::abs(f) < 1e-15)
            break;
        }
      double       r = a;
      const double h = (B - A) / n;
      for (unsigned int i = 0; i < n; ++i)
        {
          const double R = A + i * h;
          double       k1r, k1l, k2r, k2l, k3r, k3l, k4r, k4l;
          rhs(R, r, lr, k1r, k1l);
          rhs(R + h / 2, r + h / 2 * k1r, lr + h / 2 * k1l, k2r, k2l);
          rhs(R + h / 2, r + h / 2 * k2r, lr + h / 2 * k2l, k3r, k3l);
          rhs(R + h, r + h * k3r, lr + h * k3l, k4r, k4l);
          r += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
          lr += h / 6 * (k1l + 2 * k2l + 2 * k3l + k4l);
        }
      return piola(lr, lr * r / B);
    };
    double a0 = A, a1 = 1.01 * A, f0 = shoot(a0), f1 = shoot(a1);
    for (unsigned int it = 0; it < 100 && std::abs(f1) > 1e-14; ++it)
      {
        const double a2 = a1 - f1 * (a1 - a0) / (f1 - f0);
        a0 = a1, f0 = f1, a1 = a2, f1 = shoot(a1);
      }
    return a1 - A;
  }

  std::string
  ring_scene(const unsigned int refinements, const std::string &load)
  {
    std::ostringstream s;
    s << R"(set Dimension = 2
set End time  = 1
set Time step = 0.25
subsection Output
  set Directory = loads-test-output
  set Verbosity = quiet
end
subsection Solid
  set Time integrator      = quasi-static
  set Pin rigid body modes = true
)" << material()
      << R"(
  subsection Geometry
    set Model name = shell
    subsection shell
      set Inner radius       = 0.5
      set Outer radius       = 1
      set Cells around       = 12
      set Global refinements = )"
      << refinements << R"(
    end
  end
  subsection Loads
    )" << load
      << R"(
  end
end
)";
    return s.str();
  }

  /// Mean radial displacement of the inner surface's vertices.
  double
  inner_displacement(const fdas::Solid::SolidBody<2> &solid)
  {
    double       sum = 0;
    unsigned int n   = 0;
    for (const auto &cell : solid.get_dof_handler().active_cell_iterators())
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == 0)
          for (const auto v : cell->face(f)->vertex_indices())
            {
              const dealii::Point<2> X = cell->face(f)->vertex(v);
              const auto             u = solid.point_displacement(X);
              sum += (u[0] * X[0] + u[1] * X[1]) / X.norm();
              ++n;
            }
    return sum / n;
  }

  void
  thick_cylinder()
  {
    const double p         = 0.3;
    const double reference = ring_reference(p, 4000);
    const double check_ref = ring_reference(p, 8000);
    dealii::deallog << "ring: reference inner displacement " << reference
                    << " (RK4 4000 vs 8000 steps: "
                    << (std::abs(reference - check_ref) < 1e-10 ?
                          "agree to 1e-10" :
                          "DIFFER")
                    << ")" << std::endl;
    std::vector<double> errors;
    for (const unsigned int r : {2u, 3u, 4u})
      {
        const auto sim =
          run<2>(ring_scene(r, "set Follower pressure = 0: 0.3*t"));
        const double u = inner_displacement(*sim->solid());
        errors.push_back(std::abs(u - reference) / reference);
        dealii::deallog << "ring, " << r << " refinements: relative error "
                        << errors.back() << std::endl;
      }
    const double ratio1 = errors[0] / errors[1], ratio2 = errors[1] / errors[2];
    check(ratio1 > 3 && ratio1 < 5.5 && ratio2 > 3 && ratio2 < 5.5,
          "follower pressure on the ring: second-order convergence to the "
          "radial solution",
          std::to_string(ratio1) + " " + std::to_string(ratio2));
    check(errors[2] < 1e-3,
          "follower pressure on the ring: finest relative error < 1e-3");

    // A dead load of the same magnitude, +p N on the inner surface in the
    // reference normal (pointing out of the body, into the hole: N = -X/|X|
    // gives traction -p N = p X / |X| outward).
    const auto   sim  = run<2>(ring_scene(
      4,
      "set Dead traction = 0: 0.3*t*x/sqrt(x*x+y*y); 0.3*t*y/sqrt(x*x+y*y)"));
    const double dead = inner_displacement(*sim->solid());
    check(std::abs(dead - reference) / reference > 10 * errors[2],
          "a dead traction of the same size differs from the follower "
          "pressure by more than ten times the discretisation error",
          std::to_string(dead));
  }

  template <int dim>
  void
  tangent_check()
  {
    const auto sim = run<dim>(
      block_scene<dim>("set Follower pressure = 3: 0.2*t*(1+x) | 0: 0.1*t\n"
                       "set Dead traction = 1: 0.3*t; -0.1*t" +
                         std::string(dim == 3 ? "; 0.05*t" : "") +
                         "\nset Body force = 0; -0.2*t" +
                         std::string(dim == 3 ? "; 0" : ""),
                       "set Clamped boundary ids = 2"));
    auto &solid = const_cast<fdas::Solid::SolidBody<dim> &>(*sim->solid());
    typename fdas::Solid::SolidBody<dim>::VectorType v(solid.displacement());
    std::mt19937                                     gen(5);
    std::uniform_real_distribution<double>           uniform(-1, 1);
    for (const auto i : v.locally_owned_elements())
      v[i] = uniform(gen);
    v.compress(dealii::VectorOperation::insert);
    const double error = solid.tangent_error(v, 1e-6);
    check(error < 1e-6,
          std::to_string(dim) +
            "D tangent with follower pressure = central differences (1e-6)",
          std::to_string(error));
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log(6);
  dealii::deallog.depth_file(1);
  uniaxial_tension<2>();
  uniaxial_tension<3>();
  thick_cylinder();
  tangent_check<2>();
  tangent_check<3>();
  return n_failed_checks() == 0 ? 0 : 1;
}

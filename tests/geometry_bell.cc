// Bell geometry. (1) A hemispherical shell: volume and surface areas converge
// to the closed forms under refinement; body coordinates of points built
// from (theta, phi, q) are exact (s = R theta, zeta = q h). (2) The paper's
// oblate bell with a thickened top: arc length to the rim = a E(m) (complete
// elliptic integral), apex thickness h + epsilon, body coordinates against an
// independent construction, volume against an independent (Pappus) quadrature.
// (3) A non-axisymmetric cap (R1 != R3): the inversion recovers (theta, phi,
// q). (4) InputErrors: 2D, a wall thicker than the radius.
#include <fdas/solid/geometry/interface.h>

#include "plugin_test_tools.h"
#include "tests.h"

using namespace dealii;
using fdas::Geometry::Interface;

namespace
{
  // Independent reference implementation (Simpson rule, not Gauss).
  struct Reference
  {
    double R1, R2, R3, h, eps, fraction, opening;

    double
    arc(const double theta, const double phi) const
    {
      const double A = R1 * R1 * std::cos(phi) * std::cos(phi) +
                       R3 * R3 * std::sin(phi) * std::sin(phi);
      const unsigned int n = 2000;
      double             s = 0;
      for (unsigned int i = 0; i <= n; ++i)
        {
          const double t = theta * i / n;
          const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
          s += w * std::sqrt(A * std::cos(t) * std::cos(t) +
                             R2 * R2 * std::sin(t) * std::sin(t));
        }
      return s * theta / n / 3;
    }
    double
    thickness(const double theta, const double phi) const
    {
      const double st = fraction * arc(opening, phi), s = arc(theta, phi);
      if (eps == 0 || s >= st)
        return h;
      return h + eps * std::pow(1 - (s / st) * (s / st), 2);
    }
    Tensor<1, 3>
    normal(const double theta, const double phi) const
    {
      Tensor<1, 3> n({std::sin(theta) * std::cos(phi) / R1,
                      std::cos(theta) / R2,
                      std::sin(theta) * std::sin(phi) / R3});
      return n / n.norm();
    }
    Tensor<1, 3>
    tangent(const double theta, const double phi) const
    {
      Tensor<1, 3> t({R1 * std::cos(theta) * std::cos(phi),
                      -R2 * std::sin(theta),
                      R3 * std::cos(theta) * std::sin(phi)});
      return t / t.norm();
    }
    Point<3>
    point(const double theta, const double phi, const double q) const
    {
      const Point<3> S(R1 * std::sin(theta) * std::cos(phi),
                       R2 * std::cos(theta),
                       R3 * std::sin(theta) * std::sin(phi));
      return S - (1 - q) * thickness(theta, phi) * normal(theta, phi);
    }
    // Axisymmetric (R1 = R3) shell volume by Pappus: 2 pi * integral of the
    // distance to the axis over the meridian section (theta, d), with
    // composite 3-point Gauss in theta and 2-point Gauss in d (exact in d).
    double
    volume() const
    {
      const unsigned int n     = 2000;
      const double       gp[3] = {-std::sqrt(0.6), 0, std::sqrt(0.6)};
      const double       gw[3] = {5. / 9, 8. / 9, 5. / 9};
      double             V     = 0;
      for (unsigned int k = 0; k < n; ++k)
        for (unsigned int i = 0; i < 3; ++i)
          {
            const double dt = opening / n;
            const double th = (k + 0.5 + 0.5 * gp[i]) * dt;
            const double t  = thickness(th, 0);
            for (int j = -1; j <= 1; j += 2)
              {
                const double d = 0.5 * t * (1 + j / std::sqrt(3.));
                // (r, y)(theta, d) = S - d n in the meridian plane phi = 0.
                const auto map = [&](const double a, const double b) {
                  const Tensor<1, 3> n = normal(a, 0);
                  return Point<2>(R1 * std::sin(a) - b * n[0],
                                  R2 * std::cos(a) - b * n[1]);
                };
                const double   e  = 1e-6;
                const Point<2> p  = map(th, d);
                const auto     xt = (map(th + e, d) - map(th - e, d)) / (2 * e);
                const auto     xd = (map(th, d + e) - map(th, d - e)) / (2 * e);
                const double   J  = std::abs(xt[0] * xd[1] - xt[1] * xd[0]);
                V += 2 * M_PI * p[0] * J * gw[i] * 0.5 * dt * 0.5 * t;
              }
          }
      return V;
    }
  };

  std::string
  bell_prm(const Reference   &r,
           const unsigned int refinements,
           const unsigned int layers)
  {
    return "set Semi-axis R1 = " + std::to_string(r.R1) +
           "\nset Semi-axis R2 = " + std::to_string(r.R2) +
           "\nset Semi-axis R3 = " + std::to_string(r.R3) +
           "\nset Thickness = " + std::to_string(r.h) +
           "\nset Top thickening = " + std::to_string(r.eps) +
           "\nset Thickened fraction = " + std::to_string(r.fraction) +
           "\nset Opening angle = " + std::to_string(r.opening * 180 / M_PI) +
           "\nset Global refinements = " + std::to_string(refinements) +
           "\nset Cells across thickness = " + std::to_string(layers);
  }

  // Body coordinates of points built from (theta, phi, q) against the
  // reference.
  void
  check_points(const Interface<3> &geometry,
               const Reference    &ref,
               const std::string  &name)
  {
    double max_error = 0;
    for (const double theta : {0., 0.05, 0.4, 0.9, 0.999 * ref.opening})
      for (const double phi : {0., 1., 2.5, -2.})
        for (const double q : {0., 0.3, 1.})
          {
            const auto b = geometry.body_coordinates(ref.point(theta, phi, q));
            const double t = ref.thickness(theta, phi);
            // At the apex phi is undefined: the plugin uses phi = 0 there
            // (tangent e_x), which matters for the length when R1 != R3.
            const double phi_length = theta > 0 ? phi : 0.;
            double       e          = std::abs(b.s - ref.arc(theta, phi)) +
                       std::abs(b.length - ref.arc(ref.opening, phi_length)) +
                       std::abs(b.zeta - q * t) + std::abs(b.thickness - t) +
                       (b.normal - ref.normal(theta, phi)).norm();
            if (theta > 0)
              e += (b.tangent - ref.tangent(theta, phi)).norm();
            else
              e += std::abs(b.tangent[0] - 1);
            if (e > 1e-8)
              deallog << "error " << fmt(e) << " at theta " << theta << " phi "
                      << phi << " q " << q << std::endl;
            max_error = std::max(max_error, e);
          }
    deallog << name << ": max error of body coordinates "
            << (max_error < 1e-8 ? "< 1e-8" : fmt(max_error)) << std::endl;
    check(max_error < 1e-8, name + " body coordinates");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;

  {
    deallog << "hemispherical shell R = 0.5, h = 0.05" << std::endl;
    const Reference ref{0.5, 0.5, 0.5, 0.05, 0, 0.5, M_PI / 2};
    const double    R = 0.5, h = 0.05, Ri = R - h;
    const double    V_exact = 2. / 3 * M_PI * (R * R * R - Ri * Ri * Ri);
    check(std::abs(ref.volume() - V_exact) < 1e-9 * V_exact,
          "reference quadrature reproduces the hemispherical shell volume");
    const double exact[4]    = {M_PI * (R * R - Ri * Ri),
                                0,
                                2 * M_PI * Ri * Ri,
                                2 * M_PI * R * R};
    double       previous[4] = {1e300, 1e300, 1e300, 1e300};
    for (unsigned int r = 2; r <= 4; ++r)
      {
        const auto geometry =
          make_plugin<Interface<3>>("bell", bell_prm(ref, r, 1));
        Triangulation<3> tria;
        geometry->create_coarse_mesh(tria);
        const double e_V =
          std::abs(GridTools::volume(tria) - V_exact) / V_exact;
        const auto areas = boundary_areas(tria);
        deallog << "refinements " << r << " cells " << tria.n_active_cells()
                << " relative errors: volume " << fmt(e_V, 2);
        bool converging = e_V < previous[1];
        previous[1]     = e_V;
        for (const unsigned int id : {0u, 2u, 3u})
          {
            const double e = std::abs(areas.at(id) - exact[id]) / exact[id];
            deallog << " area(" << id << ") " << fmt(e, 2);
            converging &= e < previous[id];
            previous[id] = e;
          }
        deallog << std::endl;
        check(areas.size() == 3, "boundary ids 0, 2, 3 only");
        check(converging, "volume and areas converge");
        check(all_cells_positive(tria), "no inverted cells");
        if (r == 4)
          check(e_V < 4e-3, "volume within 0.4% at 4 refinements");
        if (r == 2)
          check(valid_p4est_coarse_mesh(tria), "p4est coarse mesh");
      }
    const auto geometry =
      make_plugin<Interface<3>>("bell", bell_prm(ref, 1, 1));
    // Closed forms on the sphere: s = R theta, length = pi R / 2.
    const auto b = geometry->body_coordinates(ref.point(0.7, 0.3, 0.4));
    deallog << "theta 0.7, phi 0.3, q 0.4: s " << fmt(b.s)
            << " (R theta = " << fmt(0.35) << ") length " << fmt(b.length)
            << " zeta " << fmt(b.zeta) << " normal " << fmt(b.normal)
            << std::endl;
    check(std::abs(b.s - 0.35) < 1e-12 &&
            std::abs(b.length - M_PI / 4) < 1e-12 &&
            std::abs(b.zeta - 0.02) < 1e-12,
          "sphere: s = R theta, length = pi R/2, zeta = q h");
    check_points(*geometry, ref, "sphere");
  }

  {
    deallog << "paper's bell R1 = R3 = 0.5, R2 = 0.25, h = 0.03, epsilon = 0.1"
            << std::endl;
    const Reference ref{0.5, 0.25, 0.5, 0.03, 0.1, 0.5, M_PI / 2};
    const auto      geometry =
      make_plugin<Interface<3>>("bell", bell_prm(ref, 3, 2));
    // Quarter of the ellipse perimeter: a E(m), m = 1 - b^2/a^2 = 0.75,
    // E(0.75) = 1.2110560275684595.
    const double quarter = 0.5 * 1.2110560275684595;
    const auto   apex    = geometry->body_coordinates(Point<3>(0, 0.25, 0));
    const auto   rim     = geometry->body_coordinates(Point<3>(0, 0, 0.49));
    deallog << "arc length to the rim " << fmt(apex.length, 10)
            << " apex thickness " << fmt(apex.thickness) << " rim thickness "
            << fmt(rim.thickness) << " rim s " << fmt(rim.s, 10) << std::endl;
    check(std::abs(apex.length - quarter) < 1e-12 &&
            std::abs(rim.s - quarter) < 1e-10,
          "arc length = a E(m)");
    check(std::abs(apex.thickness - 0.13) < 1e-14 && apex.s == 0 &&
            std::abs(apex.zeta - 0.13) < 1e-12 && apex.normal[1] == 1,
          "apex: thickness h + epsilon, on the outer surface");
    check(std::abs(rim.thickness - 0.03) < 1e-14 &&
            std::abs(rim.zeta - 0.02) < 1e-10,
          "rim: thickness h");
    check_points(*geometry, ref, "paper bell");

    const double V_ref    = ref.volume();
    double       previous = 1e300;
    for (unsigned int r = 2; r <= 4; ++r)
      {
        const auto g = make_plugin<Interface<3>>("bell", bell_prm(ref, r, 2));
        Triangulation<3> tria;
        g->create_coarse_mesh(tria);
        const double e = std::abs(GridTools::volume(tria) - V_ref) / V_ref;
        deallog << "refinements " << r << " relative volume error " << fmt(e, 2)
                << std::endl;
        check(e < previous && all_cells_positive(tria),
              "volume converges, no inverted cells");
        previous = e;
        if (r == 4)
          check(e < 4e-3, "volume within 0.4% at 4 refinements");
      }
    deallog << "shell volume (reference quadrature) " << fmt(V_ref)
            << std::endl;
  }

  {
    deallog << "non-axisymmetric cap R1 = 0.5, R2 = 0.3, R3 = 0.4, opening 120"
            << std::endl;
    const Reference ref{0.5, 0.3, 0.4, 0.04, 0.05, 0.4, 2 * M_PI / 3};
    const auto      geometry =
      make_plugin<Interface<3>>("bell", bell_prm(ref, 2, 2));
    Triangulation<3> tria;
    geometry->create_coarse_mesh(tria);
    check(all_cells_positive(tria) && valid_p4est_coarse_mesh(tria),
          "valid mesh");
    check_points(*geometry, ref, "ellipsoidal cap");
    // Every vertex must be recovered with q in [0, 1] and theta in range.
    bool ok = true;
    for (const auto &v : tria.get_vertices())
      {
        const auto b = geometry->body_coordinates(v);
        ok &= b.zeta > -1e-10 && b.zeta < b.thickness + 1e-10 &&
              b.s < b.length + 1e-10;
      }
    check(ok, "all vertices: 0 <= zeta <= thickness, s <= length");
  }

  {
    const std::string m1 = expect_exception<fdas::InputError>(
      [] { make_plugin<Interface<2>>("bell", ""); });
    deallog << m1 << std::endl;
    check(m1.find("3D") != std::string::npos, "bell in 2D is an InputError");
    const std::string m2 = expect_exception<fdas::InputError>([] {
      const auto g = make_plugin<Interface<3>>(
        "bell",
        "set Semi-axis R2 = 0.5\nset Thickness = 0.7\nset Global refinements = 1");
      Triangulation<3> tria;
      g->create_coarse_mesh(tria);
    });
    deallog << m2 << std::endl;
    check(m2.find("Thickness") != std::string::npos,
          "a wall thicker than the curvature radius is an InputError");
  }
  return n_failed_checks() != 0;
}

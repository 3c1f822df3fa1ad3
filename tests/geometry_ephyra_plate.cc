// The ephyra (baby jellyfish, seed paper Fig. 15) and the plate of Fig. 10.
//
// Ephyra: the planform is the disk r <= R and n arm rectangles
// {0 <= u <= R + L, |v| <= w/2}, of area
//   A = pi R^2 + n [w (R + L) - (w/2) sqrt(R^2 - w^2/4) - R^2 asin(w/(2R))].
// The mesh replaces each rim arc between two arms by 2^(r+1) equal chords
// (r refinements) and is exact elsewhere, so volume, face areas and the
// volume of each arm (the cells outside r = R) are known in closed form
// (checked to 1e-12 relative, i.e. round-off), and the volume converges to
// h A with the polygon's error ratio 4 per refinement. Also: boundary ids on
// the right faces, all vertices inside the planform, the vertex set and the
// boundary faces of each id invariant under rotation by 2 pi / n and under
// the mirror planes (but not under rotation by pi / n), n connected arms on
// their axes, body coordinates, other arm counts and widths, p4est.
// Box: the paper's Fig. 10 plate (1, 0.03, 0.25) with 84 x 3 x 21 bricks.
// Input errors: overlapping arms, 2D.
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <fdas/solid/geometry/interface.h>

#include <algorithm>
#include <functional>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "plugin_test_tools.h"
#include "tests.h"

using namespace dealii;
using fdas::Geometry::Interface;

namespace
{
  struct Ephyra
  {
    double       R = 0.25, L = 0.25, w = 0.12, h = 0.03;
    unsigned int n = 8;
    Point<3>     c = Point<3>(0.1, 0.2, -0.3);

    std::string
    settings(const unsigned int refinements,
             const std::string &extra = "") const
    {
      std::ostringstream s;
      s << std::setprecision(17) << "set Center = " << c[0] << ", " << c[1]
        << ", " << c[2] << "\nset Disk radius = " << R
        << "\nset Number of arms = " << n << "\nset Arm length = " << L
        << "\nset Arm width = " << w << "\nset Thickness = " << h
        << "\nset Global refinements = " << refinements
        << "\nset Cells across thickness = 2\n"
        << extra;
      return s.str();
    }
    double
    beta() const
    {
      return std::asin(w / (2 * R));
    }
    double
    x_A() const
    {
      return std::sqrt(R * R - w * w / 4);
    }
    /// Area of one arm beyond the circle.
    double
    arm_area() const
    {
      return w * (R + L) - 0.5 * w * x_A() - R * R * beta();
    }
    double
    planform_area() const
    {
      return M_PI * R * R + n * arm_area();
    }
    /// Area between an arc of angle d and its chord.
    double
    segment(const double d) const
    {
      return 0.5 * R * R * (d - std::sin(d));
    }
    /// Chord angle on the rim between two arms after r refinements.
    double
    rim_chord_angle(const unsigned int r) const
    {
      return (M_PI / n - beta()) / (1 << r);
    }
    /// The mesh's planform: the rim arcs replaced by their chords.
    double
    mesh_area(const unsigned int r) const
    {
      return planform_area() - 2. * n * (1 << r) * segment(rim_chord_angle(r));
    }
    /// Distance from the axis, position (u, v) in the nearest arm's frame.
    void
    locate(const Point<3> &X, double &r, double &u, double &v) const
    {
      const double dx = X[0] - c[0], dz = X[2] - c[2];
      r                = std::hypot(dx, dz);
      const double a   = 2 * M_PI / n;
      const double phi = a * std::round(std::atan2(dz, dx) / a);
      u                = dx * std::cos(phi) + dz * std::sin(phi);
      v                = -dx * std::sin(phi) + dz * std::cos(phi);
    }
  };

  /// True if map(p) is within tol of a point of @p points for every p.
  bool
  invariant(const std::vector<Point<3>>                     &points,
            const std::function<Point<3>(const Point<3> &)> &map,
            const double                                     tol)
  {
    std::vector<Point<3>> sorted = points;
    std::sort(sorted.begin(), sorted.end(), [](const auto &a, const auto &b) {
      return a[0] < b[0];
    });
    for (const auto &p : points)
      {
        const Point<3> q     = map(p);
        auto           it    = std::lower_bound(sorted.begin(),
                                   sorted.end(),
                                   q[0] - tol,
                                   [](const Point<3> &a, const double x) {
                                     return a[0] < x;
                                   });
        bool           found = false;
        for (; it != sorted.end() && (*it)[0] <= q[0] + tol && !found; ++it)
          found = (*it).distance(q) < tol;
        if (!found)
          return false;
      }
    return true;
  }

  Point<3>
  rotate_about_axis(const Point<3> &X, const Point<3> &c, const double angle)
  {
    const double dx = X[0] - c[0], dz = X[2] - c[2];
    return Point<3>(c[0] + dx * std::cos(angle) - dz * std::sin(angle),
                    X[1],
                    c[2] + dx * std::sin(angle) + dz * std::cos(angle));
  }

  /// Checks one ephyra mesh; returns its volume.
  double
  check_ephyra(const Ephyra      &e,
               const unsigned int r,
               const unsigned int m,
               const bool         verbose)
  {
    const auto geometry = make_plugin<Interface<3>>(
      "ephyra",
      e.settings(r, m > 0 ? "set Cells along arm = " + std::to_string(m) : ""));
    Triangulation<3> tria;
    geometry->create_coarse_mesh(tria);
    const unsigned int m_used =
      m > 0 ? m : std::max(1l, std::lround(2 * e.L / e.w)); // automatic
    const double      tol  = 1e-12 * (e.R + e.L);
    const double      V    = GridTools::volume(tria);
    const double      Vm   = e.h * e.mesh_area(r);
    const double      N    = 1 << r;
    const double      d_g  = e.rim_chord_angle(r);
    const std::string name = " (n " + std::to_string(e.n) + ", w " + fmt(e.w) +
                             ", r " + std::to_string(r) + ")";
    if (verbose)
      deallog << "refinements " << r << " cells " << tria.n_active_cells()
              << " volume " << fmt(V) << std::endl;
    check(tria.n_active_cells() ==
            e.n * (8 + 2 * m_used) * (1u << (2 * r)) * 2u,
          "cell count n (8 + 2 m) 4^r 2" + name);
    check(std::abs(V - Vm) < 1e-12 * Vm,
          "volume = h * (planform with chords on the rim)" + name);

    const auto areas = boundary_areas(tria);
    const auto area  = [&areas](const types::boundary_id id) {
      return areas.count(id) ? areas.at(id) : -1.;
    };
    if (verbose)
      deallog << "areas: rim " << fmt(area(0)) << " arm sides " << fmt(area(1))
              << " bottom " << fmt(area(2)) << " top " << fmt(area(3))
              << " tips " << fmt(area(4)) << std::endl;
    const double expected[5] = {e.h * 2 * e.n * N * 2 * e.R * std::sin(d_g / 2),
                                e.h * 2 * e.n * (e.R + e.L - e.x_A()),
                                e.mesh_area(r),
                                e.mesh_area(r),
                                e.h * e.n * e.w};
    bool         areas_ok    = areas.size() == 5;
    for (unsigned int i = 0; i < 5 && areas_ok; ++i)
      areas_ok = std::abs(areas.at(i) - expected[i]) < 1e-12 * expected[i];
    check(areas_ok,
          "boundary ids 0 rim, 1 sides, 2 bottom, 3 top, 4 tips with exact "
          "areas" +
            name);

    // Every face of each id where it belongs; every vertex in the planform.
    bool ids_ok = true, inside = true;
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          for (unsigned int i = 0; i < face->n_vertices(); ++i)
            {
              const Point<3> X = face->vertex(i);
              double         s, u, v;
              e.locate(X, s, u, v);
              const double y = X[1] - e.c[1];
              switch (face->boundary_id())
                {
                  case 0:
                    ids_ok &= std::abs(s - e.R) < tol;
                    break;
                  case 1:
                    ids_ok &= std::abs(std::abs(v) - e.w / 2) < tol &&
                              u > e.x_A() - tol;
                    break;
                  case 2:
                    ids_ok &= std::abs(y + e.h / 2) < tol;
                    break;
                  case 3:
                    ids_ok &= std::abs(y - e.h / 2) < tol;
                    break;
                  case 4:
                    ids_ok &= std::abs(u - (e.R + e.L)) < tol;
                    break;
                  default:
                    ids_ok = false;
                }
            }
    for (const auto &X : tria.get_vertices())
      {
        double s, u, v;
        e.locate(X, s, u, v);
        inside &= std::abs(X[1] - e.c[1]) < e.h / 2 + tol &&
                  (s < e.R + tol ||
                   (u < e.R + e.L + tol && std::abs(v) < e.w / 2 + tol));
      }
    check(ids_ok, "boundary ids on the rim, sides, bottom, top, tips" + name);
    check(inside, "all vertices in the planform, |y - y_c| <= h/2" + name);

    // Symmetry of the vertex set and of the boundary faces of each id.
    // Transfinite interpolation places the interior vertices with a Newton
    // iteration: images agree to about 3e-12 (vertices are >= 1e-3 apart).
    const double                 sym_tol  = 1e-10 * (e.R + e.L);
    const std::vector<Point<3>> &vertices = tria.get_vertices();
    const Point<3>               c        = e.c;
    const double                 a        = 2 * M_PI / e.n;
    check(invariant(
            vertices,
            [&](const Point<3> &X) { return rotate_about_axis(X, c, a); },
            sym_tol) &&
            invariant(
              vertices,
              [&](const Point<3> &X) {
                return Point<3>(X[0], X[1], 2 * c[2] - X[2]);
              },
              sym_tol) &&
            invariant(
              vertices,
              [&](const Point<3> &X) {
                return Point<3>(X[0], 2 * c[1] - X[1], X[2]);
              },
              sym_tol),
          "vertices invariant under rotation by 2 pi/n and the mirrors "
          "z -> -z, y -> -y" +
            name);
    check(!invariant(
            vertices,
            [&](const Point<3> &X) { return rotate_about_axis(X, c, a / 2); },
            sym_tol),
          "vertices not invariant under rotation by pi/n" + name);
    std::map<types::boundary_id, std::vector<Point<3>>> face_centers;
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          face_centers[face->boundary_id()].push_back(face->center());
    bool faces_ok = true;
    for (const auto &[id, centers] : face_centers)
      faces_ok &= invariant(
        centers,
        [&](const Point<3> &X) { return rotate_about_axis(X, c, a); },
        sym_tol);
    check(faces_ok,
          "boundary faces of each id invariant under rotation by 2 pi/n" +
            name);

    // The arms: connected pieces of the cells outside r = R, each of the
    // exact volume, centred on an arm axis phi_k = 2 pi k / n.
    std::vector<int>      piece(tria.n_active_cells(), -1);
    std::vector<double>   piece_volume;
    std::vector<Point<3>> piece_centroid;
    const auto            outside = [&](const auto &cell) {
      return std::hypot(cell->center()[0] - c[0], cell->center()[2] - c[2]) >
             e.R;
    };
    for (const auto &cell : tria.active_cell_iterators())
      if (outside(cell) && piece[cell->active_cell_index()] < 0)
        {
          const int id = piece_volume.size();
          piece_volume.push_back(0);
          piece_centroid.emplace_back();
          std::vector<Triangulation<3>::cell_iterator> stack = {cell};
          piece[cell->active_cell_index()]                   = id;
          while (!stack.empty())
            {
              const auto k = stack.back();
              stack.pop_back();
              piece_volume[id] += k->measure();
              piece_centroid[id] += k->measure() * k->center();
              for (const unsigned int f : k->face_indices())
                if (!k->at_boundary(f))
                  {
                    const auto nb = k->neighbor(f);
                    if (outside(nb) && piece[nb->active_cell_index()] < 0)
                      {
                        piece[nb->active_cell_index()] = id;
                        stack.push_back(nb);
                      }
                  }
            }
        }
    const double V_arm = e.h * (e.arm_area() + 2 * N * e.segment(e.beta() / N));
    bool         arms_ok = piece_volume.size() == e.n;
    std::set<long> directions;
    for (unsigned int i = 0; i < piece_volume.size() && arms_ok; ++i)
      {
        const Point<3> g     = piece_centroid[i] / piece_volume[i];
        const double   angle = std::atan2(g[2] - c[2], g[0] - c[0]) / a;
        arms_ok &= std::abs(piece_volume[i] - V_arm) < 1e-12 * V_arm &&
                   std::abs(angle - std::round(angle)) < 1e-10 &&
                   std::abs(g[1] - c[1]) < tol;
        directions.insert((std::lround(angle) + e.n) % e.n);
      }
    if (verbose)
      deallog << "arms: " << piece_volume.size()
              << " connected pieces outside r = R, volume of each "
              << fmt(piece_volume.empty() ? 0. : piece_volume[0]) << std::endl;
    check(arms_ok && directions.size() == e.n,
          "n arms, each of the exact volume, one on each axis" + name);
    check(all_cells_positive(tria), "no inverted cells" + name);
    check(valid_p4est_coarse_mesh(tria), "p4est coarse mesh" + name);

    if (verbose && r == 2)
      {
        const double phi = 2 * M_PI / e.n;
        const auto   b   = geometry->body_coordinates(
          c + Point<3>(0.4 * std::cos(phi), 0.005, 0.4 * std::sin(phi)));
        deallog << "body coordinates in arm 1: s " << fmt(b.s) << " length "
                << fmt(b.length) << " zeta " << fmt(b.zeta) << " thickness "
                << fmt(b.thickness) << " tangent " << fmt(b.tangent)
                << " normal " << fmt(b.normal) << std::endl;
        check(std::abs(b.s - 0.4) < 1e-14 && b.length == e.R + e.L &&
                std::abs(b.zeta - 0.02) < 1e-14 && b.thickness == e.h &&
                std::abs(b.tangent[0] - std::cos(phi)) < 1e-14 &&
                std::abs(b.tangent[2] - std::sin(phi)) < 1e-14 &&
                b.tangent[1] == 0 && b.normal[1] == 1 && b.normal[0] == 0 &&
                b.normal[2] == 0,
              "body coordinates (radial s, length R + L, zeta from the "
              "bottom)");
        const auto b0 = geometry->body_coordinates(c);
        check(b0.s == 0 && b0.tangent[0] == 1 &&
                std::abs(b0.zeta - 0.5 * e.h) < 1e-15,
              "body coordinates on the axis: tangent e_x");
        deallog << geometry->boundary_id_description();
      }
    return V;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;

  {
    const Ephyra e;
    deallog << "ephyra: R 0.25, 8 arms, L 0.25, w 0.12, h 0.03; planform area "
            << fmt(e.planform_area()) << ", h * area "
            << fmt(e.h * e.planform_area()) << std::endl;
    const auto names = dealii::Utilities::split_string_list(
      fdas::PluginRegistry<Interface<3>>::pattern_string(), '|');
    check(std::find(names.begin(), names.end(), "ephyra") != names.end(),
          "'ephyra' is a registered geometry");
    double previous_error = 0;
    for (unsigned int r = 0; r <= 3; ++r)
      {
        const double V = check_ephyra(e, r, 0, true);
        const double error =
          std::abs(V - e.h * e.planform_area()) / (e.h * e.planform_area());
        deallog << "relative volume error to h * planform area "
                << fmt(error, 3);
        if (r > 0)
          deallog << ", ratio to r - 1: " << fmt(previous_error / error, 4);
        deallog << std::endl;
        if (r > 0)
          check(std::abs(previous_error / error - 4) < 0.05,
                "volume converges at second order (error ratio 4)");
        previous_error = error;
      }
  }

  {
    deallog << "other arm counts and widths (1 refinement)" << std::endl;
    const std::vector<std::tuple<unsigned int, double, double, unsigned int>>
      cases = {{3, 0.3, 0.25, 0},
               {5, 0.2, 0.1, 3},
               {6, 0.05, 0.25, 0},
               {8, 0.18, 0.25, 0},
               {12, 0.1, 0.25, 0}};
    for (const auto &[n, w, L, m] : cases)
      {
        Ephyra e;
        e.n            = n;
        e.w            = w;
        e.L            = L;
        const double V = check_ephyra(e, 1, m, false);
        deallog << "n " << n << " w " << fmt(w) << " L " << fmt(L) << " volume "
                << fmt(V) << std::endl;
      }
  }

  {
    deallog << "paper's Fig. 10 plate: box (1, 0.03, 0.25), 84 x 3 x 21"
            << std::endl;
    const auto geometry = make_plugin<Interface<3>>(
      "box",
      "set Origin = 0, 0, 0\nset Length = 1\nset Thickness = 0.03\n"
      "set Width = 0.25\nset Cells along length = 84\n"
      "set Cells across thickness = 3\nset Cells across width = 21");
    Triangulation<3> tria;
    geometry->create_coarse_mesh(tria);
    const double V = GridTools::volume(tria);
    deallog << "cells " << tria.n_active_cells() << " volume " << fmt(V)
            << std::endl;
    check(tria.n_active_cells() == 84 * 3 * 21, "cell count 84 x 3 x 21");
    check(std::abs(V - 0.0075) < 1e-14, "volume = L h W");
    bool uniform = true;
    for (const auto &cell : tria.active_cell_iterators())
      uniform &=
        std::abs(cell->measure() - 0.0075 / 5292) < 1e-10 * 0.0075 / 5292;
    check(uniform, "equal bricks (1/84) x 0.01 x (0.25/21)");
    const auto areas = boundary_areas(tria);
    for (const auto &a : areas)
      deallog << "boundary id " << int(a.first) << " area " << fmt(a.second)
              << std::endl;
    const double expected[6] = {0.0075, 0.0075, 0.25, 0.25, 0.03, 0.03};
    bool         ok          = areas.size() == 6;
    for (unsigned int i = 0; i < 6 && ok; ++i)
      ok = std::abs(areas.at(i) - expected[i]) < 1e-13;
    bool ids_ok = true;
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            const Point<3> x           = face->center();
            const double   e           = 1e-12;
            const int      expected_id = std::abs(x[0]) < e        ? 0 :
                                         std::abs(x[0] - 1) < e    ? 1 :
                                         std::abs(x[1]) < e        ? 2 :
                                         std::abs(x[1] - 0.03) < e ? 3 :
                                         std::abs(x[2]) < e        ? 4 :
                                         std::abs(x[2] - 0.25) < e ? 5 :
                                                                     -1;
            ids_ok &= int(face->boundary_id()) == expected_id;
          }
    check(ok && ids_ok,
          "boundary ids 0..5 (x, y, z min/max) with areas hW, hW, LW, LW, Lh, "
          "Lh");
    check(valid_p4est_coarse_mesh(tria), "p4est coarse mesh");
  }

  {
    deallog << "input errors" << std::endl;
    const std::string m1 = expect_exception<fdas::InputError>([] {
      Ephyra e;
      e.w = 0.2; // 2 R sin(pi/8) = 0.1913
      make_plugin<Interface<3>>("ephyra", e.settings(0));
    });
    deallog << m1 << std::endl;
    check(m1.find("'Solid/Geometry/ephyra/Arm width'") != std::string::npos &&
            m1.find("overlap") != std::string::npos &&
            m1.find("0.1913") != std::string::npos,
          "arms wider than 2 R sin(pi/n) overlap: InputError on 'Arm width'");
    const std::string m2 = expect_exception<fdas::InputError>([] {
      Ephyra e;
      e.n = 16; // 2 R sin(pi/16) = 0.09755 < 0.12
      make_plugin<Interface<3>>("ephyra", e.settings(0));
    });
    deallog << m2 << std::endl;
    check(m2.find("'Solid/Geometry/ephyra/Arm width'") != std::string::npos &&
            m2.find("16 arms") != std::string::npos,
          "too many arms for the width: InputError on 'Arm width'");
    const std::string m3 = expect_exception<fdas::InputError>(
      [] { make_plugin<Interface<2>>("ephyra", ""); });
    deallog << m3 << std::endl;
    check(m3.find("'Solid/Geometry'") != std::string::npos &&
            m3.find("ephyra") != std::string::npos &&
            m3.find("3D") != std::string::npos,
          "ephyra in 2D is an InputError");
  }
  return n_failed_checks() != 0;
}

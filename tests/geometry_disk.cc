// Disk geometry: the mesh is the prism over a regular N-gon inscribed in the
// circle (N = 4 * 2^refinements), so volume and face areas are known
// exactly; the volume converges to pi R^2 h. Exact body coordinates; 2D is
// an InputError.
#include <fdas/solid/geometry/interface.h>

#include "plugin_test_tools.h"
#include "tests.h"

using namespace dealii;
using fdas::Geometry::Interface;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;

  const double   R = 0.5, h = 0.03;
  const Point<3> c(0.1, 0.2, -0.3);
  double         previous_error = 1e300;
  for (unsigned int r = 1; r <= 4; ++r)
    {
      const auto geometry = make_plugin<Interface<3>>(
        "disk",
        "set Center = 0.1, 0.2, -0.3\nset Radius = 0.5\nset Thickness = 0.03\n"
        "set Global refinements = " +
          std::to_string(r) + "\nset Cells across thickness = 2");
      Triangulation<3> tria;
      geometry->create_coarse_mesh(tria);
      const double N       = 4 << r;
      const double polygon = 0.5 * N * R * R * std::sin(2 * M_PI / N);
      const double V       = GridTools::volume(tria);
      const double error = std::abs(V - M_PI * R * R * h) / (M_PI * R * R * h);
      deallog << "refinements " << r << " cells " << tria.n_active_cells()
              << " volume " << fmt(V) << " relative error to pi R^2 h "
              << fmt(error, 3) << std::endl;
      check(tria.n_active_cells() == 5 * (1u << (2 * r)) * 2, "cell count");
      check(std::abs(V - h * polygon) < 1e-13, "volume = h * area of N-gon");
      check(error < previous_error, "volume converges to pi R^2 h");
      previous_error = error;

      const auto areas = boundary_areas(tria);
      deallog << "areas: rim " << fmt(areas.at(0)) << " bottom "
              << fmt(areas.at(2)) << " top " << fmt(areas.at(3)) << std::endl;
      check(areas.size() == 3 &&
              std::abs(areas.at(0) - h * N * 2 * R * std::sin(M_PI / N)) <
                1e-13 &&
              std::abs(areas.at(2) - polygon) < 1e-13 &&
              std::abs(areas.at(3) - polygon) < 1e-13,
            "boundary ids 0 (rim), 2 (bottom), 3 (top) with exact areas");

      bool inside = true, ids_ok = true;
      for (const auto &v : tria.get_vertices())
        inside &= std::hypot(v[0] - c[0], v[2] - c[2]) < R * (1 + 1e-12) &&
                  std::abs(v[1] - c[1]) < 0.5 * h * (1 + 1e-12);
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            {
              const double y = face->center()[1] - c[1];
              ids_ok &= face->boundary_id() == (y < -0.49 * h ? 2 :
                                                y > 0.49 * h  ? 3 :
                                                                0);
            }
      check(inside, "disk in the x-z plane, |y - y_c| <= h/2");
      check(ids_ok, "bottom at y min, top at y max");
      check(all_cells_positive(tria), "no inverted cells");
      check(valid_p4est_coarse_mesh(tria), "p4est coarse mesh");

      if (r == 2)
        {
          const double phi = M_PI / 6;
          const auto   b   = geometry->body_coordinates(
            c + Point<3>(0.3 * std::cos(phi), 0.005, 0.3 * std::sin(phi)));
          deallog << "body coordinates: s " << fmt(b.s) << " length "
                  << fmt(b.length) << " zeta " << fmt(b.zeta) << " thickness "
                  << fmt(b.thickness) << " tangent " << fmt(b.tangent)
                  << " normal " << fmt(b.normal) << std::endl;
          check(std::abs(b.s - 0.3) < 1e-14 && b.length == R &&
                  std::abs(b.zeta - 0.02) < 1e-14 && b.thickness == h &&
                  std::abs(b.tangent[0] - std::cos(phi)) < 1e-14 &&
                  std::abs(b.tangent[2] - std::sin(phi)) < 1e-14 &&
                  b.tangent[1] == 0 && b.normal[1] == 1,
                "body coordinates (radial s, zeta from the bottom)");
          const auto b0 = geometry->body_coordinates(c);
          check(b0.s == 0 && b0.tangent[0] == 1 &&
                  std::abs(b0.zeta - 0.5 * h) < 1e-15,
                "body coordinates at the centre: tangent e_x");
          deallog << geometry->boundary_id_description();
        }
    }

  const std::string m = expect_exception<fdas::InputError>(
    [] { make_plugin<Interface<2>>("disk", ""); });
  deallog << m << std::endl;
  check(m.find("box") != std::string::npos, "disk in 2D is an InputError");
  return n_failed_checks() != 0;
}

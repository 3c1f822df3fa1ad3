// Box geometry: exact volume, boundary ids with their exact areas, exact
// body coordinates, valid p4est coarse mesh, InputErrors for bad values.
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

  {
    deallog << "2D box [1,3] x [-0.5,-0.4], 20 x 4 cells" << std::endl;
    const auto geometry = make_plugin<Interface<2>>(
      "box",
      "set Origin = 1, -0.5\nset Length = 2\nset Thickness = 0.1\n"
      "set Cells along length = 20\nset Cells across thickness = 4");
    Triangulation<2> tria;
    geometry->create_coarse_mesh(tria);
    deallog << "cells " << tria.n_active_cells() << " volume "
            << fmt(GridTools::volume(tria)) << std::endl;
    check(tria.n_active_cells() == 80, "2D cell count");
    check(std::abs(GridTools::volume(tria) - 0.2) < 1e-14, "2D area = L h");
    const auto areas = boundary_areas(tria);
    for (const auto &a : areas)
      deallog << "boundary id " << int(a.first) << " length " << fmt(a.second)
              << std::endl;
    check(areas.size() == 4 && std::abs(areas.at(0) - 0.1) < 1e-14 &&
            std::abs(areas.at(1) - 0.1) < 1e-14 &&
            std::abs(areas.at(2) - 2) < 1e-14 &&
            std::abs(areas.at(3) - 2) < 1e-14,
          "2D boundary ids 0..3 with lengths h, h, L, L");
    // The head face (id 0) must be at x = x0, the top (id 3) at y = y0 + h.
    bool ids_at_right_place = true;
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            const Point<2>           c        = face->center();
            const types::boundary_id expected = std::abs(c[0] - 1) < 1e-12 ? 0 :
                                                std::abs(c[0] - 3) < 1e-12 ? 1 :
                                                std::abs(c[1] + 0.5) < 1e-12 ?
                                                                             2 :
                                                                             3;
            ids_at_right_place &= (face->boundary_id() == expected);
          }
    check(ids_at_right_place, "2D boundary ids at x min/max, y min/max");
    const auto b = geometry->body_coordinates(Point<2>(1.5, -0.45));
    deallog << "body coordinates at (1.5, -0.45): s " << fmt(b.s) << " length "
            << fmt(b.length) << " zeta " << fmt(b.zeta) << " thickness "
            << fmt(b.thickness) << " tangent " << fmt(b.tangent) << " normal "
            << fmt(b.normal) << std::endl;
    check(std::abs(b.s - 0.5) < 1e-14 && std::abs(b.zeta - 0.05) < 1e-14 &&
            b.length == 2 && b.thickness == 0.1 && b.tangent[0] == 1 &&
            b.normal[1] == 1,
          "2D body coordinates");
    check(valid_p4est_coarse_mesh(tria), "2D p4est coarse mesh");
    deallog << geometry->boundary_id_description();
  }

  {
    deallog
      << "3D plate (1, 0.03, 0.25) of the paper's Fig. 10, 20 x 2 x 5 cells"
      << std::endl;
    const auto geometry = make_plugin<Interface<3>>(
      "box",
      "set Origin = 0, 0, 0\nset Length = 1\nset Thickness = 0.03\n"
      "set Width = 0.25\nset Cells along length = 20\n"
      "set Cells across thickness = 2\nset Cells across width = 5");
    Triangulation<3> tria;
    geometry->create_coarse_mesh(tria);
    deallog << "cells " << tria.n_active_cells() << " volume "
            << fmt(GridTools::volume(tria)) << std::endl;
    check(tria.n_active_cells() == 200, "3D cell count");
    check(std::abs(GridTools::volume(tria) - 0.0075) < 1e-15,
          "3D volume = L h W");
    const auto areas = boundary_areas(tria);
    for (const auto &a : areas)
      deallog << "boundary id " << int(a.first) << " area " << fmt(a.second)
              << std::endl;
    const double expected[6] = {0.0075, 0.0075, 0.25, 0.25, 0.03, 0.03};
    bool         ok          = areas.size() == 6;
    for (unsigned int i = 0; i < 6 && ok; ++i)
      ok = std::abs(areas.at(i) - expected[i]) < 1e-14;
    check(ok, "3D boundary ids 0..5 with areas hW, hW, LW, LW, Lh, Lh");
    const auto b = geometry->body_coordinates(Point<3>(0.25, 0.01, 0.1));
    check(std::abs(b.s - 0.25) < 1e-15 && std::abs(b.zeta - 0.01) < 1e-15 &&
            b.length == 1 && b.thickness == 0.03 && b.tangent[0] == 1 &&
            b.normal[1] == 1 && b.normal[2] == 0,
          "3D body coordinates");
    check(valid_p4est_coarse_mesh(tria), "3D p4est coarse mesh");
  }

  {
    deallog << "input errors" << std::endl;
    // The pattern holds exactly dim numbers: a wrong count is refused while
    // the file is read, naming the entry.
    const std::string m1 = one_line(expect_exception<ExceptionBase>(
      [] { make_plugin<Interface<2>>("box", "set Origin = 0, 0, 0"); }));
    check(m1.find("entry named Origin") != std::string::npos &&
            m1.find("of length 2...2") != std::string::npos,
          "three origin values in 2D: refused by the pattern (2 numbers)",
          m1);
    const std::string m2 = one_line(expect_exception<ExceptionBase>(
      [] { make_plugin<Interface<3>>("box", "set Origin = 0, 0"); }));
    check(m2.find("entry named Origin") != std::string::npos &&
            m2.find("of length 3...3") != std::string::npos,
          "two origin values in 3D: refused by the pattern (3 numbers)",
          m2);
    const std::string m3 = expect_exception<fdas::InputError>(
      [] { make_plugin<Interface<3>>("box", "set Thickness = 0"); });
    deallog << m3 << std::endl;
    check(m3.find("Thickness") != std::string::npos, "zero thickness");
  }

  return n_failed_checks() != 0;
}

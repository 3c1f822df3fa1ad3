// Mesh file geometry: gmsh 2.2 meshes in 2D (4 quads, tagged boundary lines)
// and 3D (2 hexes, two tagged faces): cell count, material ids, exact volume,
// boundary ids from the physical tags with exact areas, the Scale factor,
// bounding-box body coordinates, and InputErrors for a missing file and an
// unreadable one.
#include <fdas/solid/geometry/interface.h>

#include "plugin_test_tools.h"
#include "tests.h"

using namespace dealii;
using fdas::Geometry::Interface;

template <int dim>
void
report(const Triangulation<dim> &tria)
{
  deallog << "cells " << tria.n_active_cells() << " volume "
          << fmt(GridTools::volume(tria)) << " material ids";
  std::set<types::material_id> ids;
  for (const auto &cell : tria.active_cell_iterators())
    ids.insert(cell->material_id());
  for (const auto id : ids)
    deallog << " " << int(id);
  deallog << std::endl;
  for (const auto &a : boundary_areas(tria))
    deallog << "boundary id " << int(a.first) << " measure " << fmt(a.second)
            << std::endl;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  const std::string                data = std::string(SOURCE_DIR) + "/data/";

  {
    deallog << "2D beam.msh: [0,2] x [0,0.2], 4 quads, tags head 1, tail 2, "
               "bottom 3, top 4, cells 7"
            << std::endl;
    const auto g =
      make_plugin<Interface<2>>("mesh file",
                                "set File name = " + data + "beam.msh");
    Triangulation<2> tria;
    g->create_coarse_mesh(tria);
    report(tria);
    const auto areas = boundary_areas(tria);
    check(tria.n_active_cells() == 4 &&
            std::abs(GridTools::volume(tria) - 0.4) < 1e-14 &&
            tria.begin_active()->material_id() == 7,
          "2D cell count, area, material id");
    check(areas.size() == 4 && std::abs(areas.at(1) - 0.2) < 1e-14 &&
            std::abs(areas.at(2) - 0.2) < 1e-14 &&
            std::abs(areas.at(3) - 2) < 1e-14 &&
            std::abs(areas.at(4) - 2) < 1e-14,
          "2D boundary ids = physical tags");
    check(valid_p4est_coarse_mesh(tria), "2D p4est coarse mesh");
    const auto b = g->body_coordinates(Point<2>(0.5, 0.05));
    check(b.s == 0.5 && b.length == 2 && std::abs(b.zeta - 0.05) < 1e-15 &&
            std::abs(b.thickness - 0.2) < 1e-15 && b.tangent[0] == 1 &&
            b.normal[1] == 1,
          "2D bounding-box body coordinates");

    deallog << "scaled by 2" << std::endl;
    const auto       gs = make_plugin<Interface<2>>("mesh file",
                                              "set File name = " + data +
                                                "beam.msh\nset Scale = 2");
    Triangulation<2> scaled;
    gs->create_coarse_mesh(scaled);
    const auto bs = gs->body_coordinates(Point<2>(1, 0.1));
    deallog << "volume " << fmt(GridTools::volume(scaled)) << " length "
            << fmt(bs.length) << " thickness " << fmt(bs.thickness)
            << std::endl;
    check(std::abs(GridTools::volume(scaled) - 1.6) < 1e-14 &&
            std::abs(bs.length - 4) < 1e-14 &&
            std::abs(bs.thickness - 0.4) < 1e-14 && std::abs(bs.s - 1) < 1e-14,
          "Scale multiplies the coordinates");
  }

  {
    deallog << "3D block.msh: [0,2] x [0,0.2] x [0,0.5], 2 hexes, tags x=0: 1, "
               "x=2: 2, others untagged"
            << std::endl;
    const auto g =
      make_plugin<Interface<3>>("mesh file",
                                "set File name = " + data + "block.msh");
    Triangulation<3> tria;
    g->create_coarse_mesh(tria);
    report(tria);
    const auto areas = boundary_areas(tria);
    check(tria.n_active_cells() == 2 &&
            std::abs(GridTools::volume(tria) - 0.2) < 1e-14,
          "3D cell count and volume");
    check(areas.size() == 3 && std::abs(areas.at(1) - 0.1) < 1e-14 &&
            std::abs(areas.at(2) - 0.1) < 1e-14 &&
            std::abs(areas.at(0) - 2.8) < 1e-14,
          "3D boundary ids = physical tags, 0 where untagged");
    check(valid_p4est_coarse_mesh(tria), "3D p4est coarse mesh");
  }

  {
    const std::string m1 = expect_exception<fdas::InputError>([] {
      make_plugin<Interface<2>>("mesh file",
                                "set File name = no_such_mesh.msh");
    });
    deallog << m1 << std::endl;
    check(m1.find("Solid/Geometry/mesh file/File name") != std::string::npos &&
            m1.find("no_such_mesh.msh") != std::string::npos,
          "missing file is an InputError naming the parameter");
    // A file that exists but is no mesh (this test's source).
    const std::string m2 = expect_exception<fdas::InputError>([&] {
      make_plugin<Interface<2>>("mesh file",
                                "set File name = " + data + "../tests.h");
    });
    check(m2.find("cannot read") != std::string::npos,
          "unreadable file is an InputError");
    const std::string m3 = expect_exception<fdas::InputError>(
      [] { make_plugin<Interface<2>>("mesh file", ""); });
    deallog << m3 << std::endl;
    check(m3.find("File name") != std::string::npos, "empty file name");
  }
  return n_failed_checks() != 0;
}

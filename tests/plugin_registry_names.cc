// The geometry and actuation registries hold every plugin under its
// documented name for dim 2 and 3, and every plugin parses its defaults
// (except where the defaults cannot work: 'mesh file' needs a file, 'disk',
// 'bell' and 'ephyra' are 3D only and say so).
#include <fdas/actuation/direction_field.h>
#include <fdas/actuation/stretch_field.h>
#include <fdas/solid/geometry/interface.h>

#include "plugin_test_tools.h"
#include "tests.h"

using namespace dealii;

template <class Base>
void
check_registry(const std::string &what, const std::string &expected)
{
  const std::string names = fdas::PluginRegistry<Base>::pattern_string();
  deallog << what << ": " << names << std::endl;
  check(names == expected, what + " names");
  for (const auto &name : Utilities::split_string_list(names, '|'))
    {
      std::string message = "parsed";
      try
        {
          make_plugin<Base>(name, "");
        }
      catch (const fdas::InputError &e)
        {
          message = e.what();
        }
      deallog << "  " << name << " with defaults: " << message << std::endl;
    }
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  check_registry<fdas::Geometry::Interface<2>>(
    "2D geometries", "ball|bell|box|disk|ephyra|mesh file|shell");
  check_registry<fdas::Geometry::Interface<3>>(
    "3D geometries", "ball|bell|box|disk|ephyra|mesh file|shell");
  check_registry<fdas::Actuation::DirectionField<2>>(
    "2D direction fields", "azimuthal|expression|fixed|radial");
  check_registry<fdas::Actuation::DirectionField<3>>(
    "3D direction fields", "azimuthal|expression|fixed|radial");
  check_registry<fdas::Actuation::StretchField<2>>(
    "2D stretch fields", "alternating surfaces|expression|none");
  check_registry<fdas::Actuation::StretchField<3>>(
    "3D stretch fields", "alternating surfaces|expression|none");

  // The default 3D scenes build: the paper's plate, disk, bell and ephyra,
  // the ball.
  for (const std::string name : {"box", "disk", "bell", "ball", "ephyra"})
    {
      const auto       g = make_plugin<fdas::Geometry::Interface<3>>(name, "");
      Triangulation<3> tria;
      g->create_coarse_mesh(tria);
      deallog << name << " default mesh: " << tria.n_active_cells() << " cells"
              << std::endl;
      check(tria.n_levels() == 1 && all_cells_positive(tria),
            name + " default mesh valid");
    }
  return n_failed_checks() != 0;
}

// Every registry holds, for dim 2 and 3, exactly the plugins that the source
// files register (a plugin file left out of the library would be missing),
// and every geometry and actuation plugin parses its defaults or refuses them
// with an InputError naming its own subsection (e.g. a 3D-only geometry in
// 2D, 'mesh file' without a file). No plugin is named here: a new plugin is
// covered without touching this test or its output.
#include <fdas/actuation/direction_field.h>
#include <fdas/actuation/stretch_field.h>
#include <fdas/coupling/delta_kernel.h>
#include <fdas/material_model/interface.h>
#include <fdas/postprocess/interface.h>
#include <fdas/solid/geometry/interface.h>

#include "plugin_test_tools.h"
#include "tests.h"

using namespace dealii;

template <class Base>
void
check_names(const std::string &what, const std::string &macro)
{
  const std::string names    = fdas::PluginRegistry<Base>::pattern_string();
  const std::string expected = names_registered_in_sources(macro);
  check(!names.empty() && names == expected,
        what + ": the registry holds the plugins of " + macro + " in source/",
        "registry '" + names + "', sources '" + expected + "'");
}

template <class Base>
void
check_defaults(const std::string &what, const std::string &section)
{
  std::string bad;
  for (const auto &name : Utilities::split_string_list(
         fdas::PluginRegistry<Base>::pattern_string(), '|'))
    try
      {
        make_plugin<Base>(name, "");
      }
    catch (const fdas::InputError &e)
      {
        if (std::string(e.what()).find("parameter '" + section) ==
            std::string::npos)
          bad += " " + name + ": " + e.what();
      }
  check(bad.empty(),
        what + ": every plugin parses its defaults or refuses them naming '" +
          section + "'",
        bad);
}

template <int dim>
void
check_registries()
{
  const std::string d = std::to_string(dim) + "D ";
  check_names<fdas::Geometry::Interface<dim>>(d + "geometries",
                                              "FDAS_REGISTER_GEOMETRY");
  check_names<fdas::Actuation::DirectionField<dim>>(
    d + "direction fields", "FDAS_REGISTER_DIRECTION_FIELD");
  check_names<fdas::Actuation::StretchField<dim>>(
    d + "stretch fields", "FDAS_REGISTER_STRETCH_FIELD");
  check_names<fdas::MaterialModel::Interface<dim>>(
    d + "material models", "FDAS_REGISTER_MATERIAL_MODEL");
  check_names<fdas::Postprocess::Interface<dim>>(d + "postprocessors",
                                                 "FDAS_REGISTER_POSTPROCESSOR");
  check_names<fdas::Coupling::DeltaKernel<dim>>(d + "delta kernels",
                                                "FDAS_REGISTER_DELTA_KERNEL");
  check_defaults<fdas::Geometry::Interface<dim>>(d + "geometries",
                                                 "Solid/Geometry");
  check_defaults<fdas::Actuation::DirectionField<dim>>(
    d + "direction fields", "Solid/Actuation/Direction field");
  check_defaults<fdas::Actuation::StretchField<dim>>(
    d + "stretch fields", "Solid/Actuation/Stretch field");
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  check_registries<2>();
  check_registries<3>();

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

// Material and boundary ids of every registered geometry, as the solid sets
// them up (issue: deal.II's colorizing generators number box cells by
// quadrant / octant, so the quickstart's beam had id 3 everywhere and a
// centred 3D plate ids 0-7). Material ids must come only from the scene:
// 0 for a generated mesh, the file's for a mesh file, the value of
// 'Material id function' where it is given. Boundary ids come from the
// faces: the set a mesh uses is the set its geometry documents, and on the
// box each face's id is the one of its side (2d at the minimum of x_d,
// 2d+1 at the maximum). A per-material list of moduli longer than the ids
// used is accepted; an id beyond the list is refused naming the parameter.
// The loop runs over the registry, so a new geometry is checked without
// touching this file; the output lists only the checks' results.
#include <deal.II/base/conditional_ostream.h>

#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <fdas/core/input_error.h>
#include <fdas/core/plugin_registry.h>
#include <fdas/core/simulator.h>
#include <fdas/solid/geometry/interface.h>
#include <fdas/solid/solid_body.h>

#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "tests.h"

using namespace dealii;

namespace
{
  /// Per property: the geometries (name and dimension) that fail it, and
  /// how many were checked. Printed once per property, so that a new
  /// geometry changes nothing in the expected output unless it fails.
  std::map<std::string, std::pair<unsigned int, std::vector<std::string>>>
    results;

  void
  record(const bool ok, const std::string &property, const std::string &who)
  {
    auto &r = results[property];
    ++r.first;
    if (!ok)
      r.second.push_back(who);
  }

  std::string
  scene(const std::string &geometry,
        const int          dim,
        const std::string &extra = "")
  {
    std::ostringstream s;
    s << "set Dimension = " << dim << "\nsubsection Solid\n"
      << extra << "\n  subsection Geometry\n    set Model name = " << geometry
      << "\n";
    if (geometry == "mesh file")
      s << "    subsection mesh file\n      set File name = " << SOURCE_DIR
        << "/data/" << (dim == 2 ? "beam.msh" : "block.msh") << "\n    end\n";
    s << "  end\nend\n";
    return s.str();
  }

  /// The ids listed in a geometry's documentation ("N: ..." lines).
  std::set<types::boundary_id>
  documented_ids(const std::string &description)
  {
    std::set<types::boundary_id> ids;
    std::istringstream           in(description);
    std::string                  line;
    while (std::getline(in, line))
      {
        const auto colon = line.find(':');
        if (colon == std::string::npos || colon == 0 ||
            line.find_first_not_of("0123456789") != colon)
          continue;
        ids.insert(
          static_cast<types::boundary_id>(std::stoi(line.substr(0, colon))));
      }
    return ids;
  }

  /// Runs @p check on the set-up solid of @p text; false (with the message
  /// in @p error) if the scene is refused.
  template <int dim>
  bool
  with_solid(const std::string                                        &text,
             const std::function<void(fdas::Solid::SolidBody<dim> &)> &check,
             std::string                                              &error)
  {
    ParameterHandler prm;
    fdas::Simulator<dim>::declare_parameters(prm);
    prm.parse_input_from_string(text);
    ConditionalOStream          quiet(std::cout, false);
    fdas::Solid::SolidBody<dim> solid(MPI_COMM_WORLD, quiet);
    try
      {
        solid.parse_parameters(prm);
        solid.setup();
      }
    catch (const fdas::InputError &e)
      {
        error = e.what();
        return false;
      }
    check(solid);
    return true;
  }

  template <int dim>
  void
  check_geometry(const std::string &name)
  {
    const bool   from_file = (name == "mesh file");
    std::string  error;
    unsigned int n_cells = 0;
    double       x_mid   = 0;
    const bool   ok      = with_solid<dim>(
      scene(name, dim),
      [&](fdas::Solid::SolidBody<dim> &solid) {
        const auto &tria = solid.get_dof_handler().get_triangulation();
        std::set<types::material_id> materials;
        std::set<types::boundary_id> used;
        double                       lo = 1e300, hi = -1e300;
        for (const auto &cell : tria.active_cell_iterators())
          {
            materials.insert(cell->material_id());
            lo = std::min(lo, cell->center()[0]);
            hi = std::max(hi, cell->center()[0]);
            ++n_cells;
            for (const auto f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                used.insert(cell->face(f)->boundary_id());
          }
        x_mid = 0.5 * (lo + hi);
        std::ostringstream m;
        for (const auto id : materials)
          m << " " << int(id);
        const std::string who = name + " " + std::to_string(dim) + "D";
        if (from_file)
          // tests/data/beam.msh tags its cells 7, block.msh 9.
          record(materials ==
                   std::set<types::material_id>{
                     dim == 2 ? types::material_id(7) : types::material_id(9)},
                 "a mesh file keeps the file's material ids",
                 who + " (got" + m.str() + ")");
        else
          {
            record(materials == std::set<types::material_id>{0},
                   "every material id of a generated mesh is 0",
                   who + " (got" + m.str() + ")");
            record(
              used ==
                documented_ids(
                  fdas::PluginRegistry<fdas::Geometry::Interface<dim>>::create(
                    name, "test")
                    ->boundary_id_description()),
              "the boundary ids a mesh uses are the ids its geometry "
                     "documents",
              who);
          }

        if (name == "box")
          {
            // Each face's id from its side of the box.
            Point<dim> lower, upper;
            for (unsigned int d = 0; d < dim; ++d)
              {
                lower[d] = 1e300;
                upper[d] = -1e300;
              }
            for (const auto &v : tria.get_vertices())
              for (unsigned int d = 0; d < dim; ++d)
                {
                  lower[d] = std::min(lower[d], v[d]);
                  upper[d] = std::max(upper[d], v[d]);
                }
            bool sides = true;
            for (const auto &cell : tria.active_cell_iterators())
              for (const auto f : cell->face_indices())
                if (cell->face(f)->at_boundary())
                  {
                    const auto c  = cell->face(f)->center();
                    int        id = -1;
                    for (unsigned int d = 0; d < dim; ++d)
                      if (std::abs(c[d] - lower[d]) < 1e-12)
                        id = 2 * d;
                      else if (std::abs(c[d] - upper[d]) < 1e-12)
                        id = 2 * d + 1;
                    sides = sides && (id == cell->face(f)->boundary_id());
                  }
            record(sides, "every box face has the id of its side", who);
          }
      },
      error);
    if (!ok)
      {
        // 3D-only geometries refuse 2D with one message naming the
        // parameter; nothing else may refuse its defaults.
        record(dim == 2 &&
                 error.find("parameter 'Solid/Geometry'") !=
                   std::string::npos &&
                 error.find("2D") != std::string::npos,
               "a geometry refuses its defaults only in 2D, naming "
               "'Solid/Geometry'",
               name + " " + std::to_string(dim) + "D: " + error);
        return;
      }

    // The memory check runs before the mesh is built, on the cell count the
    // geometry predicts from its parameters: it must be the mesh's (a mesh
    // file cannot tell before reading, and says 0).
    {
      ParameterHandler prm;
      fdas::Simulator<dim>::declare_parameters(prm);
      prm.parse_input_from_string(scene(name, dim));
      const auto geometry =
        fdas::PluginRegistry<fdas::Geometry::Interface<dim>>::create(name,
                                                                     "test");
      prm.enter_subsection("Solid");
      prm.enter_subsection("Geometry");
      prm.enter_subsection(name);
      geometry->parse_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      prm.leave_subsection();
      const std::size_t predicted = geometry->predicted_n_cells();
      record(predicted == (from_file ? 0 : n_cells) &&
               (from_file || !geometry->resolution_parameters().empty()),
             "a generated mesh has the cell count its geometry predicts "
             "(for the memory check) and names the parameters that set it",
             name + " " + std::to_string(dim) + "D (predicted " +
               std::to_string(predicted) + ", built " +
               std::to_string(n_cells) + ")");
    }

    // 'Material id function' decides, also over a mesh file's ids.
    unsigned int      n_one = 0, n_expected = 0;
    const std::string function = "  set Material id function = if(x < " +
                                 std::to_string(x_mid) + ", 1, 0)\n";
    with_solid<dim>(
      scene(name, dim, function),
      [&](fdas::Solid::SolidBody<dim> &solid) {
        for (const auto &cell : solid.get_dof_handler()
                                  .get_triangulation()
                                  .active_cell_iterators())
          {
            n_one += (cell->material_id() == 1);
            n_expected += (cell->center()[0] < x_mid);
          }
      },
      error);
    record(n_one == n_expected && n_one > 0 && n_one < n_cells,
           "'Material id function' sets the ids of the cells it selects, "
           "also over a mesh file's",
           name + " " + std::to_string(dim) + "D");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;

  for (const auto &name : Utilities::split_string_list(
         fdas::PluginRegistry<fdas::Geometry::Interface<2>>::pattern_string(),
         '|'))
    check_geometry<2>(name);
  for (const auto &name : Utilities::split_string_list(
         fdas::PluginRegistry<fdas::Geometry::Interface<3>>::pattern_string(),
         '|'))
    check_geometry<3>(name);
  for (const auto &[property, r] : results)
    {
      std::string failed;
      for (const auto &w : r.second)
        failed += " [" + w + "]";
      check(r.second.empty(), property, "failed by" + failed);
    }
  check(results["every box face has the id of its side"].first == 2,
        "the box was checked in 2D and 3D");

  // The quickstart's case: a two-entry modulus list on a box (ids 0 only)
  // is accepted; an id beyond the list is refused, naming the parameter.
  std::string       error;
  const std::string moduli =
    "  subsection Material model\n    subsection neo-Hookean\n"
    "      set Shear modulus = 1000, 2000\n    end\n  end\n";
  check(with_solid<3>(
          scene("box", 3, moduli), [](fdas::Solid::SolidBody<3> &) {}, error),
        "box 3D: a two-entry 'Shear modulus' list with ids 0 is accepted");
  const bool refused = !with_solid<3>(
    scene("box",
          3,
          moduli + "  set Material id function = if(x < 0.5, 2, 0)\n"),
    [](fdas::Solid::SolidBody<3> &) {},
    error);
  check(refused, "box 3D: material id 2 with a two-entry list is refused");
  deallog << "message: " << error << std::endl;
}

// Helpers for the plugin unit tests: build a plugin from a .prm snippet
// through its registry, measure meshes, format numbers robustly.
#ifndef fdas_tests_plugin_test_tools_h
#define fdas_tests_plugin_test_tools_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <fdas/core/plugin_registry.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>

/// Creates plugin @p name of registry Base and parses @p settings (lines of
/// "set ... = ..." for its subsection), exactly as a .prm file would.
template <class Base>
std::unique_ptr<Base>
make_plugin(const std::string &name, const std::string &settings)
{
  dealii::ParameterHandler prm;
  fdas::PluginRegistry<Base>::declare_parameters(prm);
  prm.parse_input_from_string("subsection " + name + "\n" + settings +
                              "\nend\n");
  auto plugin = fdas::PluginRegistry<Base>::create(name, "test");
  prm.enter_subsection(name);
  plugin->parse_parameters(prm);
  prm.leave_subsection();
  return plugin;
}

/// The names registered with @p macro (e.g. FDAS_REGISTER_GEOMETRY) in the
/// source files under FDAS_SOURCE_DIR/source, sorted and separated by '|'
/// like PluginRegistry::pattern_string(): a plugin file that is not built
/// into the library is missing from the registry but not from this list.
inline std::string
names_registered_in_sources(const std::string &macro)
{
  const std::regex      call(macro + "\\(\\s*[^,]+,\\s*\"([^\"]*)\"");
  std::set<std::string> names;
  for (const auto &f : std::filesystem::recursive_directory_iterator(
         std::string(FDAS_SOURCE_DIR) + "/source"))
    if (f.path().extension() == ".cc")
      {
        std::ifstream      in(f.path());
        std::ostringstream text;
        text << in.rdbuf();
        const std::string s = text.str();
        for (std::sregex_iterator m(s.begin(), s.end(), call), end; m != end;
             ++m)
          names.insert((*m)[1]);
      }
  std::string joined;
  for (const auto &n : names)
    joined += (joined.empty() ? "" : "|") + n;
  return joined;
}

/// Runs @p f, expects an exception of type E and returns its message
/// ("NO EXCEPTION" otherwise).
template <class E, class F>
std::string
expect_exception(F &&f)
{
  try
    {
      f();
    }
  catch (const E &e)
    {
      return e.what();
    }
  return "NO EXCEPTION";
}

/// @p text with every run of white space (deal.II's messages wrap lines)
/// replaced by one blank.
inline std::string
one_line(const std::string &text)
{
  std::istringstream in(text);
  std::string        word, joined;
  while (in >> word)
    joined += (joined.empty() ? "" : " ") + word;
  return joined;
}

/// A number with 6 significant digits (robust against round-off).
inline std::string
fmt(const double x, const int digits = 6)
{
  std::ostringstream s;
  s << std::setprecision(digits) << (std::abs(x) < 1e-13 ? 0. : x);
  return s.str();
}

/// A tensor with 6 significant digits per component.
template <int dim>
std::string
fmt(const dealii::Tensor<1, dim> &v)
{
  std::string s = "(";
  for (unsigned int d = 0; d < dim; ++d)
    s += (d ? ", " : "") + fmt(v[d]);
  return s + ")";
}

/// Area (2D: length) of the boundary per boundary id, with a Q1 mapping.
template <int dim>
std::map<dealii::types::boundary_id, double>
boundary_areas(const dealii::Triangulation<dim> &tria)
{
  dealii::FE_Q<dim>         fe(1);
  dealii::MappingQ1<dim>    mapping;
  dealii::QGauss<dim - 1>   quad(3);
  dealii::FEFaceValues<dim> fv(mapping, fe, quad, dealii::update_JxW_values);
  std::map<dealii::types::boundary_id, double> areas;
  for (const auto &cell : tria.active_cell_iterators())
    for (const unsigned int f : cell->face_indices())
      if (cell->face(f)->at_boundary())
        {
          // FEFaceValues needs a DoF-less cell iterator: a Triangulation one.
          fv.reinit(cell, f);
          double a = 0;
          for (unsigned int q = 0; q < quad.size(); ++q)
            a += fv.JxW(q);
          areas[cell->face(f)->boundary_id()] += a;
        }
  return areas;
}

/// True if the mesh is all on level 0 and p4est accepts it as a coarse mesh
/// (the simulator copies it into a parallel::distributed::Triangulation).
template <int dim>
bool
valid_p4est_coarse_mesh(const dealii::Triangulation<dim> &tria)
{
  if (tria.n_levels() != 1)
    return false;
  dealii::parallel::distributed::Triangulation<dim> ptria(MPI_COMM_WORLD);
  ptria.copy_triangulation(tria);
  return ptria.n_global_active_cells() == tria.n_active_cells();
}

/// True if every cell has a positive volume (no inverted cells).
template <int dim>
bool
all_cells_positive(const dealii::Triangulation<dim> &tria)
{
  for (const auto &cell : tria.active_cell_iterators())
    if (!(cell->measure() > 0))
      return false;
  return true;
}

#endif

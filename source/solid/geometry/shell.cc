#include <deal.II/grid/grid_generator.h>

#include <fdas/core/input_error.h>
#include <fdas/core/parameter_lists.h>
#include <fdas/solid/geometry/shell.h>

namespace fdas
{
  namespace Geometry
  {
    namespace
    {
      const std::string shell_path = "Solid/Geometry/shell/";
    }

    template <int dim>
    void
    Shell<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry("Center",
                        zero_list(dim),
                        list_of_doubles(dim),
                        "Centre of the ring (2D) or shell (3D): dim "
                        "comma-separated values.");
      prm.declare_entry("Inner radius",
                        "0.5",
                        Patterns::Double(0),
                        "Inner radius R_i (> 0); boundary id 0.");
      prm.declare_entry("Outer radius",
                        "1",
                        Patterns::Double(0),
                        "Outer radius R_o (> R_i); boundary id 1.");
      prm.declare_entry("Cells around",
                        "0",
                        Patterns::Integer(0),
                        "Coarse cells around the ring (2D) or 6, 12, 24, 48, "
                        "96 or 192 on the shell (3D), before refinement; 0: "
                        "deal.II's choice (cells about as long as the wall is "
                        "thick in 2D, 6 in 3D).");
      prm.declare_entry("Global refinements",
                        "2",
                        Patterns::Integer(0, 8),
                        "Refinements; each halves the cell size.");
    }

    template <int dim>
    void
    Shell<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      center        = get_point<dim>(prm, "Center");
      inner_radius  = prm.get_double("Inner radius");
      outer_radius  = prm.get_double("Outer radius");
      n_cells       = prm.get_integer("Cells around");
      n_refinements = prm.get_integer("Global refinements");
      if (!(inner_radius > 0))
        throw InputError(shell_path + "Inner radius",
                         "must be positive; set R_i > 0.");
      if (!(outer_radius > inner_radius))
        throw InputError(shell_path + "Outer radius",
                         "must exceed the inner radius " +
                           std::to_string(inner_radius) + "; set R_o > R_i.");
      if (dim == 3 && n_cells != 0 && n_cells != 6 && n_cells != 12 &&
          n_cells != 24 && n_cells != 48 && n_cells != 96 && n_cells != 192)
        throw InputError(shell_path + "Cells around",
                         "a 3D shell has 6, 12, 24, 48, 96 or 192 coarse "
                         "cells (or 0)");
    }

    template <int dim>
    void
    Shell<dim>::create_coarse_mesh(dealii::Triangulation<dim> &tria) const
    {
      dealii::Triangulation<dim> shell;
      // colorize: id 0 on the inner, 1 on the outer surface.
      dealii::GridGenerator::hyper_shell(
        shell, center, inner_radius, outer_radius, n_cells, /*colorize=*/true);
      shell.refine_global(n_refinements);
      dealii::GridGenerator::flatten_triangulation(shell, tria);
    }

    template <int dim>
    std::size_t
    Shell<dim>::predicted_n_cells() const
    {
      // Only the unrefined shell is built ('Cells around' cells).
      dealii::Triangulation<dim> shell;
      dealii::GridGenerator::hyper_shell(
        shell, center, inner_radius, outer_radius, n_cells, true);
      return std::size_t(shell.n_active_cells()) << (dim * n_refinements);
    }

    template <int dim>
    std::string
    Shell<dim>::resolution_parameters() const
    {
      return "'Cells around', 'Global refinements'";
    }

    template <int dim>
    BodyCoordinates<dim>
    Shell<dim>::body_coordinates(const dealii::Point<dim> &X) const
    {
      BodyCoordinates<dim>         b;
      const dealii::Tensor<1, dim> d = X - center;
      const double                 r = d.norm();
      b.s                            = r - inner_radius;
      b.length                       = outer_radius - inner_radius;
      b.zeta                         = b.s;
      b.thickness                    = b.length;
      b.tangent                      = d / r;
      b.normal                       = b.tangent;
      return b;
    }

    template <int dim>
    std::string
    Shell<dim>::boundary_id_description() const
    {
      return "0: the inner surface\n"
             "1: the outer surface\n";
    }

    template class Shell<2>;
    template class Shell<3>;
  } // namespace Geometry
} // namespace fdas

FDAS_REGISTER_GEOMETRY(fdas::Geometry::Shell,
                       "shell",
                       "A thick-walled ring (2D, plane strain) or spherical "
                       "shell (3D) between two radii, refined on its round "
                       "manifold; boundary ids 0 = inner, 1 = outer surface.")

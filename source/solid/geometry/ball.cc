#include <deal.II/grid/grid_generator.h>

#include <fdas/core/input_error.h>
#include <fdas/core/parameter_lists.h>
#include <fdas/solid/geometry/ball.h>

namespace fdas
{
  namespace Geometry
  {
    namespace
    {
      const std::string ball_path = "Solid/Geometry/ball/";
    }

    template <int dim>
    void
    Ball<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry("Center",
                        zero_list(dim),
                        list_of_doubles(dim),
                        "Centre of the disk (2D) or sphere (3D); the first "
                        "dim values are used.");
      prm.declare_entry("Radius",
                        "0.5",
                        Patterns::Double(0),
                        "Radius R (> 0).");
      prm.declare_entry("Global refinements",
                        "2",
                        Patterns::Integer(0, 8),
                        "Refinements of the 12-cell (2D) or 32-cell (3D) "
                        "balanced ball; each halves the cell size (about "
                        "R / 2^(n+1)).");
    }

    template <int dim>
    void
    Ball<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      center        = get_point<dim>(prm, "Center");
      radius        = prm.get_double("Radius");
      n_refinements = prm.get_integer("Global refinements");
      if (!(radius > 0))
        throw InputError(ball_path + "Radius", "must be positive; set R > 0.");
    }

    template <int dim>
    void
    Ball<dim>::create_coarse_mesh(dealii::Triangulation<dim> &tria) const
    {
      dealii::Triangulation<dim> ball;
      dealii::GridGenerator::hyper_ball_balanced(ball, center, radius);
      ball.refine_global(n_refinements);
      dealii::GridGenerator::flatten_triangulation(ball, tria);
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            cell->face(f)->set_boundary_id(0);
    }

    template <int dim>
    std::size_t
    Ball<dim>::predicted_n_cells() const
    {
      // Only the unrefined ball is built (12 or 32 cells).
      dealii::Triangulation<dim> ball;
      dealii::GridGenerator::hyper_ball_balanced(ball, center, radius);
      return std::size_t(ball.n_active_cells()) << (dim * n_refinements);
    }

    template <int dim>
    std::string
    Ball<dim>::resolution_parameters() const
    {
      return "'Global refinements'";
    }

    template <int dim>
    BodyCoordinates<dim>
    Ball<dim>::body_coordinates(const dealii::Point<dim> &X) const
    {
      BodyCoordinates<dim>         b;
      const dealii::Tensor<1, dim> d = X - center;
      const double                 r = d.norm();
      b.s                            = r;
      b.length                       = radius;
      b.zeta                         = radius - r;
      b.thickness                    = radius;
      // At the centre the radial direction is undefined: use e_x.
      if (r > 1e-12 * radius)
        b.tangent = d / r;
      else
        b.tangent[0] = 1;
      b.normal = b.tangent;
      return b;
    }

    template <int dim>
    std::string
    Ball<dim>::boundary_id_description() const
    {
      return "0: the surface\n";
    }

    template class Ball<2>;
    template class Ball<3>;
  } // namespace Geometry
} // namespace fdas

FDAS_REGISTER_GEOMETRY(fdas::Geometry::Ball,
                       "ball",
                       "A disk (2D) or sphere (3D) of radius R, refined on its "
                       "round manifold; boundary id 0 = the surface.")

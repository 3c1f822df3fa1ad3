#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <fdas/core/parameter_lists.h>
#include <fdas/solid/geometry/disk.h>
#include <fdas/solid/geometry/extruded_disk.h>

#include <cmath>

namespace fdas
{
  namespace Geometry
  {
    namespace
    {
      const std::string disk_path = "Solid/Geometry/disk/";
    }

    template <int dim>
    void
    Disk<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry(
        "Center",
        zero_list(dim),
        list_of_doubles(dim),
        "Centre of the disk's mid-surface (3 values). The disk "
        "occupies distance <= R from this point in the x-z plane "
        "and |y - y_c| <= h/2.");
      prm.declare_entry("Radius",
                        "0.5",
                        Patterns::Double(0),
                        "Radius R of the disk (> 0). The rim (boundary id 0) "
                        "is a polygon with 4 * 2^(Global refinements) sides "
                        "inscribed in the circle.");
      prm.declare_entry(
        "Thickness",
        "0.03",
        Patterns::Double(0),
        "Thickness h along y (> 0). Boundary id 2 is the bottom "
        "face y = y_c - h/2, 3 the top face y = y_c + h/2.");
      prm.declare_entry("Global refinements",
                        "3",
                        Patterns::Integer(0, 10),
                        "Refinements of the 5-cell 2D disk before extrusion: "
                        "5 * 4^n cells per layer.");
      prm.declare_entry("Cells across thickness",
                        "2",
                        Patterns::Integer(1),
                        "Number of cell layers across the thickness.");
    }

    template <int dim>
    void
    Disk<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      if (dim != 3)
        throw InputError("Solid/Geometry",
                         "the geometry 'disk' is a 3D circular plate; in 2D a "
                         "plate cross-section is a rectangle: use 'box'.");
      center    = get_point<dim>(prm, "Center");
      radius    = prm.get_double("Radius");
      thickness = prm.get_double("Thickness");
      if (!(radius > 0))
        throw InputError(disk_path + "Radius", "must be positive; set R > 0.");
      if (!(thickness > 0))
        throw InputError(disk_path + "Thickness",
                         "must be positive; set h > 0.");
      n_refinements = prm.get_integer("Global refinements");
      n_layers      = prm.get_integer("Cells across thickness");
    }

    template <int dim>
    void
    Disk<dim>::create_coarse_mesh(dealii::Triangulation<dim> &tria) const
    {
      if constexpr (dim == 3)
        {
          using namespace dealii;
          Triangulation<3> extruded;
          create_extruded_disk(
            radius, n_refinements, n_layers, thickness, extruded);

          // (a, b, c) -> (a, c - h/2, -b): a proper rotation (keeps cell
          // orientation), disk in x-z, thickness along y.
          const Point<3> c = center;
          const double   h = thickness;
          GridTools::transform(
            [c, h](const Point<3> &p) {
              return Point<3>(c[0] + p[0], c[1] + p[2] - 0.5 * h, c[2] - p[1]);
            },
            extruded);
          tria.copy_triangulation(extruded);
        }
      else
        {
          (void)tria;
          throw InputError("Solid/Geometry",
                           "the geometry 'disk' is 3D only; use 'box' in 2D.");
        }
    }

    template <int dim>
    std::size_t
    Disk<dim>::predicted_n_cells() const
    {
      // deal.II's 2D hyper_ball has 5 cells; each refinement makes 4.
      return dim == 3 ? (std::size_t(5) << (2 * n_refinements)) * n_layers : 0;
    }

    template <int dim>
    std::string
    Disk<dim>::resolution_parameters() const
    {
      return "'Global refinements', 'Cells across thickness'";
    }

    template <int dim>
    BodyCoordinates<dim>
    Disk<dim>::body_coordinates(const dealii::Point<dim> &X) const
    {
      BodyCoordinates<dim> b;
      if constexpr (dim == 3)
        {
          const dealii::Tensor<1, dim> d = X - center;
          const double                 r = std::hypot(d[0], d[2]);
          b.s                            = r;
          b.length                       = radius;
          b.zeta                         = d[1] + 0.5 * thickness;
          b.thickness                    = thickness;
          // At the centre the radial direction is undefined: use e_x.
          if (r > 1e-12 * radius)
            {
              b.tangent[0] = d[0] / r;
              b.tangent[2] = d[2] / r;
            }
          else
            b.tangent[0] = 1;
          b.normal[1] = 1;
        }
      else
        {
          (void)X;
          throw InputError("Solid/Geometry",
                           "the geometry 'disk' is 3D only; use 'box' in 2D.");
        }
      return b;
    }

    template <int dim>
    std::string
    Disk<dim>::boundary_id_description() const
    {
      return "0: rim (lateral surface)\n"
             "2: bottom face (y min)\n"
             "3: top face (y max)\n";
    }

    template class Disk<2>;
    template class Disk<3>;
  } // namespace Geometry
} // namespace fdas

FDAS_REGISTER_GEOMETRY(
  fdas::Geometry::Disk,
  "disk",
  "A circular plate (3D only) of radius R in the x-z plane "
  "and thickness h along y; boundary ids 0 = rim, "
  "2 = bottom, 3 = top.")

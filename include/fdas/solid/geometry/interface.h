#ifndef fdas_solid_geometry_interface_h
#define fdas_solid_geometry_interface_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/grid/tria.h>

#include <fdas/core/plugin_registry.h>

#include <cstddef>
#include <string>

namespace fdas
{
  namespace Geometry
  {
    /**
     * Body-fitted coordinates of a reference point: what actuation patterns
     * need to place contraction on a surface, over a segment of the body.
     */
    template <int dim>
    struct BodyCoordinates
    {
      /// Coordinate along the body (arc length from the head, or radius for a
      /// disk).
      double s = 0;
      /// Total length of the body along s.
      double length = 1;
      /// Distance from the bottom (2D beam, plate, disk) or inner (bell)
      /// surface.
      double zeta = 0;
      /// Local thickness, so that h - zeta is the distance from the top / outer
      /// surface.
      double thickness = 1;
      /// Unit vector along s (x for a beam, radial or meridional for disk and
      /// bell).
      dealii::Tensor<1, dim> tangent;
      /// Unit vector across the thickness, from the bottom / inner surface
      /// outwards.
      dealii::Tensor<1, dim> normal;
    };

    /**
     * A solid geometry: builds the reference mesh (with boundary ids that a
     * scene can clamp) and knows its body coordinates.
     * Convention: length along x, thickness along y, width along z.
     */
    template <int dim>
    class Interface
    {
    public:
      virtual ~Interface() = default;

      /// Reads the plugin's subsection (the handler is already inside it).
      virtual void
      parse_parameters(dealii::ParameterHandler &prm) = 0;

      /// Builds the full-resolution mesh (all cells on the coarsest level).
      virtual void
      create_coarse_mesh(dealii::Triangulation<dim> &tria) const = 0;

      /// The number of cells create_coarse_mesh() builds, from the
      /// parameters alone, so that the memory estimate comes before any
      /// allocation; 0 if only building the mesh tells (a mesh file).
      virtual std::size_t
      predicted_n_cells() const
      {
        return 0;
      }

      /// The entries of the plugin's subsection that set the number of cells
      /// (quoted, comma-separated), for the message of a mesh too large.
      virtual std::string
      resolution_parameters() const
      {
        return "";
      }

      /// Body coordinates of the reference point @p X.
      virtual BodyCoordinates<dim>
      body_coordinates(const dealii::Point<dim> &X) const = 0;

      /// One line per boundary id the mesh uses, for the documentation.
      virtual std::string
      boundary_id_description() const = 0;

      /// True if the mesh carries material ids of its own (a mesh file);
      /// otherwise the solid sets every id to 0 (deal.II's colorizing mesh
      /// generators number cells by octant), before 'Material id function'.
      virtual bool
      has_material_ids() const
      {
        return false;
      }
    };
  } // namespace Geometry
} // namespace fdas

/// Registers a geometry class template for dim = 2 and 3.
#define FDAS_REGISTER_GEOMETRY(classname, name, description) \
  FDAS_REGISTER_PLUGIN(::fdas::Geometry::Interface,          \
                       classname,                            \
                       name,                                 \
                       description)

#endif

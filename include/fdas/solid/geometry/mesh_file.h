#ifndef fdas_solid_geometry_mesh_file_h
#define fdas_solid_geometry_mesh_file_h

#include <deal.II/base/point.h>

#include <fdas/solid/geometry/interface.h>

namespace fdas
{
  namespace Geometry
  {
    /**
     * A mesh read from a gmsh .msh file (GridIn::read_msh: ASCII formats 2.2
     * and 4.1), optionally scaled. Boundary ids are the file's physical tags
     * of the boundary elements (0 where none is given). Body coordinates come
     * from the bounding box of the mesh: s = x - xmin over the length
     * xmax - xmin, zeta = y - ymin over the thickness ymax - ymin.
     */
    template <int dim>
    class MeshFile : public Interface<dim>
    {
    public:
      /// Declares "File name" and "Scale".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads the parameters and checks that the file can be opened.
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// Reads the file into @p tria (and remembers the bounding box).
      void
      create_coarse_mesh(dealii::Triangulation<dim> &tria) const override;

      /// Bounding-box body coordinates (see the class documentation).
      BodyCoordinates<dim>
      body_coordinates(const dealii::Point<dim> &X) const override;

      /// Says that the ids are the physical tags of the file.
      std::string
      boundary_id_description() const override;
      /// The file's material ids are the scene's.
      bool
      has_material_ids() const override
      {
        return true;
      }

      /// Sets the parameter path that errors name (default "Solid/Geometry/
      /// mesh file"), for other users of this subsection (rigid bodies).
      void
      set_parameter_path(const std::string &path);

    private:
      /// Reads the file into @p tria; throws an InputError if that fails.
      void
      read(dealii::Triangulation<dim> &tria) const;

      std::string parameter_path = "Solid/Geometry/mesh file";
      std::string file_name;
      double      scale = 1;
      // The bounding box, computed from the file in parse_parameters().
      dealii::Point<dim> lower, upper;
    };
  } // namespace Geometry
} // namespace fdas

#endif

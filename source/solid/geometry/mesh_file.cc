#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <fdas/core/input_error.h>
#include <fdas/solid/geometry/mesh_file.h>

#include <fstream>

namespace fdas
{
  namespace Geometry
  {
    template <int dim>
    void
    MeshFile<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry(
        "File name",
        "",
        Patterns::FileName(),
        "A gmsh .msh file (ASCII format 2.2 or 4.1) with "
        "quadrilaterals (2D) or hexahedra (3D); a relative path "
        "is resolved against the current directory. Boundary "
        "ids are the physical tags of the boundary lines (2D) or "
        "surfaces (3D); the body coordinates use the bounding "
        "box (length along x, thickness along y).");
      prm.declare_entry("Scale",
                        "1",
                        Patterns::Double(0),
                        "Factor (> 0) by which all vertex coordinates are "
                        "multiplied after reading.");
    }

    template <int dim>
    void
    MeshFile<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      file_name = prm.get("File name");
      scale     = prm.get_double("Scale");
      if (!(scale > 0))
        throw InputError(parameter_path + "/Scale",
                         "must be positive; use 1 to keep the file's units.");
      // Read once now: a bad file stops the run before any work, and the
      // bounding box is needed for body_coordinates().
      dealii::Triangulation<dim> tria;
      read(tria);
      const auto box = dealii::GridTools::compute_bounding_box(tria);
      lower          = box.get_boundary_points().first;
      upper          = box.get_boundary_points().second;
    }

    template <int dim>
    void
    MeshFile<dim>::read(dealii::Triangulation<dim> &tria) const
    {
      const std::string param = parameter_path + "/File name";
      if (file_name.empty())
        throw InputError(param, "no file given; set it to a gmsh .msh file.");
      std::ifstream in(file_name);
      if (!in)
        throw InputError(param,
                         "cannot open '" + file_name +
                           "' (relative paths are resolved against the current "
                           "directory); check the name or give an absolute "
                           "path.");
      dealii::GridIn<dim> grid_in(tria);
      try
        {
          grid_in.read_msh(in);
        }
      catch (const std::exception &e)
        {
          throw InputError(
            param,
            "cannot read '" + file_name + "' as a gmsh mesh of dimension " +
              std::to_string(dim) + " (" + e.what() +
              "); export it as ASCII .msh 2.2 with quads/hexes.");
        }
      if (scale != 1)
        dealii::GridTools::scale(scale, tria);
    }

    template <int dim>
    void
    MeshFile<dim>::create_coarse_mesh(dealii::Triangulation<dim> &tria) const
    {
      read(tria);
    }

    template <int dim>
    void
    MeshFile<dim>::set_parameter_path(const std::string &path)
    {
      parameter_path = path;
    }

    template <int dim>
    BodyCoordinates<dim>
    MeshFile<dim>::body_coordinates(const dealii::Point<dim> &X) const
    {
      BodyCoordinates<dim> b;
      b.s          = X[0] - lower[0];
      b.length     = upper[0] - lower[0];
      b.zeta       = X[1] - lower[1];
      b.thickness  = upper[1] - lower[1];
      b.tangent[0] = 1;
      b.normal[1]  = 1;
      return b;
    }

    template <int dim>
    std::string
    MeshFile<dim>::boundary_id_description() const
    {
      return "ids as given by the physical tags of the boundary elements in '" +
             file_name + "' (0 where none)\n";
    }

    template class MeshFile<2>;
    template class MeshFile<3>;
  } // namespace Geometry
} // namespace fdas

FDAS_REGISTER_GEOMETRY(fdas::Geometry::MeshFile,
                       "mesh file",
                       "A mesh imported from a gmsh .msh file, optionally "
                       "scaled; boundary ids are the file's physical tags.")

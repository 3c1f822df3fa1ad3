#include <deal.II/grid/grid_generator.h>

#include <fdas/core/parameter_lists.h>
#include <fdas/solid/geometry/box.h>

namespace fdas
{
  namespace Geometry
  {
    namespace
    {
      const std::string box_path = "Solid/Geometry/box/";
    }

    template <int dim>
    void
    Box<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry(
        "Origin",
        zero_list(dim),
        list_of_doubles(dim),
        "The corner (x0, y0[, z0]) with the smallest coordinates; "
        "exactly dim comma-separated values (2 in 2D, 3 in 3D).");
      prm.declare_entry("Length",
                        "1",
                        Patterns::Double(0),
                        "Length L of the body along x (> 0). Boundary id 0 is "
                        "the face x = x0 (head), 1 the face x = x0 + L.");
      prm.declare_entry(
        "Thickness",
        "0.03",
        Patterns::Double(0),
        "Thickness h along y (> 0). Boundary id 2 is the bottom "
        "y = y0, 3 the top y = y0 + h.");
      prm.declare_entry("Width",
                        "0.25",
                        Patterns::Double(0),
                        "Width W along z (> 0), 3D only (ignored in 2D). "
                        "Boundary ids 4 and 5 are z = z0 and z = z0 + W.");
      prm.declare_entry("Cells along length",
                        "160",
                        Patterns::Integer(1),
                        "Number of cells along x.");
      prm.declare_entry("Cells across thickness",
                        "8",
                        Patterns::Integer(1),
                        "Number of cells along y.");
      prm.declare_entry("Cells across width",
                        "1",
                        Patterns::Integer(1),
                        "Number of cells along z (3D only, ignored in 2D).");
    }

    template <int dim>
    void
    Box<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      origin    = get_point<dim>(prm, "Origin");
      length    = prm.get_double("Length");
      thickness = prm.get_double("Thickness");
      width     = prm.get_double("Width");
      if (!(length > 0))
        throw InputError(box_path + "Length",
                         "must be positive; set a length > 0.");
      if (!(thickness > 0))
        throw InputError(box_path + "Thickness",
                         "must be positive; set a thickness > 0.");
      if (dim == 3 && !(width > 0))
        throw InputError(box_path + "Width",
                         "must be positive; set a width > 0.");
      n_length    = prm.get_integer("Cells along length");
      n_thickness = prm.get_integer("Cells across thickness");
      n_width     = prm.get_integer("Cells across width");
    }

    template <int dim>
    void
    Box<dim>::create_coarse_mesh(dealii::Triangulation<dim> &tria) const
    {
      std::vector<unsigned int> repetitions = {n_length, n_thickness};
      dealii::Point<dim>        top         = origin;
      top[0] += length;
      top[1] += thickness;
      if (dim == 3)
        {
          repetitions.push_back(n_width);
          top[2] += width;
        }
      // colorize = true gives ids 2d (min) and 2d+1 (max) for direction d.
      dealii::GridGenerator::subdivided_hyper_rectangle(
        tria, repetitions, origin, top, /*colorize=*/true);
    }

    template <int dim>
    std::size_t
    Box<dim>::predicted_n_cells() const
    {
      return std::size_t(n_length) * n_thickness * (dim == 3 ? n_width : 1);
    }

    template <int dim>
    std::string
    Box<dim>::resolution_parameters() const
    {
      return dim == 3 ? "'Cells along length', 'Cells across thickness', "
                        "'Cells across width'" :
                        "'Cells along length', 'Cells across thickness'";
    }

    template <int dim>
    BodyCoordinates<dim>
    Box<dim>::body_coordinates(const dealii::Point<dim> &X) const
    {
      BodyCoordinates<dim> b;
      b.s          = X[0] - origin[0];
      b.length     = length;
      b.zeta       = X[1] - origin[1];
      b.thickness  = thickness;
      b.tangent[0] = 1;
      b.normal[1]  = 1;
      return b;
    }

    template <int dim>
    std::string
    Box<dim>::boundary_id_description() const
    {
      std::string s = "0: x = x0 (head, clamp)\n"
                      "1: x = x0 + L (tail)\n"
                      "2: y = y0 (bottom)\n"
                      "3: y = y0 + h (top)\n";
      if (dim == 3)
        s += "4: z = z0\n"
             "5: z = z0 + W\n";
      return s;
    }

    template class Box<2>;
    template class Box<3>;
  } // namespace Geometry
} // namespace fdas

FDAS_REGISTER_GEOMETRY(
  fdas::Geometry::Box,
  "box",
  "A rectangular beam (2D) or plate (3D) [x0,x0+L]x[y0,y0+h]"
  "(x[z0,z0+W]) with a uniform mesh; boundary ids 0/1 = x "
  "min/max, 2/3 = y min/max, 4/5 = z min/max.")

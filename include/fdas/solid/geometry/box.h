#ifndef fdas_solid_geometry_box_h
#define fdas_solid_geometry_box_h

#include <fdas/solid/geometry/interface.h>

namespace fdas
{
  namespace Geometry
  {
    /**
     * A beam (2D) or plate (3D): [x0, x0+L] x [y0, y0+h] (x [z0, z0+W] in 3D),
     * meshed with a uniform subdivided_hyper_rectangle.
     * Boundary ids: 0 = x min (head, the usual clamp), 1 = x max, 2 = y min
     * (bottom), 3 = y max (top), 4 = z min, 5 = z max.
     * Body coordinates: s = x - x0, zeta = y - y0, tangent e_x, normal e_y.
     */
    template <int dim>
    class Box : public Interface<dim>
    {
    public:
      /// Declares Origin, Length, Thickness, Width (3D) and the cell counts.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads and checks the parameters (positive sizes, dim origin values).
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// A uniform mesh, all cells on level 0.
      void
      create_coarse_mesh(dealii::Triangulation<dim> &tria) const override;

      std::size_t
      predicted_n_cells() const override;

      std::string
      resolution_parameters() const override;

      /// s = x - x0 along the length, zeta = y - y0 across the thickness.
      BodyCoordinates<dim>
      body_coordinates(const dealii::Point<dim> &X) const override;

      /// Lists the boundary ids 0..2*dim-1.
      std::string
      boundary_id_description() const override;

    private:
      dealii::Point<dim> origin;
      double             length      = 1;
      double             thickness   = 0.03;
      double             width       = 0.25;
      unsigned int       n_length    = 160;
      unsigned int       n_thickness = 8;
      unsigned int       n_width     = 1;
    };
  } // namespace Geometry
} // namespace fdas

#endif

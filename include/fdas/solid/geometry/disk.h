#ifndef fdas_solid_geometry_disk_h
#define fdas_solid_geometry_disk_h

#include <fdas/solid/geometry/interface.h>

namespace fdas
{
  namespace Geometry
  {
    /**
     * A circular plate (3D only) of radius R in the x-z plane and thickness h
     * along y, centred at "Center" (the centre of its mid-surface). Built from
     * a refined, flattened 2D hyper_ball extruded across the thickness, so the
     * rim is a polygon with 4 * 2^refinements sides whose vertices lie on the
     * circle. Boundary ids: 0 = rim, 2 = bottom (y min), 3 = top (y max).
     * Body coordinates: s = distance from the axis, length = R,
     * zeta = y - y_bottom, tangent = radial unit vector, normal = e_y.
     */
    template <int dim>
    class Disk : public Interface<dim>
    {
    public:
      /// Declares Center, Radius, Thickness, Global refinements, Cells across
      /// thickness.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads and checks the parameters; an InputError in 2D (use box there).
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The extruded disk, all cells on level 0, no manifolds attached.
      void
      create_coarse_mesh(dealii::Triangulation<dim> &tria) const override;

      std::size_t
      predicted_n_cells() const override;

      std::string
      resolution_parameters() const override;

      /// Radial coordinate s, height zeta above the bottom face.
      BodyCoordinates<dim>
      body_coordinates(const dealii::Point<dim> &X) const override;

      /// Lists the boundary ids 0, 2, 3.
      std::string
      boundary_id_description() const override;

    private:
      dealii::Point<dim> center;
      double             radius        = 0.5;
      double             thickness     = 0.03;
      unsigned int       n_refinements = 3;
      unsigned int       n_layers      = 2;
    };
  } // namespace Geometry
} // namespace fdas

#endif

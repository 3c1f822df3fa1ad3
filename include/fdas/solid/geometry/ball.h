#ifndef fdas_solid_geometry_ball_h
#define fdas_solid_geometry_ball_h

#include <fdas/solid/geometry/interface.h>

namespace fdas
{
  namespace Geometry
  {
    /**
     * A disk (2D) or sphere (3D) of radius R around a centre: deal.II's
     * hyper_ball_balanced (12 cells in 2D, 32 in 3D, of similar size: the
     * markers of an immersed ball are then about evenly spaced) refined
     * 'Global refinements' times on its spherical manifold, so the surface
     * stays round. Boundary id 0:
     * the surface. Body coordinates: s = |X - c| (radius), tangent radial,
     * zeta = R - s (depth below the surface), normal radial.
     */
    template <int dim>
    class Ball : public Interface<dim>
    {
    public:
      /// Declares Center, Radius and Global refinements.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads and checks them.
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The refined ball, flattened to one level.
      void
      create_coarse_mesh(dealii::Triangulation<dim> &tria) const override;

      std::size_t
      predicted_n_cells() const override;

      std::string
      resolution_parameters() const override;

      /// Radial body coordinates.
      BodyCoordinates<dim>
      body_coordinates(const dealii::Point<dim> &X) const override;

      /// Lists boundary id 0.
      std::string
      boundary_id_description() const override;

    private:
      dealii::Point<dim> center;
      double             radius        = 0.5;
      unsigned int       n_refinements = 2;
    };
  } // namespace Geometry
} // namespace fdas

#endif

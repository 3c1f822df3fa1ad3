#ifndef fdas_solid_geometry_shell_h
#define fdas_solid_geometry_shell_h

#include <fdas/solid/geometry/interface.h>

namespace fdas
{
  namespace Geometry
  {
    /**
     * A thick-walled ring (2D: a cylinder in plane strain) or spherical shell
     * (3D) R_i <= |X - c| <= R_o: deal.II's hyper_shell refined 'Global
     * refinements' times on its spherical manifold, so both surfaces stay
     * round. Boundary ids 0: the inner surface, 1: the outer surface. Body
     * coordinates: s = |X - c| - R_i (across the wall), tangent and normal
     * radial, zeta = s (distance from the inner surface).
     */
    template <int dim>
    class Shell : public Interface<dim>
    {
    public:
      /// Declares Center, Inner radius, Outer radius, Cells around and
      /// Global refinements.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads and checks them.
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The refined shell, flattened to one level.
      void
      create_coarse_mesh(dealii::Triangulation<dim> &tria) const override;

      std::size_t
      predicted_n_cells() const override;

      std::string
      resolution_parameters() const override;

      /// Radial body coordinates.
      BodyCoordinates<dim>
      body_coordinates(const dealii::Point<dim> &X) const override;

      /// Lists boundary ids 0 and 1.
      std::string
      boundary_id_description() const override;

    private:
      dealii::Point<dim> center;
      double             inner_radius = 0.5, outer_radius = 1;
      unsigned int       n_cells = 0, n_refinements = 2;
    };
  } // namespace Geometry
} // namespace fdas

#endif

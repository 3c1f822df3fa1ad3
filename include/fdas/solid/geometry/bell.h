#ifndef fdas_solid_geometry_bell_h
#define fdas_solid_geometry_bell_h

#include <fdas/solid/geometry/interface.h>

namespace fdas
{
  namespace Geometry
  {
    /**
     * A jellyfish bell (3D only): a cap of the ellipsoid
     * (x/R1)^2 + (y/R2)^2 + (z/R3)^2 = 1 around "Center", axis along y, apex
     * at Center + (0, R2, 0). The ellipsoid is the outer (exterior) surface;
     * the inner (subumbrellar) surface is offset along the inward normal by
     * the local thickness t = h + epsilon * (1 - (s/s_t)^2)^2 for s < s_t
     * (t = h beyond), with s the meridional arc length from the apex and
     * s_t = (Thickened fraction) * (arc length to the rim). This profile is
     * a modelling choice (the paper only says that the top is thickened by
     * epsilon): it is flat at the apex and joins t = h with zero slope.
     *
     * Parametrization: the outer surface point for the parametric angles
     * (theta, phi) is S = (R1 sin(theta) cos(phi), R2 cos(theta),
     * R3 sin(theta) sin(phi)); the mesh is the unit 2D disk (polar radius rho,
     * angle phi in the x-z plane from +x towards +z) with theta = rho * opening
     * angle, extruded over q in [0, 1] (q = 0 inner, q = 1 outer surface).
     * Boundary ids: 0 = rim, 2 = inner surface, 3 = outer surface.
     */
    template <int dim>
    class Bell : public Interface<dim>
    {
    public:
      /// Declares centre, semi-axes, opening angle, thickness profile,
      /// resolution.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads and checks the parameters; an InputError in 2D.
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The mapped, extruded disk, all cells on level 0. Throws an InputError
      /// if at some vertex the local thickness reaches the radius of
      /// curvature of the outer surface (the inner surface would fold), or a
      /// cell is inverted.
      void
      create_coarse_mesh(dealii::Triangulation<dim> &tria) const override;

      std::size_t
      predicted_n_cells() const override;

      std::string
      resolution_parameters() const override;

      /// Inverts the mapping for (theta, phi, q) by Newton's method: s = arc
      /// length on the outer surface from the apex, zeta = q * t, tangent =
      /// meridional direction away from the apex (e_x at the apex), normal =
      /// outward unit normal. Costs tens of microseconds per point: callers
      /// should compute it once per reference point and keep it.
      BodyCoordinates<dim>
      body_coordinates(const dealii::Point<dim> &X) const override;

      /// Lists the boundary ids 0, 2, 3.
      std::string
      boundary_id_description() const override;

      /// Point at parametric angles (theta, phi) and thickness fraction q.
      dealii::Point<dim>
      point(const double theta, const double phi, const double q) const;

      /// Meridional arc length of the outer surface from the apex to theta.
      double
      arc_length(const double theta, const double phi) const;

      /// Arc length from the apex to the rim along the meridian phi.
      double
      rim_arc_length(const double phi) const;

      /// Local thickness at (theta, phi).
      double
      local_thickness(const double theta, const double phi) const;

    private:
      /// The map from (u, v) = theta (cos phi, sin phi) and q, smooth at the
      /// apex.
      dealii::Point<dim>
      map_uvq(const double u, const double v, const double q) const;

      /// Largest absolute principal curvature of the outer surface at (u, v).
      double
      max_curvature(const double u, const double v) const;

      dealii::Point<dim> center;
      double             R1 = 0.5, R2 = 0.25, R3 = 0.5;
      double             opening_angle           = M_PI / 2; // radians
      double             axisymmetric_rim_length = -1; // cached if R1 == R3
      double             thickness               = 0.03;
      double             top_thickening          = 0;
      double             thickened_fraction      = 0.5;
      unsigned int       n_refinements           = 3;
      unsigned int       n_layers                = 2;
    };
  } // namespace Geometry
} // namespace fdas

#endif

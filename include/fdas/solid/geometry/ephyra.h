#ifndef fdas_solid_geometry_ephyra_h
#define fdas_solid_geometry_ephyra_h

#include <fdas/solid/geometry/interface.h>

namespace fdas
{
  namespace Geometry
  {
    /**
     * A baby jellyfish (ephyra, seed paper Sec. 3.2 and Fig. 15; 3D only): a
     * thin circular disk of radius R with n straight arms of width w that
     * reach the distance R + L from the axis, in the x-z plane, thickness h
     * along y, centred at "Center" (the centre of the mid-surface).
     *
     * Planform: the union of the disk r <= R and the n rectangles
     * {0 <= u <= R + L, |v| <= w/2} in the frames (u along, v across) of the
     * arm directions (cos phi_k, 0, sin phi_k), phi_k = 2 pi k / n (arm 0
     * along +x). Neighbouring arms do not overlap outside the disk if and
     * only if w < 2 R sin(pi/n) (checked). Its area is
     * pi R^2 + n [w (R + L) - (w/2) sqrt(R^2 - w^2/4) - R^2 asin(w/(2R))].
     *
     * Mesh (gmsh-free): a hand-built coarse quadrilateral planform, refined
     * globally with the rim arcs on the circle (transfinite interpolation
     * inside the cells next to them), flattened to one level and extruded
     * across the thickness. Per arm k: a kite (centre, arm axis, the point
     * Q_k where the side lines of arms k and k+1 meet on the bisector, next
     * arm axis); the arm as two columns (between its axis and either side
     * line) from the kites through the disk to the tip, two coarse cells
     * inside the disk and m outside; and the curvilinear triangle between
     * two arms (Q_k and the rim arc) split into three quadrilaterals. The
     * disk rim between arms is a polygon with vertices on the circle; the
     * arm sides and tips are exact. Coarse cells: n (8 + 2 m). The cell
     * angles stay within about 360/n and 180 - 360/n degrees for n >= 8 (45
     * and 135 for n = 8) and 55 and 126 degrees for n = 3 to 6 (measured for
     * widths of 0.2 to 0.9 of the limit, refinements 0 to 5); the kites
     * are cot(pi/n) times longer than wide, so many arms give long cells at
     * the centre.
     *
     * Boundary ids: 0 = disk rim between the arms, 1 = arm sides,
     * 2 = bottom (y min), 3 = top (y max), 4 = arm tips.
     *
     * Body coordinates (as for 'disk'): s = distance from the axis (the line
     * through Center along y), length = R + L, zeta = y - y_bottom,
     * tangent = radial unit vector (e_x on the axis), normal = e_y. The tip
     * corners lie at s = sqrt((R + L)^2 + w^2/4), slightly beyond length.
     */
    template <int dim>
    class Ephyra : public Interface<dim>
    {
    public:
      /// Declares Center, Disk radius, Number of arms, Arm length, Arm width,
      /// Thickness, Global refinements, Cells along arm, Cells across
      /// thickness.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads and checks the parameters: an InputError in 2D, for
      /// non-positive sizes and for arms that overlap (w >= 2 R sin(pi/n)).
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The extruded planform, all cells on level 0, no manifolds attached.
      void
      create_coarse_mesh(dealii::Triangulation<dim> &tria) const override;

      std::size_t
      predicted_n_cells() const override;

      std::string
      resolution_parameters() const override;

      /// Radial coordinate s, height zeta above the bottom face.
      BodyCoordinates<dim>
      body_coordinates(const dealii::Point<dim> &X) const override;

      /// Lists the boundary ids 0 to 4.
      std::string
      boundary_id_description() const override;

      /// The refined 2D planform in the (a, b) plane, centred at the origin,
      /// arm k along (cos phi_k, sin phi_k); the 3D point is
      /// Center + (a, zeta - h/2, -b) (the arm set is mirror symmetric, so
      /// the arms point along (cos phi_k, 0, sin phi_k) as well). Lateral
      /// boundary ids 0, 1, 4 as in 3D; flat manifolds.
      void
      create_planform(dealii::Triangulation<2> &planform) const;

    private:
      /// Cells along each arm beyond the rim ('Cells along arm', or about
      /// the arm length over half its width).
      unsigned int
      cells_along_arm() const;

      dealii::Point<dim> center;
      double             radius        = 0.25;
      unsigned int       n_arms        = 8;
      double             arm_length    = 0.25;
      double             arm_width     = 0.12;
      double             thickness     = 0.03;
      unsigned int       n_refinements = 2;
      unsigned int       n_arm_cells   = 0; // 0: automatic
      unsigned int       n_layers      = 2;
    };
  } // namespace Geometry
} // namespace fdas

#endif

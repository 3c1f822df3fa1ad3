#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <fdas/core/parameter_lists.h>
#include <fdas/solid/geometry/ephyra.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fdas
{
  namespace Geometry
  {
    namespace
    {
      const std::string ephyra_path = "Solid/Geometry/ephyra/";

      /// Manifold ids of the 2D planform while it is refined.
      constexpr dealii::types::manifold_id rim_manifold_id = 0;
      constexpr dealii::types::manifold_id tfi_manifold_id = 1;

      /// A number with 4 significant digits, for messages.
      std::string
      str(const double x)
      {
        std::ostringstream s;
        s << std::setprecision(4) << x;
        return s.str();
      }
    } // namespace

    template <int dim>
    void
    Ephyra<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry(
        "Center",
        zero_list(dim),
        list_of_doubles(dim),
        "Centre of the disk's mid-surface (3 values). The body lies in "
        "|y - y_c| <= h/2; its axis (s = 0) is the line through this "
        "point along y.");
      prm.declare_entry(
        "Disk radius",
        "0.25",
        Patterns::Double(0),
        "Radius R of the central disk (> 0). The rim between the arms "
        "(boundary id 0) is a polygon inscribed in the circle. Chosen: the "
        "paper gives no dimensions for its ephyra (Fig. 15); the default "
        "R + L = 0.5 is the radius of its disk and bell.");
      prm.declare_entry(
        "Number of arms",
        "8",
        Patterns::Integer(3),
        "Number n >= 3 of arms, equally spaced, arm k along "
        "(cos phi_k, 0, sin phi_k), phi_k = 2 pi k / n (arm 0 along +x). "
        "The default 8 is the ephyra of Nawroth et al., the design the "
        "paper follows (its ref. [5]).");
      prm.declare_entry(
        "Arm length",
        "0.25",
        Patterns::Double(0),
        "Length L of each arm beyond the disk (> 0): the flat arm tips "
        "(boundary id 4) are at the distance R + L from the axis along the "
        "arm's centre line. Chosen (see 'Disk radius').");
      prm.declare_entry(
        "Arm width",
        "0.12",
        Patterns::Double(0),
        "Width w of each arm (> 0), constant from the disk to the tip; the "
        "straight arm sides have boundary id 1. Neighbouring arms must not "
        "overlap: w < 2 R sin(pi/n) (0.1913 for the defaults; checked). "
        "Chosen: about 0.6 of that limit.");
      prm.declare_entry(
        "Thickness",
        "0.03",
        Patterns::Double(0),
        "Thickness h along y (> 0), the paper's thickness of its thin "
        "plate, disk and bell. Boundary id 2 is the bottom face "
        "y = y_c - h/2, 3 the top face y = y_c + h/2.");
      prm.declare_entry(
        "Global refinements",
        "2",
        Patterns::Integer(0, 8),
        "Refinements r of the coarse planform of n (8 + 2 m) quadrilaterals "
        "(m = 'Cells along arm') before extrusion: n (8 + 2 m) 4^r cells "
        "per layer; the rim between two arms is a polygon of 2^(r+1) sides. "
        "The defaults give cells of about 0.015 (0.036 x 0.015 in the kites "
        "at the centre).");
      prm.declare_entry(
        "Cells along arm",
        "0",
        Patterns::Integer(0, 1000),
        "Number m of coarse cells along each arm beyond the disk (before "
        "the refinements); 0 = automatic: the nearest integer to 2 L / w, "
        "at least 1, so that the coarse arm cells are about square.");
      prm.declare_entry("Cells across thickness",
                        "2",
                        Patterns::Integer(1),
                        "Number of cell layers across the thickness.");
    }

    template <int dim>
    void
    Ephyra<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      if (dim != 3)
        throw InputError("Solid/Geometry",
                         "the geometry 'ephyra' is a 3D plate with arms; it "
                         "has no 2D version. Run in 3D, or use 'box' in 2D.");
      center     = get_point<dim>(prm, "Center");
      radius     = prm.get_double("Disk radius");
      n_arms     = prm.get_integer("Number of arms");
      arm_length = prm.get_double("Arm length");
      arm_width  = prm.get_double("Arm width");
      thickness  = prm.get_double("Thickness");
      for (const auto &[name, value] :
           {std::make_pair("Disk radius", radius),
            std::make_pair("Arm length", arm_length),
            std::make_pair("Arm width", arm_width),
            std::make_pair("Thickness", thickness)})
        if (!(value > 0))
          throw InputError(ephyra_path + name, "must be positive.");
      const double max_width = 2 * radius * std::sin(M_PI / n_arms);
      if (!(arm_width < max_width))
        throw InputError(
          ephyra_path + "Arm width",
          "w = " + str(arm_width) + " makes neighbouring arms overlap: with " +
            std::to_string(n_arms) + " arms on a disk of radius " +
            str(radius) + " the arms must be narrower than 2 R sin(pi/n) = " +
            str(max_width) +
            ". Reduce 'Arm width', or use fewer arms or a larger 'Disk "
            "radius'.");
      n_refinements = prm.get_integer("Global refinements");
      n_arm_cells   = prm.get_integer("Cells along arm");
      n_layers      = prm.get_integer("Cells across thickness");
    }

    template <int dim>
    void
    Ephyra<dim>::create_planform(dealii::Triangulation<2> &planform) const
    {
      using namespace dealii;
      const unsigned int n   = n_arms;
      const double       R   = radius;
      const double       L   = arm_length;
      const double       hw  = 0.5 * arm_width;
      const double       tau = M_PI / n; // half the angle between two arms
      // The side line v = w/2 of an arm meets the circle at A = (x_A, w/2),
      // the side line of the next arm on the bisector at Q, distance d_Q
      // from the centre, u = u0 along either arm; E halves Q-A, G is 2/3 of
      // the way from Q to the rim on the bisector (about the centroid of the
      // triangle between two arms).
      const double       x_A = std::sqrt(R * R - hw * hw);
      const double       u0  = hw / std::tan(tau);
      const double       d_Q = hw / std::sin(tau);
      const double       u_E = 0.5 * (u0 + x_A);
      const double       r_G = d_Q + 2. / 3. * (R - d_Q);
      const unsigned int m   = cells_along_arm();

      std::vector<Point<2>> vertices;
      const auto            add = [&vertices](const Point<2> &p) {
        vertices.push_back(p);
        return static_cast<unsigned int>(vertices.size() - 1);
      };
      // (u, v) in the frame of arm k, and polar coordinates.
      const auto arm_point =
        [tau](const unsigned int k, const double u, const double v) {
          const double phi = 2 * tau * k;
          return Point<2>(u * std::cos(phi) - v * std::sin(phi),
                          u * std::sin(phi) + v * std::cos(phi));
        };
      const auto polar = [](const double r, const double angle) {
        return Point<2>(r * std::cos(angle), r * std::sin(angle));
      };

      // Per arm: the axis C, M, A0 = T[0], T[1..m] (tip at T[m]) and per
      // side s (0: v = -w/2, 1: v = +w/2) E[s], A[s] = S[s][0], S[s][1..m].
      // Per gap k (between arms k and k+1): Q, G, H (H on the rim).
      struct Arm
      {
        unsigned int                             C, M;
        std::array<unsigned int, 2>              E;
        std::vector<unsigned int>                T;
        std::array<std::vector<unsigned int>, 2> S;
      };
      struct Gap
      {
        unsigned int Q, G, H;
      };
      const unsigned int O = add(Point<2>());
      std::vector<Arm>   arms(n);
      std::vector<Gap>   gaps(n);
      for (unsigned int k = 0; k < n; ++k)
        {
          Arm &a = arms[k];
          a.C    = add(arm_point(k, u0, 0));
          a.M    = add(arm_point(k, u_E, 0));
          for (unsigned int j = 0; j <= m; ++j)
            a.T.push_back(add(arm_point(k, j == m ? R + L : R + j * L / m, 0)));
          for (unsigned int s = 0; s < 2; ++s)
            {
              const double v = s == 0 ? -hw : hw;
              a.E[s]         = add(arm_point(k, u_E, v));
              for (unsigned int j = 0; j <= m; ++j)
                a.S[s].push_back(add(arm_point(k,
                                               j == 0 ? x_A :
                                               j == m ? R + L :
                                                        R + j * L / m,
                                               v)));
            }
          const double bisector = (2 * k + 1) * tau;
          gaps[k].Q             = add(polar(d_Q, bisector));
          gaps[k].G             = add(polar(r_G, bisector));
          gaps[k].H             = add(polar(R, bisector));
        }

      // Cells given counterclockwise; deal.II numbers the vertices of a
      // quadrilateral lexicographically.
      std::vector<CellData<2>> cells;
      const auto               quad = [&](const std::vector<unsigned int> &p) {
        const auto cross = [&](const unsigned int a,
                               const unsigned int b,
                               const unsigned int c) {
          const Tensor<1, 2> x = vertices[b] - vertices[a];
          const Tensor<1, 2> y = vertices[c] - vertices[a];
          return x[0] * y[1] - x[1] * y[0];
        };
        for (unsigned int i = 0; i < 4; ++i)
          if (!(cross(p[i], p[(i + 1) % 4], p[(i + 3) % 4]) > 0))
            throw std::logic_error("Ephyra: non-convex coarse cell at (" +
                                   str(vertices[p[i]][0]) + ", " +
                                   str(vertices[p[i]][1]) + ")");
        CellData<2> cell;
        cell.vertices = {p[0], p[1], p[3], p[2]};
        cells.push_back(cell);
      };
      for (unsigned int k = 0; k < n; ++k)
        {
          const Arm &a    = arms[k];
          const Arm &next = arms[(k + 1) % n];
          const Gap &g    = gaps[k];
          const Gap &prev = gaps[(k + n - 1) % n];
          quad({O, a.C, g.Q, next.C});
          // The arm's two columns: kite to rim (2 cells), rim to tip (m).
          quad({a.C, a.M, a.E[1], g.Q});
          quad({a.M, a.T[0], a.S[1][0], a.E[1]});
          quad({a.M, a.C, prev.Q, a.E[0]});
          quad({a.T[0], a.M, a.E[0], a.S[0][0]});
          for (unsigned int j = 1; j <= m; ++j)
            {
              quad({a.T[j - 1], a.T[j], a.S[1][j], a.S[1][j - 1]});
              quad({a.T[j], a.T[j - 1], a.S[0][j - 1], a.S[0][j]});
            }
          // The triangle between arms k and k+1.
          quad({g.Q, a.E[1], g.G, next.E[0]});
          quad({a.E[1], a.S[1][0], g.H, g.G});
          quad({g.G, g.H, next.S[0][0], next.E[0]});
        }

      Triangulation<2> coarse;
      GridTools::consistently_order_cells(cells);
      coarse.create_triangulation(vertices, cells, SubCellData());

      // Lines with both ends on the circle are arcs of it (the rim between
      // the arms and the arms' junctions with the disk); the cells they
      // bound use transfinite interpolation. Boundary ids on the coarse
      // lines are inherited by their children and by the extruded faces.
      const auto on_circle = [R](const Point<2> &p) {
        return std::abs(p.norm() - R) < 1e-12 * R;
      };
      for (const auto &cell : coarse.active_cell_iterators())
        for (const auto &line : cell->face_iterators())
          {
            const bool arc =
              on_circle(line->vertex(0)) && on_circle(line->vertex(1));
            if (arc)
              {
                line->set_manifold_id(rim_manifold_id);
                cell->set_manifold_id(tfi_manifold_id);
              }
            if (line->at_boundary())
              {
                // Distance along the nearest arm's centre line.
                const Point<2> c     = line->center();
                const double   angle = std::atan2(c[1], c[0]);
                const double   phi =
                  2 * tau * std::round(angle / (2 * tau)); // nearest arm
                const double u = c[0] * std::cos(phi) + c[1] * std::sin(phi);
                line->set_boundary_id(arc                         ? 0 :
                                      u > R + L - 1e-12 * (R + L) ? 4 :
                                                                    1);
              }
          }
      coarse.set_manifold(rim_manifold_id, SphericalManifold<2>(Point<2>()));
      TransfiniteInterpolationManifold<2> tfi;
      tfi.initialize(coarse);
      coarse.set_manifold(tfi_manifold_id, tfi);
      coarse.refine_global(n_refinements);

      GridGenerator::flatten_triangulation(coarse, planform);
      planform.set_all_manifold_ids(numbers::flat_manifold_id);
    }

    template <int dim>
    void
    Ephyra<dim>::create_coarse_mesh(dealii::Triangulation<dim> &tria) const
    {
      if constexpr (dim == 3)
        {
          using namespace dealii;
          Triangulation<2> planform;
          create_planform(planform);
          const double     h = thickness;
          Triangulation<3> extruded;
          // Side faces keep the planform's boundary ids 0, 1, 4.
          GridGenerator::extrude_triangulation(planform,
                                               n_layers + 1,
                                               h,
                                               extruded);
          for (const auto &cell : extruded.active_cell_iterators())
            for (const auto &face : cell->face_iterators())
              if (face->at_boundary())
                {
                  const double z = face->center()[2];
                  if (std::abs(z) < 1e-10 * h)
                    face->set_boundary_id(2);
                  else if (std::abs(z - h) < 1e-10 * h)
                    face->set_boundary_id(3);
                }
          extruded.set_all_manifold_ids(numbers::flat_manifold_id);

          // (a, b, c) -> (a, c - h/2, -b): a proper rotation (keeps cell
          // orientation), planform in x-z, thickness along y.
          const Point<3> c = center;
          GridTools::transform(
            [c, h](const Point<3> &p) {
              return Point<3>(c[0] + p[0], c[1] + p[2] - 0.5 * h, c[2] - p[1]);
            },
            extruded);
          for (const auto &cell : extruded.active_cell_iterators())
            if (!(cell->measure() > 0))
              throw std::logic_error(
                "Ephyra: inverted cell near (" + str(cell->center()[0]) + ", " +
                str(cell->center()[1]) + ", " + str(cell->center()[2]) + ")");
          tria.copy_triangulation(extruded);
        }
      else
        {
          (void)tria;
          throw InputError(
            "Solid/Geometry",
            "the geometry 'ephyra' is 3D only; use 'box' in 2D.");
        }
    }

    template <int dim>
    unsigned int
    Ephyra<dim>::cells_along_arm() const
    {
      return n_arm_cells > 0 ?
               n_arm_cells :
               std::max<unsigned int>(1,
                                      std::lround(arm_length /
                                                  (0.5 * arm_width)));
    }

    template <int dim>
    std::size_t
    Ephyra<dim>::predicted_n_cells() const
    {
      // Per arm: the centre sector, the kite (4), two columns of m along the
      // arm and the triangle to the next arm (3); 4 per refinement.
      return dim == 3 ? (std::size_t(n_arms) * (8 + 2 * cells_along_arm())
                         << (2 * n_refinements)) *
                          n_layers :
                        0;
    }

    template <int dim>
    std::string
    Ephyra<dim>::resolution_parameters() const
    {
      return "'Number of arms', 'Cells along arm', 'Global refinements', "
             "'Cells across thickness'";
    }

    template <int dim>
    BodyCoordinates<dim>
    Ephyra<dim>::body_coordinates(const dealii::Point<dim> &X) const
    {
      BodyCoordinates<dim> b;
      if constexpr (dim == 3)
        {
          const dealii::Tensor<1, dim> d = X - center;
          const double                 r = std::hypot(d[0], d[2]);
          b.s                            = r;
          b.length                       = radius + arm_length;
          b.zeta                         = d[1] + 0.5 * thickness;
          b.thickness                    = thickness;
          // On the axis the radial direction is undefined: use e_x.
          if (r > 1e-12 * radius)
            {
              b.tangent[0] = d[0] / r;
              b.tangent[2] = d[2] / r;
            }
          else
            b.tangent[0] = 1;
          b.normal[1] = 1;
        }
      else
        {
          (void)X;
          throw InputError(
            "Solid/Geometry",
            "the geometry 'ephyra' is 3D only; use 'box' in 2D.");
        }
      return b;
    }

    template <int dim>
    std::string
    Ephyra<dim>::boundary_id_description() const
    {
      return "0: disk rim between the arms\n"
             "1: arm sides\n"
             "2: bottom face (y min)\n"
             "3: top face (y max)\n"
             "4: arm tips\n";
    }

    template class Ephyra<2>;
    template class Ephyra<3>;
  } // namespace Geometry
} // namespace fdas

FDAS_REGISTER_GEOMETRY(
  fdas::Geometry::Ephyra,
  "ephyra",
  "A baby jellyfish (ephyra, paper Fig. 15; 3D only): a disk of radius R "
  "in the x-z plane with n straight arms of width w reaching R + L from "
  "the axis, thickness h along y; boundary ids 0 = rim between the arms, "
  "1 = arm sides, 2 = bottom, 3 = top, 4 = arm tips.")

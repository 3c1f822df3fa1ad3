#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/tensor.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <fdas/core/parameter_lists.h>
#include <fdas/solid/geometry/bell.h>
#include <fdas/solid/geometry/extruded_disk.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace fdas
{
  namespace Geometry
  {
    namespace
    {
      const std::string bell_path = "Solid/Geometry/bell/";

      /// A number with 4 significant digits, for messages.
      std::string
      str(const double x)
      {
        std::ostringstream s;
        s << std::setprecision(4) << (std::abs(x) < 1e-12 ? 0. : x);
        return s.str();
      }

      /// sin(t)/t, accurate near 0.
      double
      sinc(const double t)
      {
        return std::abs(t) < 1e-4 ? 1. - t * t / 6. : std::sin(t) / t;
      }

      /// A dim-point from three coordinates (only called for dim = 3).
      template <int dim>
      dealii::Point<dim>
      make_point(const double x, const double y, const double z)
      {
        dealii::Point<dim> p;
        p[0] = x;
        p[1] = y;
        if constexpr (dim == 3)
          p[2] = z;
        else
          (void)z;
        return p;
      }
    } // namespace

    template <int dim>
    void
    Bell<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry("Center",
                        zero_list(dim),
                        list_of_doubles(dim),
                        "Centre of the ellipsoid (3 values); the apex of the "
                        "bell is at Center + (0, R2, 0).");
      prm.declare_entry("Semi-axis R1",
                        "0.5",
                        Patterns::Double(0),
                        "Semi-axis of the outer ellipsoid along x (> 0).");
      prm.declare_entry("Semi-axis R2",
                        "0.25",
                        Patterns::Double(0),
                        "Semi-axis of the outer ellipsoid along y, the bell's "
                        "axis (> 0).");
      prm.declare_entry("Semi-axis R3",
                        "0.5",
                        Patterns::Double(0),
                        "Semi-axis of the outer ellipsoid along z (> 0).");
      prm.declare_entry("Opening angle",
                        "90",
                        Patterns::Double(0, 179),
                        "Parametric polar angle theta of the rim in degrees, "
                        "measured from the apex, in the parametrization "
                        "(R1 sin(theta) cos(phi), R2 cos(theta), R3 sin(theta) "
                        "sin(phi)); 90 = half ellipsoid (the paper's bell). "
                        "The rim (theta = opening angle) has boundary id 0.");
      prm.declare_entry(
        "Thickness",
        "0.03",
        Patterns::Double(0),
        "Thickness h of the bell wall (> 0), measured along the "
        "inward normal of the outer surface. The outer surface "
        "(the ellipsoid) has boundary id 3, the inner "
        "(subumbrellar) surface id 2. Must stay below the local "
        "radius of curvature (checked).");
      prm.declare_entry(
        "Top thickening",
        "0",
        Patterns::Double(0),
        "Extra thickness epsilon at the apex (the paper uses "
        "0.1). Modelling choice (the paper gives no profile): "
        "t(s) = h + epsilon (1 - (s/s_t)^2)^2 for s < s_t, "
        "t = h beyond, s = meridional arc length from the apex, "
        "s_t = (Thickened fraction) * (arc length to the rim); "
        "flat at the apex, zero slope where it joins h.");
      prm.declare_entry("Thickened fraction",
                        "0.5",
                        Patterns::Double(0, 1),
                        "Fraction of the apex-to-rim arc length over which the "
                        "top thickening decays to zero (> 0).");
      prm.declare_entry(
        "Global refinements",
        "3",
        Patterns::Integer(0, 10),
        "Refinements of the 5-cell unit disk that is mapped onto "
        "the bell: 5 * 4^n cells per layer.");
      prm.declare_entry("Cells across thickness",
                        "2",
                        Patterns::Integer(1),
                        "Number of cell layers across the wall.");
    }

    template <int dim>
    void
    Bell<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      if (dim != 3)
        throw InputError("Solid/Geometry",
                         "the geometry 'bell' is a 3D shell of revolution; it "
                         "has no 2D version. Run in 3D, or use 'box' in 2D.");
      center = get_point<dim>(prm, "Center");
      R1     = prm.get_double("Semi-axis R1");
      R2     = prm.get_double("Semi-axis R2");
      R3     = prm.get_double("Semi-axis R3");
      for (const auto &[name, value] : {std::make_pair("Semi-axis R1", R1),
                                        std::make_pair("Semi-axis R2", R2),
                                        std::make_pair("Semi-axis R3", R3)})
        if (!(value > 0))
          throw InputError(bell_path + name, "must be positive.");
      const double angle = prm.get_double("Opening angle");
      if (!(angle > 0))
        throw InputError(bell_path + "Opening angle",
                         "must be in (0, 179] degrees.");
      opening_angle = angle * M_PI / 180.;
      thickness     = prm.get_double("Thickness");
      if (!(thickness > 0))
        throw InputError(bell_path + "Thickness", "must be positive.");
      top_thickening     = prm.get_double("Top thickening");
      thickened_fraction = prm.get_double("Thickened fraction");
      if (top_thickening > 0 && !(thickened_fraction > 0))
        throw InputError(bell_path + "Thickened fraction",
                         "must be > 0 when 'Top thickening' is positive.");
      n_refinements = prm.get_integer("Global refinements");
      n_layers      = prm.get_integer("Cells across thickness");
      // For a bell of revolution the rim is at the same arc length for all phi.
      axisymmetric_rim_length = -1;
      if (R1 == R3)
        axisymmetric_rim_length = arc_length(opening_angle, 0);
    }

    template <int dim>
    double
    Bell<dim>::arc_length(const double theta, const double phi) const
    {
      // |dS/dtheta| = sqrt(Rphi^2 cos^2 + R2^2 sin^2): smooth and positive,
      // so composite Gauss converges exponentially (about 1e-13 here).
      const double Rphi2 = R1 * R1 * std::cos(phi) * std::cos(phi) +
                           R3 * R3 * std::sin(phi) * std::sin(phi);
      static const dealii::QGauss<1> gauss(16);
      const unsigned int             n_panels = 8;
      const double                   dt       = theta / n_panels;
      double                         s        = 0;
      for (unsigned int k = 0; k < n_panels; ++k)
        for (unsigned int i = 0; i < gauss.size(); ++i)
          {
            const double t = (k + gauss.point(i)[0]) * dt;
            const double c = std::cos(t), sn = std::sin(t);
            s += gauss.weight(i) * dt *
                 std::sqrt(Rphi2 * c * c + R2 * R2 * sn * sn);
          }
      return s;
    }

    template <int dim>
    double
    Bell<dim>::rim_arc_length(const double phi) const
    {
      return axisymmetric_rim_length > 0 ? axisymmetric_rim_length :
                                           arc_length(opening_angle, phi);
    }

    template <int dim>
    double
    Bell<dim>::local_thickness(const double theta, const double phi) const
    {
      if (top_thickening == 0)
        return thickness;
      const double s_t = thickened_fraction * rim_arc_length(phi);
      const double s   = arc_length(theta, phi);
      if (s >= s_t)
        return thickness;
      const double r = 1. - (s / s_t) * (s / s_t);
      return thickness + top_thickening * r * r;
    }

    template <int dim>
    dealii::Point<dim>
    Bell<dim>::map_uvq(const double u, const double v, const double q) const
    {
      // theta (cos phi, sin phi) = (u, v): sin(theta) cos(phi) = sinc * u is
      // smooth at the apex, so Newton on (u, v, q) has no polar singularity.
      const double theta = std::hypot(u, v);
      const double sc    = sinc(theta);
      const double ct    = std::cos(theta);
      const double phi   = std::atan2(v, u);
      // Outward normal ~ grad of the ellipsoid function.
      double       n[3] = {sc * u / R1, ct / R2, sc * v / R3};
      const double norm = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      const double d    = (1. - q) * local_thickness(theta, phi) / norm;
      return make_point<dim>(center[0] + R1 * sc * u - d * n[0],
                             center[1] + R2 * ct - d * n[1],
                             (dim == 3 ? center[dim - 1] : 0.) + R3 * sc * v -
                               d * n[2]);
    }

    template <int dim>
    dealii::Point<dim>
    Bell<dim>::point(const double theta, const double phi, const double q) const
    {
      return map_uvq(theta * std::cos(phi), theta * std::sin(phi), q);
    }

    template <int dim>
    double
    Bell<dim>::max_curvature(const double u, const double v) const
    {
      if constexpr (dim == 3)
        {
          using namespace dealii;
          // Fundamental forms by central differences in (u, v), which is a
          // regular parametrization also at the apex.
          const double e = 1e-4;
          const auto   S = [&](const double a, const double b) {
            return map_uvq(a, b, 1.);
          };
          const Point<3>     S0 = S(u, v);
          const Tensor<1, 3> Su = (S(u + e, v) - S(u - e, v)) / (2 * e);
          const Tensor<1, 3> Sv = (S(u, v + e) - S(u, v - e)) / (2 * e);
          const Tensor<1, 3> Suu =
            (S(u + e, v) - 2 * S0 + S(u - e, v)) / (e * e);
          const Tensor<1, 3> Svv =
            (S(u, v + e) - 2 * S0 + S(u, v - e)) / (e * e);
          const Tensor<1, 3> Suv = (S(u + e, v + e) - S(u + e, v - e) -
                                    S(u - e, v + e) + S(u - e, v - e)) /
                                   (4 * e * e);
          Tensor<1, 3> n = cross_product_3d(Su, Sv);
          n /= n.norm();
          Tensor<2, 2> I, II;
          I[0][0] = Su * Su;
          I[0][1] = I[1][0] = Su * Sv;
          I[1][1]           = Sv * Sv;
          II[0][0]          = Suu * n;
          II[0][1] = II[1][0] = Suv * n;
          II[1][1]            = Svv * n;
          // Principal curvatures: eigenvalues of I^-1 II.
          const Tensor<2, 2> W  = invert(I) * II;
          const double       tr = trace(W) / 2;
          const double disc = std::sqrt(std::max(0., tr * tr - determinant(W)));
          return std::max(std::abs(tr + disc), std::abs(tr - disc));
        }
      else
        {
          (void)u;
          (void)v;
          return 0;
        }
    }

    template <int dim>
    void
    Bell<dim>::create_coarse_mesh(dealii::Triangulation<dim> &tria) const
    {
      if constexpr (dim == 3)
        {
          using namespace dealii;
          Triangulation<3> extruded;
          create_extruded_disk(1., n_refinements, n_layers, 1., extruded);

          // The inner surface folds where the thickness reaches the radius
          // of curvature (cells then overlap without being inverted).
          for (const auto &p : extruded.get_vertices())
            if (std::abs(p[2]) < 1e-10)
              {
                const double u = opening_angle * p[0],
                             v = -opening_angle * p[1];
                const double t =
                  local_thickness(std::hypot(u, v), std::atan2(v, u));
                const double kappa = max_curvature(u, v);
                if (!(t * kappa < 1))
                  throw InputError(
                    bell_path + "Thickness",
                    "the local wall thickness " + str(t) +
                      " reaches the radius of curvature " + str(1. / kappa) +
                      " of the ellipsoid at the outer-surface point (" +
                      str(map_uvq(u, v, 1.)[0]) + ", " +
                      str(map_uvq(u, v, 1.)[1]) + ", " +
                      str(map_uvq(u, v, 1.)[2]) + ")" +
                      ", so the inner surface would fold over itself; reduce "
                      "'Thickness' or 'Top thickening', or make the bell less "
                      "curved there.");
              }

          // The disk point (a, b) lies at (a, -b) in the x-z plane: with
          // q = c along +y this keeps the cells positively oriented (as in
          // 'disk').
          const double scale = opening_angle;
          GridTools::transform(
            [this, scale](const Point<3> &p) {
              return map_uvq(scale * p[0], -scale * p[1], p[2]);
            },
            extruded);

          for (const auto &cell : extruded.active_cell_iterators())
            if (!(cell->measure() > 0))
              throw InputError(bell_path + "Thickness",
                               "inverted cell (the inner surface folds over "
                               "itself) near (" +
                                 str(cell->center()[0]) + ", " +
                                 str(cell->center()[1]) + ", " +
                                 str(cell->center()[2]) +
                                 "); reduce 'Thickness' or 'Top thickening'.");
          tria.copy_triangulation(extruded);
        }
      else
        {
          (void)tria;
          throw InputError("Solid/Geometry", "the geometry 'bell' is 3D only.");
        }
    }

    template <int dim>
    std::size_t
    Bell<dim>::predicted_n_cells() const
    {
      // The extruded disk of 'disk': 5 cells, 4 per refinement.
      return dim == 3 ? (std::size_t(5) << (2 * n_refinements)) * n_layers : 0;
    }

    template <int dim>
    std::string
    Bell<dim>::resolution_parameters() const
    {
      return "'Global refinements', 'Cells across thickness'";
    }

    template <int dim>
    BodyCoordinates<dim>
    Bell<dim>::body_coordinates(const dealii::Point<dim> &X) const
    {
      BodyCoordinates<dim> b;
      if constexpr (dim == 3)
        {
          using namespace dealii;
          // Initial guess: the exact inverse for points on the outer surface.
          const double xi[3]  = {(X[0] - center[0]) / R1,
                                 (X[1] - center[1]) / R2,
                                 (X[2] - center[2]) / R3};
          const double theta0 = std::atan2(std::hypot(xi[0], xi[2]), xi[1]);
          const double phi0   = std::atan2(xi[2], xi[0]);
          Tensor<1, 3> w;
          w[0] = theta0 * std::cos(phi0);
          w[1] = theta0 * std::sin(phi0);
          w[2] = 0.5;

          const auto residual = [&](const Tensor<1, 3> &w) {
            return map_uvq(w[0], w[1], w[2]) - X;
          };
          const double scale     = std::max({R1, R2, R3});
          Tensor<1, 3> F         = residual(w);
          bool         converged = false;
          for (unsigned int it = 0; it < 50 && !converged; ++it)
            {
              if (F.norm() < 1e-13 * scale)
                {
                  converged = true;
                  break;
                }
              // Forward differences: the map is smooth in (u, v, q); the
              // Jacobian's O(eps) error only slows convergence to a rate
              // of about eps per iteration, it does not affect the result.
              Tensor<2, 3> J;
              const double eps = 1e-7;
              for (unsigned int j = 0; j < 3; ++j)
                {
                  Tensor<1, 3> wp = w;
                  wp[j] += eps;
                  const Tensor<1, 3> dF = (residual(wp) - F) / eps;
                  for (unsigned int i = 0; i < 3; ++i)
                    J[i][j] = dF[i];
                }
              const Tensor<1, 3> dw = -(invert(J) * F);
              // Backtracking keeps the iteration from overshooting.
              double step = 1;
              for (unsigned int k = 0; k < 30; ++k, step *= 0.5)
                {
                  const Tensor<1, 3> Fn = residual(w + step * dw);
                  if (Fn.norm() < F.norm() || k == 29)
                    {
                      w += step * dw;
                      F = Fn;
                      break;
                    }
                }
              if ((step * dw).norm() < 1e-15)
                converged = F.norm() < 1e-10 * scale;
            }
          if (!converged)
            {
              std::ostringstream m;
              m << "Bell::body_coordinates: cannot locate the point " << X
                << " on the bell (residual " << F.norm() << ").";
              throw std::runtime_error(m.str());
            }

          const double theta = std::hypot(w[0], w[1]);
          const double phi   = std::atan2(w[1], w[0]);
          const double t     = local_thickness(theta, phi);
          b.s                = arc_length(theta, phi);
          b.length           = rim_arc_length(phi);
          b.zeta             = w[2] * t;
          b.thickness        = t;

          const double   sc = sinc(theta), ct = std::cos(theta);
          Tensor<1, dim> n;
          n[0]     = sc * w[0] / R1;
          n[1]     = ct / R2;
          n[2]     = sc * w[1] / R3;
          b.normal = n / n.norm();
          if (theta > 1e-12)
            {
              Tensor<1, dim> tg;
              tg[0]     = R1 * ct * std::cos(phi);
              tg[1]     = -R2 * std::sin(theta);
              tg[2]     = R3 * ct * std::sin(phi);
              b.tangent = tg / tg.norm();
            }
          else
            b.tangent[0] = 1; // at the apex, any meridian: e_x as for 'disk'
        }
      else
        {
          (void)X;
          throw InputError("Solid/Geometry", "the geometry 'bell' is 3D only.");
        }
      return b;
    }

    template <int dim>
    std::string
    Bell<dim>::boundary_id_description() const
    {
      return "0: rim\n"
             "2: inner (subumbrellar) surface\n"
             "3: outer (exterior) surface\n";
    }

    template class Bell<2>;
    template class Bell<3>;
  } // namespace Geometry
} // namespace fdas

FDAS_REGISTER_GEOMETRY(fdas::Geometry::Bell,
                       "bell",
                       "A jellyfish bell (3D only): a cap of the ellipsoid "
                       "(x/R1)^2+(y/R2)^2+(z/R3)^2=1 with apex at +y, optional "
                       "top thickening; boundary ids 0 = rim, 2 = inner, "
                       "3 = outer surface.")

// Direction fields: fixed (vector, 2D/3D angle: 45 degrees in 3D gives
// (1,0,1)/sqrt2), radial and azimuthal about the y axis and a tilted axis
// (unit, mutually orthogonal, perpendicular to the axis), projection onto the
// tangent plane of a sphere (radial = meridional tangent), the rim of a half
// sphere and the axis itself, 2D variants, expression directions, InputErrors.
#include <fdas/actuation/direction_field.h>

#include <tuple>

#include "plugin_test_tools.h"
#include "tests.h"

using namespace dealii;
using fdas::Actuation::DirectionField;
using fdas::Geometry::BodyCoordinates;

namespace
{
  template <int dim>
  bool
  close(const Tensor<1, dim> &a,
        const Tensor<1, dim> &b,
        const double          tol = 1e-12)
  {
    return (a - b).norm() < tol;
  }

  template <int dim>
  void
  expect(const DirectionField<dim>  &f,
         const Point<dim>           &X,
         const BodyCoordinates<dim> &body,
         const Tensor<1, dim>       &expected,
         const std::string          &what)
  {
    const Tensor<1, dim> a = f.direction(X, body);
    deallog << what << ": " << fmt(a) << std::endl;
    check(close(a, expected), what, "expected " + fmt(expected));
  }

  BodyCoordinates<3>
  sphere_body(const double theta, const double phi)
  {
    BodyCoordinates<3> b;
    b.normal  = Tensor<1, 3>({std::sin(theta) * std::cos(phi),
                              std::cos(theta),
                              std::sin(theta) * std::sin(phi)});
    b.tangent = Tensor<1, 3>({std::cos(theta) * std::cos(phi),
                              -std::sin(theta),
                              std::cos(theta) * std::sin(phi)});
    return b;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  const BodyCoordinates<3>         no_frame; // zero tangent and normal
  BodyCoordinates<3>               plate;    // flat plate or disk: normal e_y
  plate.tangent[0] = 1;
  plate.normal[1]  = 1;
  const Point<3> X(0.3, 0.7, 0.4);

  {
    deallog << "fixed" << std::endl;
    const auto diag =
      make_plugin<DirectionField<3>>("fixed",
                                     "set Specify by = angle\nset Angle = 45");
    expect(*diag,
           X,
           plate,
           Tensor<1, 3>({M_SQRT1_2, 0, M_SQRT1_2}),
           "3D angle 45: diagonal (1,0,1)/sqrt2");
    const auto horiz =
      make_plugin<DirectionField<3>>("fixed", "set Specify by = angle");
    expect(*horiz, X, plate, Tensor<1, 3>({1, 0, 0}), "3D angle 0: horizontal");
    const auto a2 =
      make_plugin<DirectionField<2>>("fixed",
                                     "set Specify by = angle\nset Angle = 30");
    expect(*a2,
           Point<2>(1, 2),
           BodyCoordinates<2>(),
           Tensor<1, 2>({std::sqrt(3.) / 2, 0.5}),
           "2D angle 30 from e_x");
    const auto v =
      make_plugin<DirectionField<3>>("fixed", "set Direction = 3, 0, 4");
    expect(
      *v, X, plate, Tensor<1, 3>({0.6, 0, 0.8}), "vector (3,0,4) normalized");
  }

  {
    deallog << "radial and azimuthal about the y axis" << std::endl;
    const auto radial    = make_plugin<DirectionField<3>>("radial", "");
    const auto azimuthal = make_plugin<DirectionField<3>>("azimuthal", "");
    expect(*radial, X, plate, Tensor<1, 3>({0.6, 0, 0.8}), "radial on a plate");
    expect(*radial,
           X,
           no_frame,
           Tensor<1, 3>({0.6, 0, 0.8}),
           "radial without body frame");
    expect(*azimuthal,
           X,
           plate,
           Tensor<1, 3>({0.8, 0, -0.6}),
           "azimuthal = e_y x radial");
    // Unit length, orthogonality to each other and to the axis, many points.
    bool ok = true;
    for (unsigned int i = 0; i < 50; ++i)
      {
        const Point<3> Y(std::cos(1.3 * i) * (0.1 + 0.01 * i),
                         0.02 * i,
                         std::sin(0.7 * i + 1) * 0.4);
        const auto     r = radial->direction(Y, plate);
        const auto     a = azimuthal->direction(Y, plate);
        ok &= std::abs(r.norm() - 1) < 1e-14 &&
              std::abs(a.norm() - 1) < 1e-14 && std::abs(r * a) < 1e-14 &&
              std::abs(r[1]) < 1e-14 && std::abs(a[1]) < 1e-14;
      }
    check(ok, "unit, radial . azimuthal = 0, both perpendicular to the axis");

    // On a sphere about the axis, with the surface normal: radial becomes the
    // meridional tangent, azimuthal stays horizontal and tangent.
    const double   theta = M_PI / 3, phi = M_PI / 6, R = 0.5;
    const auto     body = sphere_body(theta, phi);
    const Point<3> S(R * std::sin(theta) * std::cos(phi),
                     R * std::cos(theta),
                     R * std::sin(theta) * std::sin(phi));
    expect(*radial,
           S,
           body,
           body.tangent,
           "radial projected onto a sphere = meridional tangent");
    expect(*azimuthal,
           S,
           body,
           Tensor<1, 3>({std::sin(phi), 0, -std::cos(phi)}),
           "azimuthal on a sphere = parallel circle direction");
    // Rim of a half sphere: the radius is normal to the surface.
    const auto     rim = sphere_body(M_PI / 2, phi);
    const Point<3> Srim(R * std::cos(phi), 0, R * std::sin(phi));
    expect(*radial,
           Srim,
           rim,
           Tensor<1, 3>({0, -1, 0}),
           "radial at the rim of a half sphere = meridional tangent");
    expect(*azimuthal,
           Srim,
           rim,
           Tensor<1, 3>({std::sin(phi), 0, -std::cos(phi)}),
           "azimuthal at the rim of a half sphere");
    // On the axis: undefined, some unit vector perpendicular to the axis.
    const Point<3> apex(0, 0.3, 0);
    const auto     ra = radial->direction(apex, plate);
    const auto     aa = azimuthal->direction(apex, plate);
    deallog << "on the axis: radial " << fmt(ra) << " azimuthal " << fmt(aa)
            << std::endl;
    check(std::abs(ra.norm() - 1) < 1e-14 && std::abs(ra[1]) < 1e-14 &&
            std::abs(aa.norm() - 1) < 1e-14 && std::abs(aa[1]) < 1e-14,
          "on the axis: unit vectors perpendicular to the axis");
  }

  {
    deallog << "tilted axis through (1,0,0) along (1,1,0)" << std::endl;
    const std::string axis =
      "set Axis point = 1, 0, 0\nset Axis direction = 1, 1, 0";
    const auto radial    = make_plugin<DirectionField<3>>("radial", axis);
    const auto azimuthal = make_plugin<DirectionField<3>>("azimuthal", axis);
    const Point<3> Y     = Point<3>(1, 0, 0) + Tensor<1, 3>({0, 0, 2}) +
                       3 * Tensor<1, 3>({M_SQRT1_2, M_SQRT1_2, 0});
    expect(*radial, Y, no_frame, Tensor<1, 3>({0, 0, 1}), "radial");
    expect(*azimuthal,
           Y,
           no_frame,
           Tensor<1, 3>({M_SQRT1_2, -M_SQRT1_2, 0}),
           "azimuthal = axis x radial");
  }

  {
    deallog << "2D about the point (1, 1)" << std::endl;
    const std::string c =
      "set Axis point = 1, 1\nset Project onto body surface = false";
    BodyCoordinates<2> beam;
    beam.tangent[0] = 1;
    beam.normal[1]  = 1;
    const auto r    = make_plugin<DirectionField<2>>("radial", c);
    const auto a    = make_plugin<DirectionField<2>>("azimuthal", c);
    const auto rp =
      make_plugin<DirectionField<2>>("radial", "set Axis point = 1, 1");
    expect(*r, Point<2>(4, 5), beam, Tensor<1, 2>({0.6, 0.8}), "2D radial");
    expect(*a,
           Point<2>(4, 5),
           beam,
           Tensor<1, 2>({-0.8, 0.6}),
           "2D azimuthal = radial rotated by 90 degrees");
    expect(*rp,
           Point<2>(4, 5),
           beam,
           Tensor<1, 2>({1, 0}),
           "2D radial projected onto the beam's tangent");
  }

  {
    deallog << "expression" << std::endl;
    const auto e1 =
      make_plugin<DirectionField<3>>("expression",
                                     "set Function expression = x; y; 0");
    expect(*e1,
           Point<3>(3, 4, 7),
           no_frame,
           Tensor<1, 3>({0.6, 0.8, 0}),
           "(x, y, 0) normalized");
    const auto e2 = make_plugin<DirectionField<3>>(
      "expression",
      "set Function expression = a*x; 0; cos(pi*z)\nset Function constants = a=2");
    expect(*e2,
           Point<3>(1, 0, 0),
           no_frame,
           Tensor<1, 3>({2 / std::sqrt(5.), 0, 1 / std::sqrt(5.)}),
           "constants and pi");
    const std::string m = expect_exception<std::runtime_error>(
      [&] { e1->direction(Point<3>(0, 0, 5), no_frame); });
    deallog << m << std::endl;
    check(m.find("0 0 5") != std::string::npos,
          "zero vector: runtime error naming the point");
  }

  {
    deallog << "input errors" << std::endl;
    const std::vector<std::pair<std::string, std::string>> bad = {
      {"fixed", "set Direction = 0, 0, 0"},
      {"radial", "set Axis direction = 0, 0, 0"},
      {"expression", "set Function expression = 1; 0"},
      {"expression", "set Function expression = x +* y; 0; 0"},
      {"expression", "set Function constants = a:2"}};
    for (const auto &[name, setting] : bad)
      {
        const std::string m = expect_exception<fdas::InputError>(
          [&] { make_plugin<DirectionField<3>>(name, setting); });
        deallog << name << ": " << m.substr(0, m.find(':', m.find("':") + 2))
                << std::endl;
        check(m.find("Solid/Actuation/Direction fields/" + name + "/") !=
                std::string::npos,
              name + " " + setting);
      }
    // Points and vectors hold exactly dim numbers (their pattern): a wrong
    // count is refused while the file is read, naming the entry.
    for (const auto &[name, entry, setting] :
         {std::make_tuple("fixed", "Direction", "set Direction = 1, 0"),
          std::make_tuple("azimuthal", "Axis point", "set Axis point = 0, 0")})
      {
        const std::string m = one_line(expect_exception<ExceptionBase>(
          [&] { make_plugin<DirectionField<3>>(name, setting); }));
        check(m.find(std::string("entry named ") + entry) !=
                  std::string::npos &&
                m.find("of length 3...3") != std::string::npos,
              std::string(name) + " " + setting +
                ": refused by the pattern (3 numbers)",
              m);
      }
  }
  return n_failed_checks() != 0;
}

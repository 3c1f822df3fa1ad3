// The 'alternating surfaces' stretch (paper Eqs. 18, 19) on the paper's 2D
// beam (L = 1, h = 0.03): passive head and tail, the switch from top to
// bottom at T/2, the decay exp(-distance/d0) with d0 = h/3, constant and
// sinusoidal profiles (a contraction in both half periods), one-surface
// modes, the switch-on time, and InputErrors.
#include <fdas/actuation/stretch_field.h>

#include "plugin_test_tools.h"
#include "tests.h"

using namespace dealii;
using fdas::Actuation::StretchField;

namespace
{
  const double h = 0.03;

  fdas::Geometry::BodyCoordinates<2>
  at(const double s, const double zeta)
  {
    fdas::Geometry::BodyCoordinates<2> b;
    b.s          = s;
    b.length     = 1;
    b.zeta       = zeta;
    b.thickness  = h;
    b.tangent[0] = 1;
    b.normal[1]  = 1;
    return b;
  }

  // Compares lambda(s, zeta, t) with the expected closed form.
  void
  expect(const StretchField<2> &f,
         const double           s,
         const double           zeta,
         const double           t,
         const double           expected,
         const std::string     &what)
  {
    const double value = f.stretch(Point<2>(s, zeta), at(s, zeta), t);
    deallog << what << ": s " << fmt(s) << " zeta/h " << fmt(zeta / h) << " t "
            << fmt(t) << " lambda " << fmt(value) << std::endl;
    check(std::abs(value - expected) < 1e-14,
          what,
          "expected " + fmt(expected, 12));
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  const std::string common = "set Amplitude = 0.2\nset Period = 2\n"
                             "set Passive head fraction = 0.1\n"
                             "set Active length = 0.4\n";
  const double      e3     = std::exp(-3.); // distance h with d0 = h/3

  {
    deallog << "constant, alternating (Eq. 18)" << std::endl;
    const auto f =
      make_plugin<StretchField<2>>("alternating surfaces",
                                   common + "set Profile = constant");
    expect(*f, 0.05, h, 0.5, 1, "passive head");
    expect(*f, 0.6, h, 0.5, 1, "passive tail beyond 0.1 + delta");
    expect(*f, 0.3, h, 0.5, 0.8, "top surface, first half");
    expect(*f, 0.3, 0, 0.5, 1 - 0.2 * e3, "bottom surface, first half");
    expect(
      *f, 0.3, h / 2, 0.5, 1 - 0.2 * std::exp(-1.5), "mid-plane, first half");
    expect(*f, 0.3, 0, 1.5, 0.8, "bottom surface, second half");
    expect(*f, 0.3, h, 1.5, 1 - 0.2 * e3, "top surface, second half");
    expect(*f, 0.3, h, 0.999999, 0.8, "top just before T/2");
    expect(*f, 0.3, 0, 1.0, 0.8, "bottom from T/2 on");
    expect(*f, 0.3, h, 4.5, 0.8, "periodic: t = 2T + 0.5");
    expect(*f, 0.1, h, 0.5, 0.8, "segment start s = 0.1 is active");
    expect(*f, 0.5, 0, 1.5, 0.8, "segment end s = 0.5 is active");
  }

  {
    deallog << "sinusoidal, alternating (Eq. 19, contraction reading)"
            << std::endl;
    const auto f =
      make_plugin<StretchField<2>>("alternating surfaces",
                                   common + "set Profile = sinusoidal");
    expect(*f, 0.3, h, 0.5, 0.8, "top at T/4");
    expect(*f, 0.3, h, 0.25, 1 - 0.2 * std::sqrt(0.5), "top at T/8");
    expect(*f, 0.3, 0, 1.5, 0.8, "bottom at 3T/4 (contracts, no expansion)");
    expect(*f, 0.3, 0, 1.75, 1 - 0.2 * std::sqrt(0.5), "bottom at 7T/8");
    expect(*f, 0.3, h, 0, 1, "relaxed at t = 0");
    expect(*f, 0.3, 0, 1, 1, "relaxed at t = T/2");
    bool contracting = true;
    for (double t = 0; t < 4; t += 0.01)
      for (const double zeta : {0., h / 2, h})
        {
          const double l = f->stretch(Point<2>(0.3, zeta), at(0.3, zeta), t);
          contracting &= l <= 1 && l >= 0.8;
        }
    check(contracting, "0.8 <= lambda <= 1 at all times (never expands)");
  }

  {
    deallog << "single surfaces" << std::endl;
    const auto top = make_plugin<StretchField<2>>(
      "alternating surfaces",
      common + "set Profile = constant\nset Surfaces = top");
    expect(*top, 0.3, h, 1.5, 0.8, "top always: contracted in the second half");
    expect(*top, 0.3, 0, 0.5, 1 - 0.2 * e3, "top always: bottom decayed");
    const auto bottom = make_plugin<StretchField<2>>(
      "alternating surfaces",
      common + "set Profile = constant\nset Surfaces = bottom\n"
               "set Single surface timing = first half period");
    expect(*bottom, 0.3, 0, 0.5, 0.8, "bottom, first half only: power stroke");
    expect(*bottom, 0.3, 0, 1.5, 1, "bottom, first half only: recovery stroke");
    const auto sin_top = make_plugin<StretchField<2>>(
      "alternating surfaces",
      common + "set Profile = sinusoidal\nset Surfaces = top");
    expect(
      *sin_top, 0.3, h, 1.5, 0.8, "top sinusoidal: |sin| in the second half");
  }

  {
    deallog << "switch-on time and decay length" << std::endl;
    const auto f = make_plugin<StretchField<2>>(
      "alternating surfaces",
      common + "set Profile = constant\nset Switch-on time = 1\n"
               "set Decay length = 0.02");
    expect(*f, 0.3, h, 0.5, 1, "before switch-on");
    expect(*f, 0.3, h, 1.5, 0.8, "top in the first half after switch-on");
    expect(*f,
           0.3,
           h,
           2.5,
           1 - 0.2 * std::exp(-h / 0.02),
           "bottom phase after switch-on, d0 = 0.02");
  }

  {
    deallog << "input errors" << std::endl;
    for (const std::string bad :
         {"set Amplitude = 1", "set Period = 0", "set Decay length = 0"})
      {
        const std::string m = expect_exception<fdas::InputError>(
          [&] { make_plugin<StretchField<2>>("alternating surfaces", bad); });
        deallog << m << std::endl;
        check(m.find("Solid/Actuation/Stretch fields/alternating surfaces/") !=
                std::string::npos,
              bad);
      }
  }
  return n_failed_checks() != 0;
}

// 'expression' and 'none' stretch fields: values at points and times with
// constants (2D and 3D), thread-safe time handling (results independent of
// call order), runtime errors for lambda <= 0, InputErrors for bad syntax.
#include <fdas/actuation/stretch_field.h>

#include <thread>

#include "plugin_test_tools.h"
#include "tests.h"

using namespace dealii;
using fdas::Actuation::StretchField;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize         mpi(argc, argv, 1);
  InitLog                                  log;
  const fdas::Geometry::BodyCoordinates<2> b2;
  const fdas::Geometry::BodyCoordinates<3> b3;

  const auto f = make_plugin<StretchField<2>>(
    "expression",
    "set Function expression = 1 - a*sin(2*pi*t/T)*x\n"
    "set Function constants = a=0.1, T=2");
  const double v1 = f->stretch(Point<2>(0.5, 0.3), b2, 0.5);
  const double v2 = f->stretch(Point<2>(0.5, 0.3), b2, 0.25);
  const double v3 = f->stretch(Point<2>(0.5, 0.3), b2, 0.5);
  deallog << "2D: lambda(0.5, 0.3; t = 0.5) " << fmt(v1) << ", t = 0.25 "
          << fmt(v2) << std::endl;
  check(std::abs(v1 - 0.95) < 1e-15, "1 - a sin(2 pi t/T) x at t = T/4");
  check(std::abs(v2 - (1 - 0.05 * std::sqrt(0.5))) < 1e-15, "at t = T/8");
  check(v1 == v3, "time is set on every call");
  // Two threads evaluating at different times must not see each other's t.
  bool       threads_ok = true;
  const auto worker     = [&](const double t, const double expected, bool &ok) {
    ok = true;
    for (unsigned int i = 0; i < 20000; ++i)
      ok &= std::abs(f->stretch(Point<2>(0.5, 0.3), b2, t) - expected) < 1e-15;
  };
  bool        ok1 = false, ok2 = false;
  std::thread t1(worker, 0.5, v1, std::ref(ok1));
  std::thread t2(worker, 0.25, v2, std::ref(ok2));
  t1.join();
  t2.join();
  threads_ok = ok1 && ok2;
  check(threads_ok, "concurrent evaluation at different times");

  const auto g = make_plugin<StretchField<3>>(
    "expression",
    "set Function expression = 1 - 0.2*exp(-(0.03-y)/0.01)*(z>0.1)");
  const double w1 = g->stretch(Point<3>(0.3, 0.03, 0.2), b3, 0);
  const double w2 = g->stretch(Point<3>(0.3, 0.03, 0.05), b3, 0);
  deallog << "3D: " << fmt(w1) << " " << fmt(w2) << std::endl;
  check(std::abs(w1 - 0.8) < 1e-15 && w2 == 1, "3D expression in x, y, z");

  const auto none3 = make_plugin<StretchField<3>>("none", "");
  const auto none2 = make_plugin<StretchField<2>>("none", "");
  check(none3->stretch(Point<3>(1, 2, 3), b3, 7.5) == 1 &&
          none2->stretch(Point<2>(1, 2), b2, 0) == 1,
        "none: lambda = 1");

  const auto bad =
    make_plugin<StretchField<2>>("expression",
                                 "set Function expression = 1 - t");
  const std::string m = expect_exception<std::runtime_error>(
    [&] { bad->stretch(Point<2>(0.25, 0.5), b2, 2); });
  deallog << m << std::endl;
  check(m.find("0.25 0.5") != std::string::npos &&
          m.find("time 2") != std::string::npos,
        "lambda <= 0: runtime error naming point and time");

  for (const std::string s : {"set Function expression = 1 - (t",
                              "set Function expression = 1 - b*t",
                              "set Function constants = a=x"})
    {
      const std::string e = expect_exception<fdas::InputError>(
        [&] { make_plugin<StretchField<2>>("expression", s); });
      deallog << e.substr(0, e.find("':") + 2) << std::endl;
      check(e.find("Solid/Actuation/Stretch fields/expression/") !=
              std::string::npos,
            s);
    }
  return n_failed_checks() != 0;
}

// Bad input stops before any work with an error that names the parameter and
// the fix; a too large time step stops the first step with a NumericalError
// naming step, time, CFL and the remedy. Each message is logged.
#include <fdas/core/input_error.h>
#include <fdas/coupling/delta_kernel.h>
#include <fdas/coupling/kernel_interpolation.h>

#include "../tests/fluid_common.h"
#include "../tests/tests.h"

using namespace dealii;

namespace
{
  const std::string tg_start =
    "subsection Fluid\n set FFTW planning = estimate\n";

  /// Expects f() to throw an Error and logs its message as @p shown makes it.
  template <class Error>
  void
  expect(const std::string                                     &what,
         const std::function<void()>                           &f,
         const std::function<std::string(const std::string &)> &shown = {})
  {
    try
      {
        f();
        check(false, what + " throws", "no exception");
      }
    catch (const Error &e)
      {
        const std::string message = shown ? shown(e.what()) : e.what();
        deallog << what << ":" << std::endl << "  " << message << std::endl;
        check(true, what + " throws the expected error type");
      }
    catch (const std::exception &e)
      {
        check(false, what + " throws the expected error type", e.what());
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;

  expect<fdas::InputError>("box side not a multiple of h", [] {
    make_solver<2>(
      tg_start +
      " subsection Grid\n  set Box size = 1, 0.3\n  set Cells along x = 8\n end\nend\n");
  });
  expect<fdas::InputError>("periodic face paired with a wall", [] {
    make_solver<2>(
      tg_start + " subsection Boundary y+\n  set Type = velocity\n end\nend\n");
  });
  expect<fdas::InputError>("closed box with net inflow", [] {
    std::string t = tg_start;
    for (const std::string f : {"x-", "x+", "y-", "y+"})
      t += " subsection Boundary " + f +
           "\n  set Type = velocity\n  set Velocity = " +
           (f == "x-" ? "1; 0" : "0; 0") + "\n end\n";
    make_solver<2>(t + "end\n");
  });
  expect<fdas::InputError>("target CFL above the stability bound", [] {
    make_solver<2>(tg_start +
                   " set CFL number = 0.9\n set Maximum CFL = 0.6\nend\n");
  });
  expect<fdas::InputError>("unparsable boundary expression", [] {
    make_solver<2>(
      tg_start +
      " subsection Boundary y-\n  set Type = velocity\n  set Velocity = sin(; 0\n end\n"
      " subsection Boundary y+\n  set Type = velocity\n end\nend\n");
  });
  expect<fdas::InputError>(
    "unknown delta kernel",
    [] {
      fdas::Coupling::KernelInterpolation<2> k;
      k.select_kernel("Peskin 6-point");
    },
    // The valid names are the registry's, whatever kernels it holds.
    [](const std::string &message) {
      return replace_registered_names(
        "unknown delta kernel",
        message,
        "valid names are: ",
        fdas::PluginRegistry<fdas::Coupling::DeltaKernel<2>>::pattern_string(),
        "",
        "registered delta kernels");
    });
  expect<fdas::NumericalError>("time step above the stability bound", [] {
    auto s = make_solver<2>(
      tg_start +
      " set Time step = 0.5\n subsection Grid\n  set Box size = 6.25, 6.25\n"
      "  set Cells along x = 32\n end\nend\n");
    LambdaFunction<2> u0([](const Point<2> &x, unsigned int c, double) {
      return c == 0 ? -std::cos(x[0]) * std::sin(x[1]) :
                      std::sin(x[0]) * std::cos(x[1]);
    });
    s->set_initial_velocity(u0);
    s->step();
  });
  expect<fdas::NumericalError>("NaN in the velocity", [] {
    auto s = make_solver<2>(
      tg_start + " subsection Grid\n  set Cells along x = 8\n end\nend\n");
    s->velocity(1)[s->lattice(1).index({{3, 4}})] = std::nan("");
    s->step();
  });
  return n_failed_checks() != 0;
}

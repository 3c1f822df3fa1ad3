// User mistakes in coupled scenes stop before any work (exit code 1, one line
// naming the parameter, no output): an elastic solid outside the fluid box,
// closer to a wall than the kernel support, with cells more than twice the
// grid spacing (fluid passes between its markers; the message names both
// spacings) or as long as the kernel's support (the linear hat at 2 h leaves
// the grid points midway between markers unseen), with markers that crowd
// their weights onto the kernel (marker density 2 or more: the direct forcing
// over-corrects), a clamp region that holds no vertex, a time integrator other
// than the coupled scheme's, a rigid body with the elastic body's name; a
// second solid's mistakes name its subsection 'Solid 2'. A body
// that leaves the grid during the run is a numerical failure (exit code 2)
// naming the body, the step and the time.
#include <deal.II/base/mpi.h>

#include <fdas/core/command_line.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/resource.h>

#include "input_error_checks.h"
#include "tests.h"

namespace
{
  std::string
  scene(const std::string &center,
        const unsigned int refinements = 2,
        const std::string &extra       = "")
  {
    return R"(
set Dimension    = 2
set End time     = 0.02
set Time step    = 0.005
set Enable solid = true
set Enable fluid = true
subsection Output
  set Directory = coupled-bad-input-output
  set Verbosity = quiet
end
subsection Fluid
  set FFTW planning = estimate
  set CFL number    = 0.4
  subsection Grid
    set Box size      = 4, 2
    set Cells along x = 32
  end
  subsection Boundary y-
    set Type = velocity
  end
  subsection Boundary y+
    set Type = velocity
  end
end
subsection Solid
  subsection Geometry
    set Model name = ball
    subsection ball
      set Center             = )" +
           center + R"(
      set Radius             = 0.4
      set Global refinements = )" +
           std::to_string(refinements) + R"(
    end
  end
end
subsection Postprocess
  set List of postprocessors = solid statistics
end
)" + extra;
  }

  void
  expect_input_error(
    const std::string                                     &name,
    const std::string                                     &prm_text,
    const std::string                                     &must_contain,
    const std::function<std::string(const std::string &)> &shown = {})
  {
    ::expect_input_error(name,
                         prm_text,
                         must_contain,
                         "coupled-bad-input-output",
                         "coupled_bad_input_case.prm",
                         shown);
  }

  /// Runs @p prm_text; prints the exit code and the message.
  int
  run(const std::string &name,
      const std::string &prm_text,
      std::string       &message)
  {
    std::filesystem::remove_all("coupled-bad-input-output");
    std::ofstream("coupled_bad_input_case.prm") << prm_text;
    std::ostringstream out, err;
    const int          code =
      fdas::run_command_line({"coupled_bad_input_case.prm"}, out, err);
    message = err.str();
    dealii::deallog << name << ": exit " << code << ": "
                    << (message.empty() ? "no message\n" : message);
    std::filesystem::remove_all("coupled-bad-input-output");
    return code;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log;
  // The cases of meshes too large for the machine must stop before they
  // allocate; should the check regress, an allocation fails here at 8 GB
  // instead of the machine running out of memory. (Not under
  // AddressSanitizer, whose shadow memory alone exceeds any such limit.)
#ifndef __SANITIZE_ADDRESS__
  {
    const rlimit limit{rlim_t(8) << 30, rlim_t(8) << 30};
    setrlimit(RLIMIT_AS, &limit);
  }
#endif

  // h = 1/8; the smoothed 2-point kernel reaches 1.5 h = 0.1875.
  std::string message;
  check(run("valid coupled scene", scene("2, 1"), message) == 0,
        "a valid coupled scene runs",
        message);
  expect_input_error("solid outside the grid", scene("5, 1"), "Solid/Geometry");
  // 1e10 cells: refused before the fluid or the solid allocates, naming the
  // geometry, with the fluid's and the coupling's estimates. The message
  // ends with this machine's free memory, which is not logged.
  expect_input_error(
    "solid mesh larger than the machine",
    scene("2, 1",
          2,
          "subsection Solid\n subsection Geometry\n  set Model name = box\n"
          "  subsection box\n   set Origin = 1.5, 0.8\n"
          "   set Cells along length = 100000\n"
          "   set Cells across thickness = 100000\n  end\n end\nend\n"),
    "parameter 'Solid/Geometry/box': the mesh of 10000000000 cells "
    "('Cells along length', 'Cells across thickness') needs about",
    [](const std::string &m) {
      return m.substr(0, m.find(", but only")) + " ...\n";
    });
  expect_input_error("solid within the kernel support of a wall",
                     scene("2, 1.5"),
                     "closer to the non-periodic boundary");
  expect_input_error("solid mesh coarser than 2 h",
                     scene("2, 1", 0),
                     "twice the fluid grid spacing h = 0.125");
  // Cells of exactly 2 h with the linear hat (support 2 h): the grid points
  // midway between two markers get no weight from either.
  expect_input_error(
    "solid cells as long as the kernel support",
    scene("2, 1",
          2,
          "subsection Coupling\n set Delta kernel = linear hat\nend\n"
          "subsection Solid\n subsection Geometry\n  set Model name = box\n"
          "  subsection box\n   set Origin = 1.5, 0.75\n   set Length = 1\n"
          "   set Thickness = 0.5\n   set Cells along length = 8\n"
          "   set Cells across thickness = 2\n  end\n end\nend\n"),
    "is as long as the support of the 'linear hat' kernel");
  // A 5 x 2 box of 1.6 h cells under the linear hat: every vertex holds
  // 2.6 h^2 of weight on a kernel of mass h^2 (marker density 2.3).
  expect_input_error(
    "markers crowding the linear hat kernel",
    scene("2, 1",
          2,
          "subsection Coupling\n set Delta kernel = linear hat\nend\n"
          "subsection Solid\n subsection Geometry\n  set Model name = box\n"
          "  subsection box\n   set Origin = 1.5, 0.8\n   set Length = 1\n"
          "   set Thickness = 0.4\n   set Cells along length = 5\n"
          "   set Cells across thickness = 2\n  end\n end\nend\n"),
    "the marker density max_x sum_m w_m delta_h(x - X_m) is 2.3");
  expect_input_error(
    "clamp region holding no vertex",
    scene("2, 1", 2, "subsection Solid\n set Clamped region = x > 10\nend\n"),
    "Solid/Clamped region");
  expect_input_error(
    "time integrator other than the coupled scheme's",
    scene("2, 1", 2, "subsection Solid\n set Time integrator = newmark\nend\n"),
    "Solid/Time integrator");
  expect_input_error(
    "a rigid body named like the elastic body",
    scene("2, 1",
          2,
          "subsection Rigid bodies\n set Number of bodies = 1\n"
          " subsection Body 1\n  set Name = solid\n  set Center = 3.3, 1\n"
          "  set Radius = 0.3\n end\nend\n"),
    "Solid/Immersed body/Name");

  // A second solid ('Number of solids = 2', subsection 'Solid 2'): its
  // mistakes name its own subsection.
  const auto second = [&](const std::string &center,
                          const std::string &name,
                          const std::string &more = "") {
    return scene("1, 1",
                 2,
                 "set Number of solids = 2\nsubsection Solid 2\n" + more +
                   " subsection Geometry\n  set Model name = ball\n"
                   "  subsection ball\n   set Center = " +
                   center +
                   "\n   set Radius = 0.3\n   set Global refinements = 2\n"
                   "  end\n end\n subsection Immersed body\n  set Name = " +
                   name + "\n end\nend\n");
  };
  check(run("two solids", second("3, 1", "second"), message) == 0,
        "a valid scene with two solids runs",
        message);
  expect_input_error("two solids of the same name",
                     second("3, 1", "solid"),
                     "Solid 2/Immersed body/Name");
  expect_input_error("the second solid outside the grid",
                     second("5, 1", "second"),
                     "Solid 2/Geometry");
  expect_input_error("the second solid without mass",
                     second("3, 1", "second", " set Density ratio = 0\n"),
                     "Solid 2/Density ratio");
  expect_input_error("the second solid with another time integrator",
                     second("3, 1",
                            "second",
                            " set Time integrator = newmark\n"),
                     "Solid 2/Time integrator");
  expect_input_error("a solid name that cannot label a column",
                     second("3, 1", "my beam"),
                     "Solid 2/Immersed body/Name");
  expect_input_error("a 'Solid 2' subsection in a scene of one solid",
                     scene("2, 1", 2, "subsection Solid 2\nend\n"),
                     "Solid 2");

  // A heavy body thrown at the wall y = 0 (the fluid hardly slows it): its
  // markers reach the ghost layer within some steps.
  const int code =
    run("solid leaving the grid",
        scene("2, 1",
              2,
              "set End time = 0.5\nsubsection Solid\n set Density ratio = 50\n"
              " set Initial velocity = 0; -5; 0\nend\n"),
        message);
  check(code == 2, "a body leaving the grid: exit code 2");
  check(message.find("body 'solid' reached the boundary y-") !=
            std::string::npos &&
          message.find("Numerical failure at step") != std::string::npos,
        "a body leaving the grid: the message names body and step",
        message);
  return n_failed_checks();
}

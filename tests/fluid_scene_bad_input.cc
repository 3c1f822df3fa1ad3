// User mistakes in fluid scenes stop before any work: exit code 1, one line on
// stderr that names the parameter, and no output directory. Rigid bodies
// outside the grid or within the kernel support of a wall, neither fluid nor
// solid, a time step in subsection Fluid, a fixed step above the CFL bound,
// rigid bodies without the fluid, a missing body mesh file, a fluid slice that
// is not a plane of the 3D grid (coupled scenes: coupled_bad_input).
#include <deal.II/base/mpi.h>

#include <fdas/core/command_line.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "input_error_checks.h"
#include "tests.h"

namespace
{
  const std::string base = R"(
set Dimension    = 2
set End time     = 0.1
set Time step    = 0.05
set Enable solid = false
set Enable fluid = true
subsection Output
  set Directory = fluid-bad-input-output
  set Verbosity = quiet
end
subsection Fluid
  set FFTW planning = estimate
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
subsection Coupling
  set Delta kernel = Peskin 4-point
end
subsection Postprocess
  set List of postprocessors = fluid statistics
end
)";

  std::string
  body(const std::string &center, const double radius)
  {
    return "subsection Rigid bodies\n set Number of bodies = 1\n subsection Body 1\n"
           "  set Name = cylinder\n  set Center = " +
           center + "\n  set Radius = " + std::to_string(radius) +
           "\n end\nend\n";
  }

  void
  expect_input_error(const std::string &name,
                     const std::string &prm_text,
                     const std::string &must_contain)
  {
    ::expect_input_error(name,
                         prm_text,
                         must_contain,
                         "fluid-bad-input-output",
                         "fluid_bad_input_case.prm");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log;

  // A valid scene runs (exit 0): the cases below differ from it in one place.
  {
    std::filesystem::remove_all("fluid-bad-input-output");
    std::ofstream("fluid_bad_input_case.prm") << base + body("2, 1", 0.4);
    std::ostringstream out, err;
    const int          code =
      fdas::run_command_line({"fluid_bad_input_case.prm"}, out, err);
    check(code == 0, "valid scene with a body runs", err.str());
    std::filesystem::remove_all("fluid-bad-input-output");
  }
  // h = 1/8; Peskin 4-point reaches 2 h = 0.25 from a marker.
  expect_input_error("body outside the grid",
                     base + body("5, 1", 0.4),
                     "Rigid bodies/Body 1/Center");
  expect_input_error("body through a periodic face",
                     base + body("0.2, 1", 0.4),
                     "Rigid bodies/Body 1/Center");
  expect_input_error("body within the kernel support of a wall",
                     base + body("2, 1.6", 0.4),
                     "Rigid bodies/Body 1/Center");
  expect_input_error("neither fluid nor solid",
                     base + "set Enable fluid = false\n",
                     "Enable fluid");
  // The scene's one time step is the top-level one; subsection Fluid has none.
  expect_input_error("time step in subsection Fluid",
                     base + "subsection Fluid\n set Time step = 0.01\nend\n",
                     "No entry with name <Time step>");
  expect_input_error("rigid bodies without the fluid",
                     base +
                       "set Enable fluid = false\nset Enable solid = true\n" +
                       body("2, 1", 0.4),
                     "Rigid bodies/Number of bodies");
  expect_input_error(
    "bad initial velocity",
    base + "subsection Fluid\n set Initial velocity = sin(q); 0\nend\n",
    "Fluid/Initial velocity");
  // 8e10 cells (about 10 TB): refused at once, before any allocation. The
  // message quotes this machine's free memory, so only its start is logged.
  {
    std::filesystem::remove_all("fluid-bad-input-output");
    std::ofstream("fluid_scene_bad_input_case.prm")
      << base + "subsection Fluid\n subsection Grid\n"
                "  set Cells along x = 400000\n end\nend\n";
    std::ostringstream out, err;
    const int          code =
      fdas::run_command_line({"fluid_scene_bad_input_case.prm"}, out, err);
    const std::string message = err.str();
    const std::string key = "Input error in parameter 'Fluid/Grid/Cells along "
                            "x': the grid of 400000 x 200000 cells needs about";
    dealii::deallog << "grid larger than the machine: exit " << code << ", "
                    << (err.str().find(key) != std::string::npos ? key :
                                                                   err.str())
                    << " ..." << std::endl;
    check(code == 1 && err.str().find(key) != std::string::npos &&
            std::count(message.begin(), message.end(), '\n') == 1,
          "grid larger than the machine: refused with one line");
  }
  // Expressions that are NaN or infinite somewhere: caught at setup, not
  // blamed on the time step later.
  expect_input_error(
    "boundary velocity infinite on the face",
    base +
      "subsection Fluid\n subsection Boundary y-\n  set Velocity = 1/y; 0\n"
      " end\nend\n",
    "'Fluid/Boundary y-/Velocity': evaluates to NaN or infinity");
  expect_input_error("initial velocity NaN in the grid",
                     base + "subsection Fluid\n set Initial velocity = "
                            "log(x - 1); 0\nend\n",
                     "'Fluid/Initial velocity': evaluates to NaN or infinity");
  expect_input_error(
    "duplicate body names",
    base +
      "subsection Rigid bodies\n set Number of bodies = 2\n subsection Body 1\n"
      "  set Center = 1, 1\n  set Radius = 0.3\n end\n subsection Body 2\n"
      "  set Center = 3, 1\n  set Radius = 0.3\n end\nend\n",
    "Rigid bodies/Body 2/Name");
  expect_input_error(
    "fixed time step above the CFL bound for the initial velocity",
    base + "subsection Fluid\n set Initial velocity = 4; 0\nend\n",
    "parameter 'Time step'");
  expect_input_error(
    "missing body mesh file",
    base +
      "subsection Rigid bodies\n set Number of bodies = 1\n subsection Body 1\n"
      "  set Shape = mesh file\n  subsection Mesh file\n"
      "   set File name = no_such_body.msh\n  end\n end\nend\n",
    "Rigid bodies/Body 1/Mesh file/File name");
  expect_input_error(
    "retraction not a number",
    base +
      "subsection Rigid bodies\n set Number of bodies = 1\n subsection Body 1\n"
      "  set Center = 2, 1\n  set Radius = 0.4\n  set Retraction = 0.2h\n"
      " end\nend\n",
    "Rigid bodies/Body 1/Retraction");
  // A box 0.3 = 2.4 h thick cannot lose 2 h on each side.
  expect_input_error(
    "retraction folds the body mesh",
    base +
      "subsection Rigid bodies\n set Number of bodies = 1\n subsection Body 1\n"
      "  set Shape = box\n  set Lower corner = 1.5, 0.8\n"
      "  set Upper corner = 2.5, 1.1\n  set Retraction = 2\n end\nend\n",
    "Rigid bodies/Body 1/Retraction");
  // fluid visualization: a slice is for 3D grids, and must lie in the grid.
  const std::string visualization =
    "subsection Postprocess\n set List of postprocessors = fluid "
    "visualization\n subsection fluid visualization\n";
  expect_input_error("slice of a 2D run",
                     base + visualization +
                       "  set Slice normal = z\n end\nend\n",
                     "Postprocess/fluid visualization/Slice normal");
  expect_input_error("only the slice without a slice",
                     base + visualization +
                       "  set Write full grid = false\n end\nend\n",
                     "Postprocess/fluid visualization/Write full grid");
  std::string base_3d = base;
  base_3d.replace(base_3d.find("Dimension    = 2"), 16, "Dimension    = 3");
  base_3d.replace(base_3d.find("= 4, 2\n"), 6, "= 4, 2, 1");
  expect_input_error("slice outside the grid",
                     base_3d + visualization +
                       "  set Slice normal = z\n  set Slice position = 1.5\n"
                       " end\nend\n",
                     "Postprocess/fluid visualization/Slice position");
  std::filesystem::remove("fluid_bad_input_case.prm");
  return n_failed_checks() != 0;
}

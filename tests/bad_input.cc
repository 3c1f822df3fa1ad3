// User mistakes stop before any work: exit code 1, one line on stderr that
// names the parameter, and no output directory.
#include <deal.II/base/mpi.h>

#include <fdas/core/command_line.h>
#include <fdas/solid/geometry/interface.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <sys/resource.h>

#include "input_error_checks.h"
#include "tests.h"

namespace
{
  const std::string base_2d = R"(
set Dimension = 2
set End time  = 0.1
set Time step = 0.05
subsection Output
  set Directory = bad-input-output
  set Verbosity = quiet
end
)";

  const std::string box_2d = R"(
subsection Solid
  set Time integrator = implicit
  subsection Geometry
    set Model name = box
    subsection box
      set Origin = 0, 0
      set Length = 1
      set Thickness = 0.1
      set Cells along length = 4
      set Cells across thickness = 1
    end
  end
end
)";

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
                         "bad-input-output",
                         "bad_input_case.prm",
                         shown);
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

  expect_input_error("unknown parameter",
                     base_2d + "set Time stepp = 0.1\n" + box_2d,
                     "Time stepp");
  expect_input_error("value out of range",
                     base_2d +
                       "subsection Physics\n set Froude number = -1\nend\n" +
                       box_2d,
                     "Froude number");
  expect_input_error("negative time step",
                     "set Dimension = 2\nset Time step = -1\n" + box_2d,
                     "Time step");
  expect_input_error(
    "unknown plugin name",
    base_2d + "subsection Solid\n subsection Geometry\n  set Model name = "
              "sphere\n end\nend\n",
    "sphere",
    // The valid names are the registry's, whatever plugins it holds.
    [](const std::string &message) {
      return replace_registered_names(
        "unknown plugin name",
        message,
        "[Selection ",
        fdas::PluginRegistry<fdas::Geometry::Interface<2>>::pattern_string(),
        " ]",
        "registered geometries");
    });
  expect_input_error(
    "missing mesh file",
    base_2d + "subsection Solid\n subsection Geometry\n  set Model name = mesh "
              "file\n  subsection mesh file\n   set File name = no_such.msh\n"
              "  end\n end\nend\n",
    "File name");
  expect_input_error(
    "zero length",
    base_2d + "subsection Solid\n subsection Geometry\n  subsection box\n"
              "   set Length = 0\n  end\n end\nend\n",
    "Length");
  expect_input_error(
    "zero shear modulus",
    base_2d + box_2d +
      "subsection Solid\n subsection Material model\n  subsection "
      "neo-Hookean\n   set Shear modulus = 0\n  end\n end\nend\n",
    "Shear modulus");
  expect_input_error(
    "contradictory supports",
    base_2d + box_2d +
      "subsection Solid\n set Clamped boundary ids = 0\n set Pin rigid "
      "body modes = true\nend\n",
    "Pin rigid body modes");
  expect_input_error("clamped id not on the mesh",
                     base_2d + box_2d +
                       "subsection Solid\n set Clamped boundary ids = 7\nend\n",
                     "Clamped boundary ids");
  expect_input_error(
    "probe outside the body",
    base_2d + box_2d +
      "subsection Postprocess\n set List of postprocessors = point values\n"
      " subsection point values\n  set Points = A: 2, 0.05\n end\nend\n",
    "Points");
  expect_input_error(
    "disk in 2D",
    base_2d + "subsection Solid\n subsection Geometry\n  set Model name = "
              "disk\n end\nend\n",
    "disk");
  expect_input_error(
    "Poisson ratio 0.5",
    base_2d + box_2d +
      "subsection Solid\n subsection Material model\n  set Model name = St "
      "Venant-Kirchhoff\n  subsection St Venant-Kirchhoff\n   set Poisson "
      "ratio = 0.5\n  end\n end\nend\n",
    "Poisson ratio");
  expect_input_error(
    "material id without parameters",
    base_2d + box_2d +
      "subsection Solid\n set Material id function = if(x < 0.5, 0, 2)\n"
      " subsection Material model\n  subsection neo-Hookean\n   set Shear "
      "modulus = 100, 200\n  end\n end\nend\n",
    "Shear modulus");
  expect_input_error(
    "reserved output directory name",
    "set Dimension = 2\nsubsection Output\n set Directory = output\nend\n" +
      box_2d,
    "Directory");

  {
    std::ostringstream out, err;
    const int code = fdas::run_command_line({"no_such_scene.prm"}, out, err);
    dealii::deallog << "missing parameter file: exit " << code << ": "
                    << err.str();
    check(code == 1 && err.str().find("no_such_scene.prm") != std::string::npos,
          "missing parameter file");
  }
  // A syntax error in an expression: one line naming the parameter with
  // muparser's reason; deal.II's own diagnosis (written to std::cerr before
  // it throws) and its stack trace are not shown.
  {
    std::ostringstream stray;
    std::streambuf    *old = std::cerr.rdbuf(stray.rdbuf());
    expect_input_error("actuation expression syntax error",
                       base_2d + box_2d + R"(
subsection Solid
  subsection Actuation
    set Stretch field = expression
    subsection Stretch fields
      subsection expression
        set Function expression = 1 - 0.1*sin(
      end
    end
  end
end
)",
                       "'Solid/Actuation/Stretch fields/expression/Function "
                       "expression': cannot parse '1 - 0.1*sin(' as an "
                       "expression in x,y,t: Unexpected end of expression");
    std::cerr.rdbuf(old);
    check(stray.str().empty(),
          "actuation expression syntax error: nothing else on std::cerr",
          stray.str());
  }

  // 1e10 cells: refused before the mesh is built (it would end in a bare
  // std::bad_alloc), naming the geometry's parameters and the solver that
  // needs less. The message ends with this machine's free memory, which is
  // not logged.
  expect_input_error(
    "solid mesh larger than the machine",
    base_2d + box_2d +
      "subsection Solid\n subsection Geometry\n  subsection box\n"
      "   set Cells along length = 100000\n"
      "   set Cells across thickness = 100000\n  end\n end\nend\n",
    "parameter 'Solid/Geometry/box': the mesh of 10000000000 cells "
    "('Cells along length', 'Cells across thickness') needs about",
    [](const std::string &m) {
      return m.substr(0, m.find(", but only")) + " ...\n";
    });

  // An output directory that cannot be made: an input error, not an
  // internal one.
  std::ofstream("bad_input_a_file") << "not a directory\n";
  expect_input_error("output directory is a file",
                     base_2d + box_2d +
                       "subsection Output\n  set Directory = "
                       "bad_input_a_file\nend\n",
                     "'Output/Directory': cannot create the directory "
                     "'bad_input_a_file'");
  std::filesystem::remove("bad_input_a_file");

  // Files that are not scenes: deal.II would run the defaults of an empty
  // file, and print the raw bytes of a binary one.
  std::filesystem::create_directories("bad-input-a-directory");
  std::ofstream("bad_input_empty.prm") << "\n  \n";
  std::ofstream("bad_input_comments.prm")
    << "# a scene that forgot its entries\nsubsection Output\nend\n";
  std::ofstream("bad_input_binary.prm")
    << std::string("\x7f"
                   "ELF\x02\x01\x01\0\0\0set Dimension = 2",
                   26);
  for (const auto &[file, must_contain] :
       {std::make_pair("bad-input-a-directory", "is a directory"),
        std::make_pair("bad_input_empty.prm",
                       "has no 'set' line (it is empty)"),
        std::make_pair("bad_input_comments.prm", "has no 'set' line"),
        std::make_pair("bad_input_binary.prm", "binary data")})
    {
      std::ostringstream out, err;
      const int          code = fdas::run_command_line({file}, out, err);
      dealii::deallog << file << ": exit " << code << ": " << err.str();
      check(code == 1 && err.str().find(must_contain) != std::string::npos &&
              out.str().empty(),
            std::string(file) + ": refused before any work");
    }
  std::filesystem::remove("bad-input-a-directory");
  return n_failed_checks() != 0;
}

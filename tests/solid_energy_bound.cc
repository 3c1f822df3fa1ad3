// 'Solid/Maximum energy' stops a run whose solid energy exceeds it, with or
// without postprocessors: exit code 2 at the first step past the bound, the
// message naming the step, the solid, the energy and the bound. A clamped
// beam in vacuum sags under gravity; below the bound it runs.
#include <deal.II/base/mpi.h>

#include <fdas/core/command_line.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests.h"

namespace
{
  std::string
  scene(const std::string &bound, const std::string &postprocessors)
  {
    return R"(
set Dimension = 2
set End time  = 0.02
set Time step = 0.01
subsection Output
  set Directory = solid-energy-bound-output
  set Verbosity = quiet
end
subsection Physics
  set Froude number     = 2
  set Gravity direction = 0, -1
end
subsection Solid
  set Clamped boundary ids = 0
  set Maximum energy       = )" +
           bound + R"(
  subsection Geometry
    set Model name = box
    subsection box
      set Length                 = 1
      set Thickness              = 0.1
      set Cells along length     = 10
      set Cells across thickness = 2
    end
  end
end
subsection Postprocess
  set List of postprocessors = )" +
           postprocessors + R"(
end
)";
  }

  int
  run(const std::string &prm, std::string &message)
  {
    std::filesystem::remove_all("solid-energy-bound-output");
    std::ofstream("solid_energy_bound.prm") << prm;
    std::ostringstream out, err;
    const int          code =
      fdas::run_command_line({"solid_energy_bound.prm"}, out, err);
    message = err.str();
    return code;
  }

  bool
  contains(const std::string &s, const std::string &part)
  {
    return s.find(part) != std::string::npos;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log;
  std::string                              message;
  for (const std::string postprocessors : {"", "solid statistics"})
    {
      const std::string with =
        postprocessors.empty() ? "no postprocessors" : postprocessors;
      int code = run(scene("1e-12", postprocessors), message);
      check(code == 2 && contains(message, "Numerical failure at step 1,") &&
              contains(message, "elastic energy of solid 'solid'") &&
              contains(message, "'Maximum energy'"),
            with + ": bound 1e-12 stops the run at step 1 (exit 2)",
            std::to_string(code) + ": " + message);
      code = run(scene("1e30", postprocessors), message);
      check(code == 0, with + ": default bound runs", message);
    }
  std::filesystem::remove_all("solid-energy-bound-output");
  return n_failed_checks() != 0;
}

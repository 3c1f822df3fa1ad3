// Coupled runs that would go wrong stop at once with a diagnosis naming the
// quantity and the fix, and following the fix works (doc/stability.md,
// coupled section). The paper's beam (L = 1, h = 0.03, 32 x 1 cells) free in a
// periodic box 2 x 1 (64 x 32 cells, h = 1/32), rho_r = 1:
//  - the fictitious fluid's stress at Re = 0.1, G = 1000, dt = 0.005: beta =
//    nu dt / (rho_r h^2 + G dt^2) = 1.92 > 0.5. Without the check this beam
//    blew up within 11 steps with a CFL failure whose advice (a smaller step)
//    makes it worse. With a fixed step: an input error naming 'Solid/Immersed
//    body/Fluid stress' and beta (exit 1, no output); CFL-controlled: a
//    numerical failure at step 1, before the solid is advanced (exit 2);
//    'Fluid stress = false' runs;
//  - a stiff, strongly actuated beam (G = 1e5, lambda_0 = 1e6, an
//    instantaneous alpha = 0.8 contraction) at dt = 0.005: Newton fails at
//    step 1 (exit 2, naming the body and 'Time step'); at dt = 0.001 (the
//    advice) the same steps converge;
//  - the instantaneous alpha = 0.8 contraction of the soft beam (G = 1000) at
//    a fixed dt = 0.005 moves the body at about 13 in the first step: a CFL
//    failure at step 1 (exit 2); with 'CFL number = 0.4' (the advice) it runs.
#include <deal.II/base/mpi.h>

#include <fdas/core/command_line.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "input_error_checks.h"
#include "tests.h"

namespace
{
  const std::string output_directory = "coupled-stability-stops-output";

  std::string
  scene(const std::string &extra)
  {
    return R"(
set Dimension    = 2
set End time     = 0.05
set Time step    = 0.005
set Enable solid = true
set Enable fluid = true
subsection Output
  set Directory = )" +
           output_directory + R"(
  set Verbosity = quiet
end
subsection Fluid
  set Reynolds number = 100
  set FFTW planning   = estimate
  subsection Grid
    set Box size      = 2, 1
    set Cells along x = 64
  end
end
subsection Solid
  subsection Geometry
    set Model name = box
    subsection box
      set Origin                 = 0.5, 0.485
      set Length                 = 1
      set Thickness              = 0.03
      set Cells along length     = 32
      set Cells across thickness = 1
    end
  end
  subsection Material model
    subsection neo-Hookean
      set Shear modulus      = 1000
      set Volumetric penalty = 1e4
    end
  end
  subsection Actuation
    set Stretch field = alternating surfaces
    subsection Stretch fields
      subsection alternating surfaces
        set Amplitude = 0.15
      end
    end
  end
end
subsection Postprocess
  set List of postprocessors = solid statistics
end
)" + extra;
  }

  /// Runs @p prm_text; prints the exit code (and the message if @p print).
  int
  run(const std::string &name,
      const std::string &prm_text,
      std::string       &message,
      const bool         print = false)
  {
    std::filesystem::remove_all(output_directory);
    std::ofstream("coupled_stability_stops_case.prm") << prm_text;
    std::ostringstream out, err;
    const int          code =
      fdas::run_command_line({"coupled_stability_stops_case.prm"}, out, err);
    message = err.str();
    dealii::deallog << name << ": exit " << code
                    << (print && !message.empty() ? ": " + message : "\n");
    std::filesystem::remove_all(output_directory);
    return code;
  }

  bool
  contains(const std::string &message, const std::string &part)
  {
    return message.find(part) != std::string::npos;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log;
  std::string                              message;

  const std::string low_re = "subsection Fluid\n set Reynolds number = 0.1\n"
                             "end\n";
  ::expect_input_error("fluid stress at Re 0.1, fixed step",
                       scene(low_re),
                       "Input error in parameter 'Solid/Immersed body/Fluid "
                       "stress': the fictitious fluid's viscous stress",
                       output_directory,
                       "coupled_stability_stops_case.prm");
  {
    std::ofstream("coupled_stability_stops_case.prm") << scene(low_re);
    std::ostringstream out, err;
    fdas::run_command_line({"coupled_stability_stops_case.prm"}, out, err);
    check(contains(err.str(), "beta = nu dt / (rho_r h^2 + G dt^2) = 1.925") &&
            contains(err.str(), "'Solid/Immersed body/Fluid stress = false'"),
          "fluid stress: the message gives beta and the fix",
          err.str());
  }

  int code = run("fluid stress at Re 0.1, CFL-controlled",
                 scene(low_re + "subsection Fluid\n set CFL number = 0.4\nend\n"),
                 message);
  check(code == 2 && contains(message, "Numerical failure at step 1,") &&
          contains(message, "body 'solid': the fictitious fluid's viscous") &&
          contains(message, "Fluid stress limit"),
        "fluid stress, CFL-controlled: exit 2 at step 1 naming the limit",
        message);

  code = run("fluid stress at Re 0.1, 'Fluid stress = false'",
             scene(low_re + "subsection Solid\n subsection Immersed body\n"
                            "  set Fluid stress = false\n end\nend\n"),
             message);
  check(code == 0, "fluid stress off: the run completes", message);

  const std::string stiff =
    "subsection Solid\n subsection Material model\n  subsection neo-Hookean\n"
    "   set Shear modulus = 1e5\n   set Volumetric penalty = 1e6\n  end\n"
    " end\n subsection Actuation\n  subsection Stretch fields\n"
    "   subsection alternating surfaces\n    set Profile = constant\n"
    "    set Amplitude = 0.8\n   end\n  end\n end\nend\n";
  code = run("stiff beam, alpha = 0.8 at once, dt = 0.005",
             scene(stiff),
             message);
  check(code == 2 && contains(message, "Numerical failure at step 1,") &&
          contains(message, "the solid sub-problem of body 'solid': Newton "
                            "did not converge") &&
          contains(message, "Reduce 'Time step'"),
        "stiff beam: exit 2 at step 1, Newton, naming 'Time step'",
        message);
  code = run("stiff beam, alpha = 0.8 at once, dt = 0.001",
             scene(stiff + "set Time step = 0.001\nset End time = 0.005\n"),
             message);
  check(code == 0, "stiff beam at dt = 0.001: the steps converge", message);

  const std::string strong =
    "subsection Solid\n subsection Actuation\n  subsection Stretch fields\n"
    "   subsection alternating surfaces\n    set Profile = constant\n"
    "    set Amplitude = 0.8\n   end\n  end\n end\nend\n";
  code = run("alpha = 0.8 at once, fixed dt = 0.005", scene(strong), message);
  check(code == 2 && contains(message, "Numerical failure at step 1,") &&
          contains(message, "exceeds the stability bound 'Maximum CFL'") &&
          contains(message, "set 'CFL number'"),
        "strong contraction, fixed step: exit 2 after step 1, CFL",
        message);
  code = run("alpha = 0.8 at once, CFL number 0.4",
             scene(strong + "subsection Fluid\n set CFL number = 0.4\nend\n"
                            "set End time = 0.02\n"),
             message);
  check(code == 0, "strong contraction with 'CFL number': it runs", message);
  return n_failed_checks();
}

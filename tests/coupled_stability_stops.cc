// Coupled runs that would go wrong stop at once with a diagnosis naming the
// quantity and the fix, and following the fix works (doc/stability.md,
// coupled section); two of the stiff cases of issue 7. The paper's beam (L = 1,
// h = 0.03, 32 x 1 cells) free in a periodic box 2 x 1 (64 x 32 cells,
// h = 1/32), rho_r = 1, ten steps of 0.005:
//  - the fictitious fluid's stress at Re = 0.1, G = 1000: beta = nu dt /
//    (rho_r h^2 + G dt^2) = 1.925 > 'Fluid stress limit' = 0.4 (the study's
//    beam at beta = 1.98 blew up within 11 steps with a CFL failure whose
//    advice, a smaller step, makes it worse). With a fixed step: an input
//    error naming 'Solid/Immersed body/Fluid stress', beta, the limit and
//    the fixes (exit 1, no output); CFL-controlled: a numerical failure at
//    step 1 before it is taken (exit 2, statistics of step 0 only); 'Fluid
//    stress = false' runs. In the stiff regime (G = 1e4), beta = 0.4981 (a
//    beam at 0.4995 blew up in the study) is an input error, 0.3984 runs;
//  - a stiff, strongly actuated beam (G = 1e5, lambda_0 = 1e6, an
//    instantaneous alpha = 0.8 contraction) at dt = 0.005 (CFL-controlled
//    below it): Newton fails at
//    step 1 (exit 2, naming the body and 'Time step'); at dt = 0.001 (the
//    advice, with 'CFL number = 0.4' as the study's case) the steps to
//    t = 0.01 converge, and the strain energy falls from its jump at step 1
//    (the values are in the output);
//  - the instantaneous alpha = 0.8 contraction of the soft beam (G = 1000) at
//    a fixed dt = 0.005 moves the body at about 13 in the first step: a CFL
//    failure at step 1 (exit 2); with 'CFL number = 0.4' (the advice) it runs.
#include <deal.II/base/mpi.h>

#include <fdas/core/command_line.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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
  /// Its output directory stays until the next run.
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
    return code;
  }

  bool
  contains(const std::string &message, const std::string &part)
  {
    return message.find(part) != std::string::npos;
  }

  /// The column @p name of the last run's statistics.txt (empty if none).
  std::vector<double>
  statistics_column(const std::string &name)
  {
    std::ifstream            file(output_directory + "/statistics.txt");
    std::string              line;
    std::vector<std::string> names;
    std::vector<double>      values;
    while (std::getline(file, line))
      {
        if (line.empty() || line[0] == '#')
          continue;
        std::istringstream       in(line);
        std::vector<std::string> words;
        for (std::string w; in >> w;)
          words.push_back(w);
        if (names.empty())
          names = words;
        else
          for (std::size_t i = 0; i < names.size() && i < words.size(); ++i)
            if (names[i] == name)
              values.push_back(std::stod(words[i]));
      }
    return values;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log(4);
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
            contains(err.str(),
                     "exceeds 'Solid/Immersed body/Fluid stress limit' = "
                     "0.4 ") &&
            contains(err.str(),
                     "Set 'Solid/Immersed body/Fluid stress = false'") &&
            contains(err.str(), "keep the step below"),
          "fluid stress: the message gives beta, the limit and the fixes",
          err.str());
  }

  // The stiff regime (G dt^2 >> rho_r h^2), where beta ~ nu / (G dt): a
  // beam with G = 1e4 blew up at beta = 0.4995 and ran at 0.40.
  const std::string stiff_regime =
    "subsection Solid\n subsection Material model\n  subsection neo-Hookean\n"
    "   set Shear modulus = 1e4\n   set Volumetric penalty = 1e5\n  end\n"
    " end\nend\n";
  ::expect_input_error("fluid stress, G = 1e4, Re 0.04 (beta = 0.4981)",
                       scene(stiff_regime + "subsection Fluid\n set Reynolds "
                                            "number = 0.04\nend\n"),
                       "= 0.4981 exceeds 'Solid/Immersed body/Fluid stress "
                       "limit' = 0.4 ",
                       output_directory,
                       "coupled_stability_stops_case.prm");
  int code = run("fluid stress, G = 1e4, Re 0.05 (beta = 0.3984)",
                 scene(stiff_regime +
                       "subsection Fluid\n set Reynolds number = 0.05\nend\n"),
                 message);
  check(code == 0 && statistics_column("step").size() == 11,
        "fluid stress below the limit: the run completes its 10 steps",
        message);

  code = run("fluid stress at Re 0.1, CFL-controlled",
             scene(low_re + "subsection Fluid\n set CFL number = 0.4\nend\n"),
             message,
             true);
  check(code == 2 && contains(message, "Numerical failure at step 1,") &&
          contains(message, "body 'solid': the fictitious fluid's viscous") &&
          contains(message, "Fluid stress limit' = 0.4 "),
        "fluid stress, CFL-controlled: exit 2 at step 1 naming the limit",
        message);
  // Stopped before the step: the statistics hold step 0 only.
  check(statistics_column("step").size() == 1,
        "fluid stress, CFL-controlled: stopped before step 1 was taken");

  code = run("fluid stress at Re 0.1, 'Fluid stress = false'",
             scene(low_re + "subsection Solid\n subsection Immersed body\n"
                            "  set Fluid stress = false\n end\nend\n"),
             message);
  check(code == 0 && statistics_column("step").size() == 11,
        "fluid stress off: the run completes its 10 steps",
        message);

  const std::string stiff =
    "subsection Solid\n subsection Material model\n  subsection neo-Hookean\n"
    "   set Shear modulus = 1e5\n   set Volumetric penalty = 1e6\n  end\n"
    " end\n subsection Actuation\n  subsection Stretch fields\n"
    "   subsection alternating surfaces\n    set Profile = constant\n"
    "    set Amplitude = 0.8\n   end\n  end\n end\nend\n"
    "subsection Fluid\n set CFL number = 0.4\nend\n";
  code =
    run("stiff beam, alpha = 0.8 at once, dt = 0.005", scene(stiff), message);
  check(code == 2 && contains(message, "Numerical failure at step 1,") &&
          contains(message,
                   "the solid sub-problem of body 'solid': Newton "
                   "did not converge") &&
          contains(message, "Reduce 'Time step'"),
        "stiff beam: exit 2 at step 1, Newton, naming 'Time step'",
        message);
  code = run("stiff beam, alpha = 0.8 at once, dt = 0.001",
             scene(stiff + "set Time step = 0.001\nset End time = 0.01\n"),
             message);
  check(code == 0, "stiff beam at dt = 0.001: the steps converge", message);
  {
    // The contraction is switched on at once: the elastic strain energy
    // jumps and then falls as the beam takes up its active shape (the CFL
    // control takes steps of about 2.5e-4).
    const std::vector<double> t = statistics_column("time"),
                              E = statistics_column("strain_energy"),
                              J = statistics_column("min_det_F"),
                              n = statistics_column("newton_iterations");
    const bool complete         = t.size() > 2 && t.back() >= 0.01 - 1e-12 &&
                          E.size() == t.size() && J.size() == t.size() &&
                          n.size() == t.size();
    check(complete,
          "stiff beam at dt = 0.001: statistics up to t = 0.01",
          std::to_string(t.size()) + " rows" +
            (t.empty() ? "" : ", last time " + std::to_string(t.back())));
    if (complete)
      {
        const double min_J = *std::min_element(J.begin() + 1, J.end());
        const auto   max_n =
          static_cast<unsigned int>(*std::max_element(n.begin() + 1, n.end()));
        dealii::deallog << "stiff beam at dt = 0.001: strain energy at step 1 "
                        << E[1] << ", at the end (t >= 0.01) " << E.back()
                        << "; min det F over the steps " << min_J
                        << "; Newton iterations per step at most " << max_n
                        << std::endl;
        check(E[1] > 0 && E.back() < E[1] && min_J > 0.5 && max_n < 25,
              "stiff beam at dt = 0.001: the energy falls from its jump, no "
              "element near inversion");
      }
  }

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
  std::filesystem::remove_all(output_directory);
  return n_failed_checks();
}

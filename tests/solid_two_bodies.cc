// Two solids in one scene ('Number of solids = 2', subsections 'Solid' and
// 'Solid 2'), in vacuum: an actuated free beam (80 x 4 cells) and a copy of it
// one unit higher. They share nothing, so each must reproduce the one-beam
// scene to round-off (energies, centre of mass shifted by exactly 1, the tip
// displacement probed on the copy); every column carries the solid's name,
// and each solid writes its own ParaView series. A solid whose parameters
// were read from the wrong subsection, or a postprocessor that looked only at
// the first solid, would differ at O(1).
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fdas/core/simulator.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "tests.h"

namespace
{
  const char *output_dir = "solid-two-bodies-output";

  std::string
  beam(const std::string &section,
       const std::string &name,
       const double       y0,
       const double       modulus = 1000)
  {
    std::ostringstream s;
    s << "subsection " << section << R"(
  subsection Immersed body
    set Name = )"
      << name << R"(
  end
  subsection Geometry
    set Model name = box
    subsection box
      set Origin                 = 0, )"
      << y0 << R"(
      set Length                 = 1
      set Thickness              = 0.03
      set Cells along length     = 40
      set Cells across thickness = 2
    end
  end
  subsection Material model
    subsection neo-Hookean
      set Shear modulus      = )"
      << modulus << R"(
      set Volumetric penalty = 1e4
    end
  end
  subsection Actuation
    set Stretch field   = alternating surfaces
    set Direction field = fixed
    subsection Stretch fields
      subsection alternating surfaces
        set Profile               = sinusoidal
        set Amplitude             = 0.15
        set Period                = 0.2
        set Passive head fraction = 0.1
        set Active length         = 0.4
      end
    end
    subsection Direction fields
      subsection fixed
        set Direction = 1, 0
      end
    end
  end
end
)";
    return s.str();
  }

  std::string
  scene(const unsigned int n_solids, const double modulus_of_second = 1000)
  {
    std::string s = std::string(R"(
set Dimension = 2
set End time  = 0.1
set Time step = 0.005
set Number of solids = )") +
                    std::to_string(n_solids) +
                    R"(
subsection Output
  set Directory = )" +
                    output_dir +
                    R"(
  set Verbosity = quiet
end
subsection Postprocess
  set List of postprocessors = solid statistics, point values, visualization
  subsection point values
    set Points = tip: 1, )" +
                    (n_solids == 1 ? "0.015" : "1.015") + R"(
  end
  subsection visualization
    set Interval = 0.05
  end
end
)" + beam("Solid", "first", 0);
    if (n_solids == 2)
      s += beam("Solid 2", "second", 1, modulus_of_second);
    return s;
  }

  /// The statistics of a run of @p prm_text.
  fdas::Postprocess::Statistics
  run(const std::string &prm_text, const unsigned int n_solids)
  {
    dealii::ParameterHandler prm;
    fdas::Simulator<2>::declare_parameters(prm, 0, n_solids);
    prm.parse_input_from_string(prm_text);
    fdas::Simulator<2> simulator(MPI_COMM_WORLD, prm);
    simulator.run();
    return simulator.statistics_table();
  }

  double
  largest_difference(const std::vector<double> &a,
                     const std::vector<double> &b,
                     const double               shift = 0)
  {
    double d = a.size() == b.size() ? 0 : 1e300;
    for (unsigned int i = 0; i < std::min(a.size(), b.size()); ++i)
      d = std::max(d, std::abs(a[i] - b[i] - shift));
    return d;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log;

  std::filesystem::remove_all(output_dir);
  const auto one = run(scene(1), 1);
  std::filesystem::remove_all(output_dir);
  const auto two = run(scene(2), 2);
  const bool series =
    std::filesystem::exists(std::string(output_dir) + "/solid_first.pvd") &&
    std::filesystem::exists(std::string(output_dir) + "/solid_second.pvd") &&
    !std::filesystem::exists(std::string(output_dir) + "/solid.pvd");
  check(series, "each solid writes its own series solid_NAME.pvd");
  std::filesystem::remove_all(output_dir);

  check(one.has_column("strain_energy") &&
          !one.has_column("strain_energy(first)"),
        "one solid: plain column names");
  for (const std::string name : {"first", "second"})
    {
      double energy =
               largest_difference(one.column("elastic_energy"),
                                  two.column("elastic_energy(" + name + ")")),
             scale = 0;
      for (const double e : one.column("elastic_energy"))
        scale = std::max(scale, e);
      const double com = largest_difference(two.column("com_y(" + name + ")"),
                                            one.column("com_y"),
                                            name == "second" ? 1. : 0.);
      dealii::deallog << "solid '" << name << "': largest elastic energy "
                      << std::setprecision(4) << scale << std::endl;
      check(scale > 1e-4 && energy <= 1e-12 * scale,
            "solid '" + name + "' has the one-beam scene's elastic energy",
            std::to_string(energy));
      check(com <= 1e-12,
            "solid '" + name + "' has its centre of mass",
            std::to_string(com));
    }
  const double tip =
    largest_difference(one.column("u_y(tip)"), two.column("u_y(tip)"));
  check(tip <= 1e-12,
        "the probe on the second solid reads the one-beam tip displacement",
        std::to_string(tip));

  // A stiffer second beam bends less: the solids do differ when their
  // subsections do.
  std::filesystem::remove_all(output_dir);
  const auto stiff = run(scene(2, 4000), 2);
  std::filesystem::remove_all(output_dir);
  const double e1 = stiff.column("elastic_energy(first)").back(),
               e2 = stiff.column("elastic_energy(second)").back();
  check(std::abs(e1 - one.column("elastic_energy").back()) <= 1e-12 * e1 &&
          std::abs(e2 / e1 - 1) > 0.1,
        "a stiffer second solid changes only the second solid");
  return n_failed_checks();
}

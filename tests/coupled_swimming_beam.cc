// A coarse version of the seed paper's 2D swimmer (Sect. 3.1, Fig. 4):
// beam L = 1, h = 0.03 (64 x 2 cells), first 10 % passive, active length
// 0.4, sinusoidal alternating actuation (Eq. 19, alpha 0.15, T 2), G 1000,
// rho_r 1, Re 500, in a box 8 x 2 at h = 1/64 that follows it along x (face
// ahead at rest, face behind outflow), two periods. Asserted:
//  - pinned: <U> and <E> of the second period against the values this scene
//    gave when the test was written (<U> = 0.0626, <E> = 0.01453; 2 %: the
//    paper's 0.13 needs its resolution, doc/method.md), the motion directed
//    (head first, -x) and the energy delivered to the fluid positive;
//  - both surfaces contracting at once (symmetric about the mid-surface), one
//    period: no swimming, |<U>| below 1 % of the swimmer's;
//  - mirrored actuation (bottom first), one period: the mirrored path of the
//    swimmer's first period, com_x the same and com_y reflected about the
//    mid-plane y = 1 (1e-7; an exact symmetry of the discrete problem up to
//    round-off);
//  - momentum: the swimmer in a box periodic on all faces, fluid at rest, one
//    period: the total momentum (the grid's, at rho_r = 1) stays below 1 % of
//    rho_r V max|U| (measured 0.2 %; a spreading that lost the partition of
//    unity, or a force not returned to the fluid, gives O(1)).
// The mpirun=2 variant prints the same.
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fdas/core/simulator.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "tests.h"

namespace
{
  const char *output_dir = "coupled-swimming-beam-output";

  /// The swimmer with actuation @p surfaces for @p periods periods;
  /// @p periodic: in a box periodic on all faces (no frame: nothing to follow
  /// into).
  std::string
  scene(const std::string &surfaces,
        const unsigned int periods,
        const bool         periodic)
  {
    const std::string walls = periodic ? std::string() : R"(
  subsection Boundary x-
    set Type = velocity
  end
  subsection Boundary x+
    set Type = outflow
  end
  subsection Boundary y-
    set Type = velocity
  end
  subsection Boundary y+
    set Type = velocity
  end)";
    return std::string(R"(
set Dimension    = 2
set End time     = )") +
           std::to_string(2 * periods) + R"(
set Time step    = 0.01
set Enable fluid = true
subsection Output
  set Directory = )" +
           output_dir + R"(
  set Verbosity = quiet
end
subsection Solid
  set Density ratio = 1
  subsection Geometry
    set Model name = box
    subsection box
      set Origin                 = 2, 0.985
      set Length                 = 1
      set Thickness              = 0.03
      set Cells along length     = 64
      set Cells across thickness = 2
    end
  end
  subsection Immersed body
    set Name = swimmer
  end
  subsection Material model
    subsection neo-Hookean
      set Shear modulus      = 1000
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
        set Period                = 2
        set Passive head fraction = 0.1
        set Active length         = 0.4
        set Surfaces              = )" +
           surfaces + R"(
      end
    end
    subsection Direction fields
      subsection fixed
        set Direction = 1, 0
      end
    end
  end
end
subsection Fluid
  set Reynolds number = 500
  set CFL number      = 0.4
  set FFTW planning   = estimate
  subsection Grid
    set Box size      = 8, 2
    set Cells along x = 512
  end)" + walls +
           R"(
end
subsection Coupling
  set Frame follows = )" +
           (periodic ? "" : "swimmer") + R"(
  set Frame axes    = x
end
subsection Postprocess
  set List of postprocessors = fluid statistics, solid statistics, swimming
  subsection swimming
    set Period = 2
  end
end
)";
  }

  struct Run
  {
    fdas::Postprocess::Statistics stats;
    std::string                   summary;
  };

  Run
  run(const std::string &surfaces,
      const unsigned int periods,
      const bool         periodic = false)
  {
    dealii::ParameterHandler prm;
    fdas::Simulator<2>::declare_parameters(prm, 0);
    prm.parse_input_from_string(scene(surfaces, periods, periodic));
    std::ostringstream captured;
    std::streambuf    *old = std::cout.rdbuf(captured.rdbuf());
    fdas::Simulator<2> simulator(MPI_COMM_WORLD, prm);
    simulator.run();
    std::cout.rdbuf(old);
    MPI_Barrier(MPI_COMM_WORLD);
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::filesystem::remove_all(output_dir);
    // The result lines are printed by rank 0 only.
    return {simulator.statistics_table(),
            dealii::Utilities::MPI::broadcast(MPI_COMM_WORLD,
                                              captured.str(),
                                              0)};
  }

  /// The value of 'result: swimming NAME last_period = V' in @p text.
  double
  result(const std::string &text, const std::string &name)
  {
    const std::string key = "result: swimming " + name + " last_period = ";
    const auto        pos = text.find(key);
    return pos == std::string::npos ? std::nan("") :
                                      std::stod(text.substr(pos + key.size()));
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log;
  dealii::deallog << std::setprecision(3);

  const Run    swim = run("alternating", 2);
  const double U = result(swim.summary, "<U>"), E = result(swim.summary, "<E>"),
               Ef = result(swim.summary, "E_f");
  const double dx =
    swim.stats.column("com_x").back() - swim.stats.column("com_x").front();
  dealii::deallog << "swimmer, period 2: <U> = " << U << ", <E> = " << E
                  << ", E_f = " << Ef << "; moved " << dx << " along x"
                  << std::endl;
  check(std::abs(U / 0.0626 - 1) < 0.02, "<U> of period 2 (0.0626, 2 %)");
  check(std::abs(E / 0.01453 - 1) < 0.02, "<E> of period 2 (0.01453, 2 %)");
  check(dx < -0.1 && Ef > 0,
        "the beam swims head first (-x) and delivers energy to the fluid");

  const Run    both = run("both", 1);
  const double U0   = result(both.summary, "<U>");
  dealii::deallog << "both surfaces at once: |<U>| / swimmer's <U> "
                  << (std::abs(U0) / U < 0.01 ? "below 1 %" : "above 1 %")
                  << std::endl;
  check(std::abs(U0) < 0.01 * U,
        "both surfaces at once: no swimming (|<U>| below 1 % of the "
        "swimmer's)");

  // The mirrored run's rows are the swimmer's first-period rows, at the
  // same times.
  const Run   mirrored = run("alternating bottom first", 1);
  const auto &xa       = swim.stats.column("com_x"),
             &xb       = mirrored.stats.column("com_x");
  const auto &ya       = swim.stats.column("com_y"),
             &yb       = mirrored.stats.column("com_y");
  const auto &ta       = swim.stats.column("time"),
             &tb       = mirrored.stats.column("time");
  double ex = xb.size() > 1 && xb.size() < xa.size() ? 0 : 1, ey = ex;
  for (unsigned int i = 0; i < std::min(xa.size(), xb.size()); ++i)
    {
      ex = std::max({ex, std::abs(xa[i] - xb[i]), std::abs(ta[i] - tb[i])});
      ey = std::max(ey, std::abs(ya[i] + yb[i] - 2));
    }
  check(ex < 1e-7 && ey < 1e-7,
        "mirrored actuation: the mirrored path (com_x equal, com_y reflected "
        "about y = 1, 1e-7)",
        std::to_string(ex) + ", " + std::to_string(ey));

  // No external force: fluid and body together keep zero momentum (at
  // rho_r = 1 the grid's momentum is the total, the fictitious fluid inside
  // the body included).
  const Run periodic = run("alternating", 1, true);
  double    p_max = 0, u_max = 0;
  for (const std::string c : {"x", "y"})
    for (const double p : periodic.stats.column("momentum_" + c))
      p_max = std::max(p_max, std::abs(p));
  for (const double u : periodic.stats.column("swim_speed"))
    u_max = std::max(u_max, u);
  const double scale = 1.0 * 0.03 * u_max; // rho_r V max |U|
  dealii::deallog << "periodic box, one period: largest |momentum| "
                  << (p_max < 0.003 * scale ? "below" : "above")
                  << " 0.3 % of the body's rho_r V max|U|" << std::endl;
  check(u_max > 0.05 && p_max < 0.01 * scale,
        "periodic box: total momentum below 1 % of rho_r V max|U| (measured "
        "0.2 %)",
        std::to_string(p_max / scale));
  return n_failed_checks();
}

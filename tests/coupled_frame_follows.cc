// The co-moving frame that follows a body ('Coupling/Frame follows', the seed
// paper's Eq. 12: the grid moves each step with the body's centre-of-mass
// velocity at the start of the step), against the same body computed in a
// fixed, longer box. Re = 20, disk radius 0.25, h = 1/32 (D/h = 16), walls at
// rest at y = 0 and 2 in both (lab velocity 0: the same walls).
// 1. A rigid disk towed at u_s = (1, 0) from x = 2 to 3 (t = 1): in the lab
//    box [0, 8] x [0, 2] (every face at rest) and in a box [0, 5] x [0, 2]
//    that follows it (the face ahead at rest, the face behind convective
//    outflow). The frame origin moves by exactly 1; drag and fluid kinetic
//    energy at t = 1 agree within 0.5 % (measured 3e-4 % and 0.04 %; the
//    boxes differ by their x faces, 2 and 3 diameters from the disk in the
//    short box).
// 2. A neutrally buoyant elastic disk released at (1, 0) (with the fluid
//    inside it) in fluid at rest, free: its lab-frame trajectory com_x(t) is
//    the same with the frame following it and without, within 0.2 % of the
//    distance travelled (measured 0.012 %), and the frame's origin travels with
//    it (5 %: it lags by one step's velocity).
// Fixed steps (dt = 0.005, CFL below 0.4), so that the rows of both runs are
// at the same times. A frame that moved the wrong way or used u instead of
// u - U in the convection fails by O(1).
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
  const char *output_dir = "coupled-frame-follows-output";

  /// The fluid part: box [0, length] x [0, 2]; @p follow the followed body
  /// (empty: the lab frame, every face at rest).
  std::string
  fluid(const double length, const std::string &follow)
  {
    std::ostringstream s;
    s << R"(
set Dimension    = 2
set End time     = 1
set Time step    = 0.005
set Enable fluid = true
subsection Output
  set Directory           = )"
      << output_dir << R"(
  set Verbosity           = quiet
  set Statistics interval = 5
end
subsection Fluid
  set Reynolds number = 20
  set CFL number      = 0
  set FFTW planning   = estimate
  subsection Grid
    set Box size      = )"
      << length << R"(, 2
    set Cells along x = )"
      << static_cast<int>(32 * length) << R"(
  end
  subsection Boundary x-
    set Type = )"
      << (follow.empty() ? "velocity" : "outflow") << R"(
  end
  subsection Boundary x+
    set Type = velocity
  end
  subsection Boundary y-
    set Type = velocity
  end
  subsection Boundary y+
    set Type = velocity
  end
end
subsection Coupling
  set Frame follows = )"
      << follow << R"(
  set Frame axes    = x
end
)";
    return s.str();
  }

  std::string
  towed_disk(const double length, const bool follow)
  {
    return fluid(length, follow ? "disk" : "") + R"(
set Enable solid = false
subsection Rigid bodies
  set Number of bodies = 1
  subsection Body 1
    set Name     = disk
    set Center   = 2, 1
    set Radius   = 0.25
    set Velocity = 1; 0
  end
end
subsection Postprocess
  set List of postprocessors = fluid statistics
end
)";
  }

  std::string
  free_disk(const double length, const bool follow)
  {
    // The fictitious fluid inside the disk moves with it: at rho_r = 1 the
    // solid's momentum is the fluid's (Eq. 13 has no excess inertia).
    return fluid(length, follow ? "disk" : "") + R"(
subsection Fluid
  set Initial velocity = (x-2)^2 + (y-1)^2 < 0.0625 ? 1 : 0; 0
end
set Enable solid = true
subsection Solid
  set Density ratio    = 1
  set Initial velocity = 1; 0
  subsection Geometry
    set Model name = ball
    subsection ball
      set Center             = 2, 1
      set Radius             = 0.25
      set Global refinements = 3
    end
  end
  subsection Material model
    subsection neo-Hookean
      set Shear modulus = 1000
    end
  end
  subsection Immersed body
    set Name = disk
  end
end
subsection Postprocess
  set List of postprocessors = fluid statistics, solid statistics
end
)";
  }

  fdas::Postprocess::Statistics
  run(const std::string &prm_text)
  {
    std::filesystem::remove_all(output_dir);
    dealii::ParameterHandler prm;
    fdas::Simulator<2>::declare_parameters(prm, 1);
    prm.parse_input_from_string(prm_text);
    fdas::Simulator<2> simulator(MPI_COMM_WORLD, prm);
    simulator.run();
    MPI_Barrier(MPI_COMM_WORLD);
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::filesystem::remove_all(output_dir);
    return simulator.statistics_table();
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log;
  dealii::deallog << std::setprecision(3);

  {
    const auto   lab   = run(towed_disk(8, false));
    const auto   co    = run(towed_disk(5, true));
    const double d_lab = lab.column("drag(disk)").back(),
                 d_co  = co.column("drag(disk)").back();
    const double k_lab = lab.column("fluid_kinetic_energy").back(),
                 k_co  = co.column("fluid_kinetic_energy").back();
    const double moved = co.column("frame_origin_x").back();
    dealii::deallog << "towed disk at t = 1: drag " << d_lab << " (lab), "
                    << d_co << " (following frame), difference "
                    << 100 * (d_co / d_lab - 1) << " %; fluid kinetic energy "
                    << k_lab << ", " << k_co << ", difference "
                    << 100 * (k_co / k_lab - 1) << " %" << std::endl;
    check(std::abs(moved - 1) < 1e-10,
          "the frame followed the towed disk by exactly 1",
          std::to_string(moved));
    check(!lab.has_column("frame_origin_x"),
          "a fixed frame prints no frame columns");
    check(std::abs(d_co / d_lab - 1) < 0.005,
          "towed disk: the same drag in the following frame (0.5 %)");
    check(std::abs(k_co / k_lab - 1) < 0.005,
          "towed disk: the same fluid kinetic energy (0.5 %)");
  }
  {
    const auto  lab   = run(free_disk(8, false));
    const auto  co    = run(free_disk(5, true));
    const auto &x_lab = lab.column("com_x"), &x_co = co.column("com_x");
    double      dx = 0;
    for (unsigned int i = 0; i < std::min(x_lab.size(), x_co.size()); ++i)
      dx = std::max(dx, std::abs(x_lab[i] - x_co[i]));
    const double travel = x_lab.back() - x_lab.front();
    const double origin = co.column("frame_origin_x").back();
    dealii::deallog << "free disk: travelled " << travel
                    << " to t = 1 (lab frame), largest difference of com_x "
                    << 100 * dx / travel << " % of it; frame origin at "
                    << origin << std::endl;
    check(x_lab.size() == x_co.size() && travel > 0.1,
          "free disk: both runs travel");
    check(dx < 0.002 * travel,
          "free disk: the same lab-frame trajectory in the following frame "
          "(0.2 % of the travel)");
    check(std::abs(origin - travel) < 0.05 * travel,
          "free disk: the frame travelled with the body (5 %)");
  }
  return n_failed_checks();
}

// Rigid bodies beyond the 2D disk, through the simulator:
// 1. A body read from a gmsh file (tests/data/square_body.msh: 16 x 16 quads on
//    [1.5, 2.5] x [1.55, 2.55]) gives the forces of the same square built by
//    'Shape = box' (Marker spacing 0.65: 16 x 16 cells as well), to round-off
//    (the marker order differs).
// 2. A 3D cylinder spanning a periodic z axis (8 cells; on 2 ranks one slab
//    boundary cuts every marker column) gives the 2D cylinder's c_D and c_L:
//    the flow stays z-invariant and the extruded trapezoidal markers keep the
//    kernel's partition of unity along z. A wrong 3D marker weight, a slab
//    boundary error or a z-dependent forcing changes the 3D values.
// 3. A disk moving with u_s = (-1, 0) through fluid at rest, computed in a
// frame
//    moving with the disk (markers fixed relative to the grid), against a fixed
//    disk in a uniform stream (1, 0) (periodic box, Re 0.5, the fluid inside
//    the disk starting at the disk's velocity). The two discrete problems
//    differ only by U (div u) in the divergence-form convection (the corrected
//    velocity is not solenoidal near the markers): measured 1.5e-4 in c_D,
//    checked to 1e-3. Removing the slip at X^n instead of X^(n+1) gives 1.4e-3;
//    markers moving the wrong way give 70 % (at Re 20).
// The forces print with 6 significant digits after many time steps: round-off
// may change the last one, so numdiff accepts one unit in the 6th digit.
// numdiff: -a 1e-6 -r 1e-5
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fdas/core/simulator.h>

#include <filesystem>

#include "tests.h"

namespace
{
  std::string
  channel(const int dim, const std::string &body)
  {
    const bool three = dim == 3;
    return std::string("set Dimension = ") + std::to_string(dim) + R"(
set End time     = 0.5
set Time step    = 0.05
set Enable solid = false
set Enable fluid = true
subsection Output
  set Directory           = rigid-bodies-test-output
  set Verbosity           = quiet
  set Statistics interval = 100
end
subsection Fluid
  set Reynolds number = 20
  set FFTW planning   = estimate
  set CFL number      = 0.4
  set Maximum CFL     = 0.6
  subsection Grid
    set Box size      = )" +
           (three ? "11, 4.1, 0.8" : "11, 4.1") + R"(
    set Cells along x = 110
  end
  subsection Boundary x-
    set Type     = velocity
    set Velocity = )" +
           (three ? "6*y*(4.1-y)/(4.1*4.1); 0; 0" :
                    "6*y*(4.1-y)/(4.1*4.1); 0") +
           R"(
  end
  subsection Boundary x+
    set Type = outflow
  end
  subsection Boundary y-
    set Type = velocity
  end
  subsection Boundary y+
    set Type = velocity
  end
end
subsection Coupling
  set Delta kernel = smoothed 2-point
end
subsection Rigid bodies
  set Number of bodies = 1
  subsection Body 1
    set Name = body
)" + body + R"(
  end
end
subsection Postprocess
  set List of postprocessors = fluid statistics
end
)";
  }

  template <int dim>
  dealii::Tensor<1, dim>
  force_after_run(const std::string &text)
  {
    dealii::ParameterHandler prm;
    fdas::Simulator<dim>::declare_parameters(prm);
    prm.parse_input_from_string(text);
    fdas::Simulator<dim> simulator(MPI_COMM_WORLD, prm);
    simulator.run();
    const auto &b = *simulator.immersed_bodies()[0];
    return b.force() * b.coefficient_scale();
  }

  double
  relative_difference(const double a, const double b)
  {
    return std::abs(a - b) / std::max(std::abs(b), 1e-300);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log(6);
  const std::string data = std::string(SOURCE_DIR) + "/data/";

  {
    const std::string common = "    set Center = 2, 2.05\n"
                               "    set Marker spacing = 0.65\n";
    const auto        box    = force_after_run<2>(
      channel(2,
              common + "    set Shape = box\n"
                                 "    set Lower corner = 1.5, 1.55\n"
                                 "    set Upper corner = 2.5, 2.55\n"));
    const auto file =
      force_after_run<2>(channel(2,
                                 common +
                                   "    set Shape = mesh file\n"
                                   "    subsection Mesh file\n"
                                   "      set File name = " +
                                   data + "square_body.msh\n    end\n"));
    // c_L is round-off (symmetric flow): not printed.
    dealii::deallog << "square, box shape: c_D " << box[0] << std::endl;
    check(relative_difference(file[0], box[0]) < 1e-10 &&
            std::abs(file[1] - box[1]) < 1e-10 * std::abs(box[0]),
          "mesh-file square gives the box square's c_D and c_L",
          "mesh file: " + std::to_string(file[0]) + ", " +
            std::to_string(file[1]));
  }
  {
    const auto two = force_after_run<2>(
      channel(2, "    set Center = 2, 2\n    set Radius = 0.5\n"));
    const auto three = force_after_run<3>(
      channel(3,
              "    set Center = 2, 2, 0.4\n    set Radius = 0.5\n"
              "    set Length = 0.8\n    set Reference length = 0.8\n"));
    dealii::deallog << "cylinder 2D: c_D " << two[0] << " c_L " << two[1]
                    << std::endl;
    check(relative_difference(three[0], two[0]) < 1e-9 &&
            std::abs(three[1] - two[1]) < 1e-9 * std::abs(two[0]) &&
            std::abs(three[2]) < 1e-9 * std::abs(two[0]),
          "z-periodic 3D cylinder gives the 2D c_D and c_L, no force along z",
          "3D: " + std::to_string(three[0]) + ", " + std::to_string(three[1]) +
            ", " + std::to_string(three[2]));
  }
  {
    const std::string periodic = R"(
set Dimension    = 2
set End time     = 0.5
set Time step    = 0.05
set Enable solid = false
set Enable fluid = true
subsection Output
  set Directory = rigid-bodies-test-output
  set Verbosity = quiet
end
subsection Fluid
  set Reynolds number = 0.5
  set FFTW planning   = estimate
  set CFL number      = 0.4
  subsection Grid
    set Box size      = 4, 4
    set Cells along x = 64
  end
)";
    const std::string disk     = R"(
subsection Coupling
  set Delta kernel = smoothed 2-point
end
subsection Postprocess
  set List of postprocessors = fluid statistics
end
subsection Rigid bodies
  set Number of bodies = 1
  subsection Body 1
    set Center = 2, 2
    set Radius = 0.5
)";
    // The fluid inside the disk starts with the disk's velocity.
    const std::string inside = "if((x-2)^2 + (y-2)^2 < 0.25, ";
    const auto        fixed =
      force_after_run<2>(periodic + " set Initial velocity = " + inside +
                         "0, 1); 0\nend\n" + disk + " end\nend\n");
    const auto moving = force_after_run<2>(
      periodic +
      " set Frame velocity = -1; 0\n set Initial velocity = " + inside +
      "-1, 0); 0\nend\n" + disk + "    set Velocity = -1; 0\n end\nend\n");
    dealii::deallog << "fixed disk in a stream: c_D " << fixed[0] << std::endl;
    check(relative_difference(moving[0], fixed[0]) < 1e-3 &&
            std::abs(moving[1] - fixed[1]) < 1e-9 * std::abs(fixed[0]),
          "disk moving through fluid at rest (co-moving frame) feels the "
          "force of a fixed disk in a stream",
          "moving: " + std::to_string(moving[0]) + ", " +
            std::to_string(moving[1]) + "; fixed: " + std::to_string(fixed[0]) +
            ", " + std::to_string(fixed[1]));
  }
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::filesystem::remove_all("rigid-bodies-test-output");
  return n_failed_checks() != 0;
}

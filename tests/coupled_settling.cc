// A heavy elastic body settling under gravity through a periodic array (one
// body per unit cell, Stokes flow) against the multipole solutions
// (shared/reference/stokes_arrays.md):
//  - 2D, a disk through a square array of cylinders (Sangani & Acrivos 1982):
//    at solid fraction Phi = 0.05, F / (mu U) = 15.56;
//  - 3D, a sphere through a simple cubic array (Zick & Homsy 1982): at
//    Phi = 0.064, F = 6 pi mu a K U with K = 2.810;
// F is the excess weight (rho_r - 1) V Fr g, U the mean velocity of the fluid
// relative to the body, the average over the cell of the fluid part (the
// superficial velocity). rho_r = 2, Fr = 1, Re = 1 (mu = 1; particle Reynolds
// numbers below 5e-3); the fluid carries the uniform force (rho_r - 1) V Fr /
// |cell| that balances the weight (the cell's mean pressure gradient: zero net
// momentum source), V the volume of the body's mesh. The fluid fills the body
// and moves with it, so U = (int over the cell of u) / |cell| - V_body. The
// error is first order in h (the kernel thickens the body by about h/3 on each
// side): 2D at t = 0.3 (120 viscous times of the disk), D/h = 16 and 32:
// measured +5.8 % and +2.1 %, checked below 8 % and 4 % and decreasing; 3D at
// t = 0.12, D/h = 16 (the solid's cells about h): measured +14.6 %, checked
// below 20 %. The weight enters the solid sub-problem as (rho_r - 1) Fr g and
// the excess inertia as (rho_r - 1) v / dt: weighing the body with rho_r halves
// F / (mu U); without the excess terms it would not sink. Several bodies: two
// disks (two solids, 'Number of solids = 2') in a cell twice as long are the
// same array, and each must settle as the one disk does (to 1e-8; measured
// equal to the digits printed). The mpirun=2 variant
// (slabs along the last axis, markers on their solid owners) prints the same.
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fdas/core/simulator.h>
#include <fdas/postprocess/fluid_fields.h>
#include <fdas/solid/solid_body.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "tests.h"

namespace
{
  // Phi = pi R^2 = 0.05 (2D), 4/3 pi R^3 = 0.064 (3D)
  double
  radius(const int dim)
  {
    return dim == 2 ? 0.126157 : 0.248140;
  }

  /// The scene: @p bodies = 1, one body in the unit cell; 2, two bodies in
  /// a cell twice as long along x (the same periodic array).
  template <int dim>
  std::string
  scene(const unsigned int cells,
        const unsigned int refinements,
        const double       force,
        const unsigned int bodies = 1)
  {
    const bool         three = (dim == 3);
    std::ostringstream s;
    s << std::setprecision(17) << "set Dimension    = " << dim << R"(
set End time     = )"
      << (three ? 0.12 : 0.3) << R"(
set Time step    = )"
      << (three ? 0.002 : 0.001) << R"(
set Enable solid = true
set Enable fluid = true
set Number of solids = )"
      << bodies << R"(
subsection Output
  set Directory           = settling-test-output
  set Verbosity           = quiet
  set Statistics interval = 1000
end
subsection Physics
  set Froude number     = 1
  set Gravity direction = 0, -1, 0
end
subsection Fluid
  set Reynolds number = 1
  set FFTW planning   = estimate
  set Body force      = 0; )"
      << force << (three ? "; 0" : "") << R"(
  subsection Grid
    set Box size      = )"
      << bodies << (three ? ", 1, 1" : ", 1") << R"(
    set Cells along x = )"
      << bodies * cells << R"(
  end
end
)";
    for (unsigned int b = 0; b < bodies; ++b)
      s << "subsection " << fdas::Simulator<dim>::solid_section(b) << R"(
  set Density ratio = 2
  subsection Geometry
    set Model name = ball
    subsection ball
      set Center             = )"
        << b + 0.5 << (three ? ", 0.5, 0.5" : ", 0.5") << R"(
      set Radius             = )"
        << radius(dim) << R"(
      set Global refinements = )"
        << refinements << R"(
    end
  end
  subsection Material model
    subsection neo-Hookean
      set Shear modulus = 1000
    end
  end
  subsection Solver
    set Tangent update = when slow
  end
  subsection Immersed body
    set Name         = disk)"
        << b + 1 << R"(
    set Fluid stress = false
  end
end
)";
    s << R"(subsection Postprocess
  set List of postprocessors = solid statistics
end
)";
    return s.str();
  }

  /// F / (mu U) of each body at the end of the run on a grid of cells^dim
  /// cells per unit cell.
  template <int dim>
  std::vector<double>
  drag_coefficients(const unsigned int cells,
                    const unsigned int refinements,
                    const unsigned int bodies = 1)
  {
    // The disk mesh's volume (a polygon, slightly below pi R^2) sets the
    // balancing force exactly.
    double volume = 0;
    {
      dealii::ParameterHandler prm;
      fdas::Simulator<dim>::declare_parameters(prm);
      prm.parse_input_from_string(scene<dim>(cells, refinements, 0));
      dealii::ConditionalOStream  quiet(std::cout, false);
      fdas::Solid::SolidBody<dim> solid(MPI_COMM_WORLD, quiet);
      solid.parse_parameters(prm);
      solid.setup();
      volume = solid.volume();
    }
    const double             weight = (2 - 1) * volume * 1.0;
    dealii::ParameterHandler prm;
    fdas::Simulator<dim>::declare_parameters(prm, 0, bodies);
    prm.parse_input_from_string(scene<dim>(cells, refinements, weight, bodies));
    fdas::Simulator<dim> simulator(MPI_COMM_WORLD, prm);
    simulator.run();

    // U = mean grid velocity - disk velocity (the fluid inside the disk moves
    // with it).
    const auto          &fluid = *simulator.fluid();
    const double         hd    = std::pow(fluid.grid().h(), dim);
    std::array<int, dim> lo, hi;
    const unsigned int   c        = 1;
    double               momentum = 0;
    fdas::Postprocess::unknowns<dim>(fluid, c, lo, hi);
    const auto  L = fluid.lattice(c);
    const auto &u = fluid.velocity(c);
    fdas::Fluid::for_each_index<dim>(lo,
                                     hi,
                                     [&](const std::array<int, dim> &l) {
                                       momentum += u[L.index(l)] * hd;
                                     });
    momentum = dealii::Utilities::MPI::sum(momentum, MPI_COMM_WORLD);
    std::vector<double> k;
    for (const auto &solid : simulator.solids())
      {
        const double U =
          momentum / bodies - solid->center_of_mass_velocity()[c];
        // 2D: F / (mu U); 3D: K = F / (6 pi mu a U).
        k.push_back(weight / (1.0 * std::abs(U)) /
                    (dim == 2 ? 1.0 : 6 * M_PI * radius(dim)));
      }
    std::error_code ignored; // rank 0 removes it once every rank is done
    MPI_Barrier(MPI_COMM_WORLD);
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::filesystem::remove_all("settling-test-output", ignored);
    return k;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log(4);
  const double                             sa = 15.56, zh = 2.810;
  const double                             k16 = drag_coefficients<2>(64, 2)[0],
               k32 = drag_coefficients<2>(128, 3)[0];
  const double e16 = k16 / sa - 1, e32 = k32 / sa - 1;
  dealii::deallog << "2D: F/(mu U) at D/h = 16: " << k16 << " (error "
                  << 100 * e16 << " %), at D/h = 32: " << k32 << " (error "
                  << 100 * e32 << " %); Sangani & Acrivos: " << sa << std::endl;
  check(std::abs(e16) < 0.08, "2D, D/h = 16 within 8 % of Sangani & Acrivos");
  check(std::abs(e32) < 0.04, "2D, D/h = 32 within 4 % of Sangani & Acrivos");
  check(std::abs(e32) < std::abs(e16), "2D: the error decreases with h");
  // Two bodies, two independent solids and elastic bodies, in a cell of
  // twice the length are the same periodic array: each must settle as the
  // one body does (the same discrete problem, to round-off; a body whose
  // multiplier, weight or markers were lost or shared would differ at O(1)).
  const auto two = drag_coefficients<2>(64, 2, 2);
  dealii::deallog << "2D, two disks in a cell of twice the length: F/(mu U) = "
                  << two[0] << ", " << two[1] << std::endl;
  check(std::abs(two[0] / k16 - 1) < 1e-8 && std::abs(two[1] / k16 - 1) < 1e-8,
        "each of two disks settles as the one disk of the unit cell (1e-8)");
  const double k3 = drag_coefficients<3>(32, 2)[0], e3 = k3 / zh - 1;
  dealii::deallog << "3D: K at D/h = 16: " << k3 << " (error " << 100 * e3
                  << " %); Zick & Homsy: " << zh << std::endl;
  check(std::abs(e3) < 0.2, "3D, D/h = 16 within 20 % of Zick & Homsy");
  return n_failed_checks();
}

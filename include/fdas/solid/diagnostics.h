#ifndef fdas_solid_diagnostics_h
#define fdas_solid_diagnostics_h

#include <fdas/solid/solid_body.h>

#include <vector>

namespace fdas
{
  namespace Solid
  {
    /// Diagnostics of the current state (global, over all ranks).
    struct Diagnostics
    {
      /// The seed paper's E = integral of (G/2) tr(Fe Fe^T - I).
      double strain_energy = 0;
      /// Stored energy: integral of det(Fa) psi(Fe), as integrated by the
      /// solver.
      double elastic_energy = 0;
      /// Integral of (rho_r/2)|v|^2.
      double kinetic_energy = 0;
      /// Reference volume and mass.
      double volume = 0, mass = 0;
      /// Centre of mass and its velocity (dim components).
      std::vector<double> center_of_mass, com_velocity;
      /// Angular velocity about the centre of mass, L = I omega (one
      /// component in 2D, three in 3D).
      std::vector<double> angular_velocity;
      /// Smallest det F over the quadrature points.
      double min_J = 0;
      /// Largest |Fe^T Fe - I| (Frobenius): zero iff F = R Fa everywhere.
      double max_elastic_strain = 0;
      /// Largest |P| (Frobenius) at the Gauss points, if requested.
      double max_stress = 0;
      /// Cauchy stress averaged over the current volume (row major), if
      /// requested.
      std::vector<double> mean_stress;
    };

    /**
     * Energies, centre of mass, angular velocity, det F and strain extremes
     * of @p solid at its current state, with 2^dim Gauss points per cell;
     * with @p with_stress also the stress extremes and mean (about one
     * residual assembly more).
     */
    template <int dim>
    Diagnostics
    compute_diagnostics(const SolidBody<dim> &solid,
                        const bool            with_stress = false);

    /**
     * The run's guard against a diverging solid: a NumericalError naming
     * @p step, @p time, the solid and the energy if its elastic or kinetic
     * energy in @p d is not finite or exceeds the solid's 'Maximum energy'.
     */
    template <int dim>
    void
    check_energy(const SolidBody<dim> &solid,
                 const Diagnostics    &d,
                 const unsigned int    step,
                 const double          time);
  } // namespace Solid
} // namespace fdas

#endif

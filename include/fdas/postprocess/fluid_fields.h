#ifndef fdas_postprocess_fluid_fields_h
#define fdas_postprocess_fluid_fields_h

#include <deal.II/base/tensor.h>

#include <fdas/fluid/index_range.h>
#include <fdas/fluid/navier_stokes_solver.h>

#include <array>

namespace fdas
{
  namespace Postprocess
  {
    using Fluid::for_each_index;

    /// This rank's unknowns of velocity component @p c.
    template <int dim>
    inline void
    unknowns(const Fluid::NavierStokesSolver<dim> &fluid,
             const unsigned int                    c,
             std::array<int, dim>                 &lo,
             std::array<int, dim>                 &hi)
    {
      for (unsigned int a = 0; a < dim; ++a)
        {
          const auto r = fluid.unknown_range(c, a);
          lo[a]        = r.first;
          hi[a]        = r.second;
        }
    }

    /// This rank's cells (the slab along the last axis).
    template <int dim>
    inline void
    cells(const Fluid::NavierStokesSolver<dim> &fluid,
          std::array<int, dim>                 &lo,
          std::array<int, dim>                 &hi)
    {
      for (unsigned int a = 0; a < dim; ++a)
        {
          lo[a] = 0;
          hi[a] = fluid.grid().n_cells(a);
        }
      lo[dim - 1] = fluid.grid().slab_begin();
      hi[dim - 1] = fluid.grid().slab_end();
    }

    /**
     * Vorticity component @p k (the z component in 2D: k = 0) at the cell's
     * lower-corner edge l: omega_k = d u_j/d x_i - d u_i/d x_j with (i, j, k)
     * cyclic, one-sided differences of the staggered components that are
     * centred on the edge (MAC circulation).
     */
    template <int dim>
    inline double
    vorticity(const Fluid::NavierStokesSolver<dim> &fluid,
              const std::array<int, dim>           &l,
              const unsigned int                    k)
    {
      const unsigned int i    = (dim == 2 ? 0 : (k + 1) % 3),
                         j    = (dim == 2 ? 1 : (k + 2) % 3);
      const double         ih = 1.0 / fluid.grid().h();
      std::array<int, dim> m  = l;
      const auto          &Li = fluid.lattice(i), &Lj = fluid.lattice(j);
      const auto          &ui = fluid.velocity(i), &uj = fluid.velocity(j);
      m[i] -= 1;
      const double duj_dxi = (uj[Lj.index(l)] - uj[Lj.index(m)]) * ih;
      m                    = l;
      m[j] -= 1;
      const double dui_dxj = (ui[Li.index(l)] - ui[Li.index(m)]) * ih;
      return duj_dxi - dui_dxj;
    }

    /**
     * Vorticity component @p k (2D: k = 0, the z component) at the centre of
     * cell @p l: the mean of vorticity() on the 4 edges of the cell parallel
     * to axis k (2D: its 4 corners). The same as the curl of
     * cell_velocity_gradient() (to round-off).
     */
    template <int dim>
    inline double
    cell_vorticity(const Fluid::NavierStokesSolver<dim> &fluid,
                   const std::array<int, dim>           &l,
                   const unsigned int                    k)
    {
      const unsigned int i = (dim == 2 ? 0 : (k + 1) % 3),
                         j = (dim == 2 ? 1 : (k + 2) % 3);
      double w             = 0;
      for (unsigned int s = 0; s < 4; ++s)
        {
          std::array<int, dim> m = l;
          m[i] += s % 2;
          m[j] += s / 2;
          w += 0.25 * vorticity<dim>(fluid, m, k);
        }
      return w;
    }

    /// Velocity component @p c at the centre of cell @p l (the mean of its two
    /// faces normal to axis c).
    template <int dim>
    inline double
    cell_velocity(const Fluid::NavierStokesSolver<dim> &fluid,
                  const std::array<int, dim>           &l,
                  const unsigned int                    c)
    {
      const auto          &L = fluid.lattice(c);
      std::array<int, dim> r = l;
      r[c] += 1;
      return 0.5 *
             (fluid.velocity(c)[L.index(l)] + fluid.velocity(c)[L.index(r)]);
    }

    /**
     * Velocity gradient G[i][j] = d u_i / d x_j at the centre of cell @p l,
     * second order: the diagonal d u_i / d x_i is the difference of the
     * cell's two faces normal to i (the discrete divergence is its trace);
     * an off-diagonal entry is the mean of the one-sided MAC differences on
     * the 4 cell edges that vorticity() uses (equal to the central difference
     * over 2h of the face values averaged to the cell centres), so that
     * G[j][i] - G[i][j] is cell_vorticity(). Reads one ghost layer across the
     * slab and the box faces (filled by the solver's update_ghosts()).
     */
    template <int dim>
    dealii::Tensor<2, dim>
    cell_velocity_gradient(const Fluid::NavierStokesSolver<dim> &fluid,
                           const std::array<int, dim>           &l);

    /**
     * Swirling strength lambda_ci of a velocity gradient @p G (Zhou et al.
     * 1999): the imaginary part of its complex-conjugate eigenvalue pair, 0
     * if all eigenvalues are real. 2D: lambda_ci = sqrt(max(0, det G -
     * tr(G)^2/4)), evaluated as -((G_00 - G_11)/2)^2 - G_01 G_10 (no
     * cancellation). 3D: the characteristic cubic of the traceless part
     * mu^3 + p mu + q = 0 (p = -tr(B^2)/2, q = -det B), whose discriminant
     * (q/2)^2 + (p/3)^3 is positive exactly when two roots are complex;
     * lambda_ci = (sqrt 3 / 2)|A - B| with Cardano's A = -sign(q) cbrt(|q|/2 +
     * sqrt(discriminant)) (no cancellation) and B = -p/(3A). G is scaled by
     * its largest entry first (no overflow in the cubes). A solid-body
     * rotation with angular velocity Omega gives |Omega|, a shear 0. NaN if G
     * is not finite.
     */
    template <int dim>
    double
    swirling_strength(const dealii::Tensor<2, dim> &G);
  } // namespace Postprocess
} // namespace fdas

#endif

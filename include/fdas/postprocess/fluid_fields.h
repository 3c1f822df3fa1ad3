#ifndef fdas_postprocess_fluid_fields_h
#define fdas_postprocess_fluid_fields_h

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
  } // namespace Postprocess
} // namespace fdas

#endif

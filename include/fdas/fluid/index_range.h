#ifndef fdas_fluid_index_range_h
#define fdas_fluid_index_range_h

#include <deal.II/base/parallel.h>

#include <algorithm>
#include <array>
#include <cstddef>

namespace fdas
{
  namespace Fluid
  {
    /// Calls f(l) for every logical multi-index l in [lo, hi), x fastest
    /// (the storage order of the grid fields).
    template <int dim, typename F>
    inline void
    for_each_index(const std::array<int, dim> &lo,
                   const std::array<int, dim> &hi,
                   F                         &&f)
    {
      std::array<int, dim> l;
      if constexpr (dim == 2)
        {
          for (l[1] = lo[1]; l[1] < hi[1]; ++l[1])
            for (l[0] = lo[0]; l[0] < hi[0]; ++l[0])
              f(l);
        }
      else
        {
          for (l[2] = lo[2]; l[2] < hi[2]; ++l[2])
            for (l[1] = lo[1]; l[1] < hi[1]; ++l[1])
              for (l[0] = lo[0]; l[0] < hi[0]; ++l[0])
                f(l);
        }
    }
    /// Calls f(l, count) for every row along x of [lo, hi): l is the row's
    /// first index; every lattice has stride 1 along x, so the row is
    /// contiguous in storage.
    template <int dim, typename F>
    inline void
    for_rows(const std::array<int, dim> &lo,
             const std::array<int, dim> &hi,
             F                         &&f)
    {
      std::array<int, dim> l     = lo;
      const int            count = hi[0] - lo[0];
      if constexpr (dim == 2)
        {
          for (l[1] = lo[1]; l[1] < hi[1]; ++l[1])
            f(l, count);
        }
      else
        {
          for (l[2] = lo[2]; l[2] < hi[2]; ++l[2])
            for (l[1] = lo[1]; l[1] < hi[1]; ++l[1])
              f(l, count);
        }
    }

    /// Calls f(l, count, q) for every row along x of [lo, hi) as for_rows(),
    /// q being the row's offset in [lo, hi) stored x fastest. With
    /// n_threads > 1 the rows go in contiguous chunks to deal.II's task
    /// scheduler (parallel::apply_to_subranges); f must then write only to
    /// its own row.
    template <int dim, typename F>
    inline void
    for_rows_threaded(const std::array<int, dim> &lo,
                      const std::array<int, dim> &hi,
                      const unsigned int          n_threads,
                      F                         &&f)
    {
      const int count = hi[0] - lo[0];
      const int n1    = hi[1] - lo[1];
      const int n2    = (dim == 3 ? hi[dim - 1] - lo[dim - 1] : 1);
      if (count <= 0 || n1 <= 0 || n2 <= 0)
        return;
      const std::size_t n_rows = std::size_t(n1) * n2;
      auto              run = [&](const std::size_t r0, const std::size_t r1) {
        std::array<int, dim> l = lo;
        for (std::size_t r = r0; r < r1; ++r)
          {
            l[1] = lo[1] + int(r % n1);
            if constexpr (dim == 3)
              l[2] = lo[2] + int(r / n1);
            f(l, count, r * count);
          }
      };
      if (n_threads <= 1 || n_rows < 2)
        run(0, n_rows);
      else
        dealii::parallel::apply_to_subranges(
          std::size_t(0),
          n_rows,
          run,
          std::max<unsigned int>(1, n_rows / (8 * n_threads)));
    }
  } // namespace Fluid
} // namespace fdas

#endif

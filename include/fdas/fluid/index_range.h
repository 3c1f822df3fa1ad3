#ifndef fdas_fluid_index_range_h
#define fdas_fluid_index_range_h

#include <array>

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
  } // namespace Fluid
} // namespace fdas

#endif

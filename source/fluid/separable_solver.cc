#include <deal.II/base/exceptions.h>
#include <deal.II/base/parallel.h>

#include <fdas/fluid/separable_solver.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace fdas
{
  namespace Fluid
  {
    namespace
    {
      // The forward and backward in-place r2r plans of the transformed axes
      // (dims) over the other axes (loops).
      void
      plan_in_place(const std::vector<fftw_iodim>    &dims,
                    const std::vector<fftw_iodim>    &loops,
                    const std::vector<fftw_r2r_kind> &fwd,
                    const std::vector<fftw_r2r_kind> &bwd,
                    double                           *buffer,
                    const unsigned int                flags,
                    fftw_plan                        &forward,
                    fftw_plan                        &backward)
      {
        forward  = fftw_plan_guru_r2r(dims.size(),
                                     dims.data(),
                                     loops.size(),
                                     loops.data(),
                                     buffer,
                                     buffer,
                                     fwd.data(),
                                     flags);
        backward = fftw_plan_guru_r2r(dims.size(),
                                      dims.data(),
                                      loops.size(),
                                      loops.data(),
                                      buffer,
                                      buffer,
                                      bwd.data(),
                                      flags);
        AssertThrow(forward && backward,
                    dealii::ExcMessage(
                      "FFTW could not plan the separable solver"));
      }
    } // namespace


    template <int dim>
    SeparableSolver<dim>::~SeparableSolver()
    {
      free();
    }


    template <int dim>
    void
    SeparableSolver<dim>::free()
    {
      if (forward_plan)
        fftw_destroy_plan(forward_plan);
      if (backward_plan)
        fftw_destroy_plan(backward_plan);
      if (buffer)
        fftw_free(buffer);
      if (column_forward)
        fftw_destroy_plan(column_forward);
      if (column_backward)
        fftw_destroy_plan(column_backward);
      if (columns)
        fftw_free(columns);
      forward_plan = backward_plan = nullptr;
      column_forward = column_backward = nullptr;
      buffer = columns = nullptr;
    }


    template <int dim>
    void
    SeparableSolver<dim>::reinit(const std::array<AxisOperator, dim> &axes,
                                 const unsigned int fftw_flags)
    {
      free();
      n_ranks          = 1;
      rank             = 0;
      ops              = axes;
      tridiagonal_axis = -1;
      n_total          = 1;
      scale            = 1;
      for (unsigned int a = 0; a < dim; ++a)
        {
          AssertThrow(ops[a].n > 0,
                      dealii::ExcMessage("empty axis in SeparableSolver"));
          n_total *= ops[a].n;
          if (ops[a].tridiagonal)
            {
              AssertThrow(tridiagonal_axis < 0,
                          dealii::ExcMessage(
                            "SeparableSolver: at most one tridiagonal axis"));
              tridiagonal_axis = a;
              AssertThrow(ops[a].diag.size() == ops[a].n,
                          dealii::ExcInternalError());
            }
          else
            {
              AssertThrow(ops[a].eigenvalues.size() == ops[a].n,
                          dealii::ExcInternalError());
              scale /= ops[a].normalization;
            }
        }
      buffer = fftw_alloc_real(n_total);
      std::memset(buffer, 0, n_total * sizeof(double));

      // Guru interface: transform the diagonalized axes, loop over the
      // tridiagonal one.
      std::vector<fftw_iodim>      dims, loops;
      std::vector<fftw_r2r_kind>   fwd, bwd;
      std::size_t                  stride = 1;
      std::array<std::size_t, dim> strides;
      for (unsigned int a = 0; a < dim; ++a)
        {
          strides[a] = stride;
          stride *= ops[a].n;
        }
      // FFTW wants the slowest axis first; our last axis is the slowest.
      for (int a = dim - 1; a >= 0; --a)
        {
          fftw_iodim d;
          d.n  = ops[a].n;
          d.is = d.os = strides[a];
          if (ops[a].tridiagonal)
            loops.push_back(d);
          else
            {
              dims.push_back(d);
              fwd.push_back(ops[a].forward);
              bwd.push_back(ops[a].backward);
            }
        }
      if (!dims.empty())
        {
          plan_in_place(dims,
                        loops,
                        fwd,
                        bwd,
                        buffer,
                        fftw_flags,
                        forward_plan,
                        backward_plan);
        }
      std::memset(buffer, 0, n_total * sizeof(double));
    }


    namespace
    {
      // Lines per call of thomas_lines() when the lines are neighbours.
      constexpr unsigned int thomas_block = 64;

      // Lines along the contiguous axis are swept thomas_block_strided at a
      // time: their recurrences are independent, so the divisions pipeline
      // instead of waiting on each other (one line alone is latency-bound).
      constexpr unsigned int thomas_block_strided = 8;

      // Thomas algorithm for (a - b shift[i]) x - b T x = scale * x along the
      // w <= thomas_block lines x + i ls, i < w, each along stride s, swept
      // together: with ls = 1 the accesses are contiguous across the lines
      // instead of one cache line per value.
      inline void
      thomas_lines(double              *x,
                   const std::size_t    s,
                   const std::size_t    ls,
                   const unsigned int   w,
                   const AxisOperator  &op,
                   const double         a,
                   const double         b,
                   const double        *shift,
                   const double         scale,
                   std::vector<double> &cv,
                   std::vector<double> &dv)
      {
        constexpr unsigned int W  = thomas_block;
        const unsigned int     nt = op.n;
        if (cv.size() < std::size_t(nt) * W)
          {
            cv.resize(std::size_t(nt) * W);
            dv.resize(std::size_t(nt) * W);
          }
        double *c = cv.data(), *d = dv.data();
        for (unsigned int i = 0; i < w; ++i)
          {
            const double diag0 = a - b * (shift[i] + op.diag[0]);
            c[i]               = (nt > 1 ? -b * op.upper[0] / diag0 : 0.0);
            d[i]               = x[i * ls] * scale / diag0;
          }
        for (unsigned int q = 1; q < nt; ++q)
          {
            const double  lo = -b * op.lower[q];
            const double *xq = x + q * s;
            double       *cq = c + q * W, *dq = d + q * W;
            const double *cp = cq - W, *dp = dq - W;
            for (unsigned int i = 0; i < w; ++i)
              {
                const double den = a - b * (shift[i] + op.diag[q]) - lo * cp[i];
                cq[i]            = (q + 1 < nt ? -b * op.upper[q] / den : 0.0);
                dq[i]            = (xq[i * ls] * scale - lo * dp[i]) / den;
              }
          }
        for (unsigned int i = 0; i < w; ++i)
          x[(nt - 1) * s + i * ls] = d[(nt - 1) * W + i];
        for (int q = int(nt) - 2; q >= 0; --q)
          for (unsigned int i = 0; i < w; ++i)
            x[q * s + i * ls] =
              d[q * W + i] - c[q * W + i] * x[(q + 1) * s + i * ls];
      }

      // Calls f(k, c, d) for k in [0, n): on up to n_threads threads (deal.II's
      // task scheduler) when n_threads > 1, c and d being the calling
      // thread's Thomas scratch vectors.
      template <typename F>
      void
      for_line_blocks(
        const std::size_t  n,
        const unsigned int n_threads,
        dealii::Threads::ThreadLocalStorage<
          std::pair<std::vector<double>, std::vector<double>>> &scratch,
        const F                                                &f)
      {
        auto run = [&](const std::size_t k0, const std::size_t k1) {
          auto &s = scratch.get();
          for (std::size_t k = k0; k < k1; ++k)
            f(k, s.first, s.second);
        };
        if (n_threads <= 1 || n < 2)
          run(0, n);
        else
          dealii::parallel::apply_to_subranges(std::size_t(0), n, run, 1);
      }
    } // namespace


    template <int dim>
    void
    SeparableSolver<dim>::set_threads(const unsigned int n)
    {
      n_threads = std::max(1u, n);
    }


    template <int dim>
    void
    SeparableSolver<dim>::reinit(const std::array<AxisOperator, dim> &axes,
                                 const unsigned int fftw_flags,
                                 const MPI_Comm     comm,
                                 const unsigned int local_begin,
                                 const unsigned int local_size)
    {
      int size = 1;
      MPI_Comm_size(comm, &size);
      if (size == 1)
        {
          reinit(axes, fftw_flags);
          return;
        }
      free();
      mpi_comm = comm;
      n_ranks  = size;
      MPI_Comm_rank(comm, &rank);
      ops              = axes;
      tridiagonal_axis = -1;
      scale            = 1;
      n_columns        = 1;
      for (unsigned int a = 0; a < dim; ++a)
        {
          AssertThrow(ops[a].n > 0,
                      dealii::ExcMessage("empty axis in SeparableSolver"));
          if (a + 1 < dim)
            n_columns *= ops[a].n;
          if (ops[a].tridiagonal)
            {
              AssertThrow(tridiagonal_axis < 0,
                          dealii::ExcMessage(
                            "SeparableSolver: at most one tridiagonal axis"));
              tridiagonal_axis = a;
            }
          else
            scale /= ops[a].normalization;
        }
      row_begin.resize(n_ranks);
      row_size.resize(n_ranks);
      const int rb = local_begin, rs = local_size;
      MPI_Allgather(&rb, 1, MPI_INT, row_begin.data(), 1, MPI_INT, comm);
      MPI_Allgather(&rs, 1, MPI_INT, row_size.data(), 1, MPI_INT, comm);
      col_begin.resize(n_ranks);
      col_size.resize(n_ranks);
      const std::size_t block = (n_columns + n_ranks - 1) / n_ranks;
      for (int r = 0; r < n_ranks; ++r)
        {
          col_begin[r] = std::min(n_columns, r * block);
          col_size[r]  = std::min(n_columns, (r + 1) * block) - col_begin[r];
        }
      const std::size_t n_last = ops[dim - 1].n;
      n_total                  = n_columns * local_size;
      buffer = fftw_alloc_real(std::max<std::size_t>(n_total, 1));
      columns =
        fftw_alloc_real(std::max<std::size_t>(col_size[rank] * n_last, 1));

      // Slab plan: the transformed axes among the first dim-1, looping over the
      // rest.
      std::vector<fftw_iodim>    dims, loops;
      std::vector<fftw_r2r_kind> fwd, bwd;
      std::size_t                stride = 1;
      for (unsigned int a = 0; a + 1 < dim; ++a)
        {
          fftw_iodim d;
          d.n  = ops[a].n;
          d.is = d.os = stride;
          stride *= ops[a].n;
          if (ops[a].tridiagonal)
            loops.push_back(d);
          else
            {
              dims.insert(dims.begin(), d);
              fwd.insert(fwd.begin(), ops[a].forward);
              bwd.insert(bwd.begin(), ops[a].backward);
            }
        }
      fftw_iodim last;
      last.n  = local_size;
      last.is = last.os = n_columns;
      loops.push_back(last);
      if (!dims.empty() && local_size > 0)
        {
          plan_in_place(dims,
                        loops,
                        fwd,
                        bwd,
                        buffer,
                        fftw_flags,
                        forward_plan,
                        backward_plan);
        }
      // Column plan: the last axis, contiguous over the columns of this rank.
      if (!ops[dim - 1].tridiagonal && col_size[rank] > 0)
        {
          fftw_iodim d, l;
          d.n  = n_last;
          d.is = d.os = col_size[rank];
          l.n         = col_size[rank];
          l.is = l.os    = 1;
          column_forward = fftw_plan_guru_r2r(
            1, &d, 1, &l, columns, columns, &ops[dim - 1].forward, fftw_flags);
          column_backward = fftw_plan_guru_r2r(
            1, &d, 1, &l, columns, columns, &ops[dim - 1].backward, fftw_flags);
          AssertThrow(column_forward && column_backward,
                      dealii::ExcMessage(
                        "FFTW could not plan the separable solver"));
        }
      std::memset(buffer,
                  0,
                  std::max<std::size_t>(n_total, 1) * sizeof(double));
      unsigned int nmax = 1;
      for (unsigned int a = 0; a < dim; ++a)
        nmax = std::max(nmax, ops[a].n);

      // All-to-all layouts: slabs (rows of the last axis) <-> column chunks.
      counts_a.resize(n_ranks);
      displs_a.resize(n_ranks);
      counts_b.resize(n_ranks);
      displs_b.resize(n_ranks);
      int off = 0;
      for (int r = 0; r < n_ranks; ++r)
        {
          counts_a[r] =
            local_size * col_size[r]; // my rows, r's columns (packed)
          displs_a[r] = off;
          off += counts_a[r];
          counts_b[r] =
            row_size[r] * col_size[rank]; // r's rows, my columns (contiguous)
          displs_b[r] = row_begin[r] * col_size[rank];
        }
      pack.resize(std::max(off, 1));
    }


    template <int dim>
    void
    SeparableSolver<dim>::transpose_to_columns()
    {
      const int rows = row_size[rank];
      for (int r = 0; r < n_ranks; ++r)
        {
          double *p = pack.data() + displs_a[r];
          for (int k = 0; k < rows; ++k)
            for (int j = 0; j < col_size[r]; ++j)
              *p++ = buffer[col_begin[r] + j + n_columns * k];
        }
      MPI_Alltoallv(pack.data(),
                    counts_a.data(),
                    displs_a.data(),
                    MPI_DOUBLE,
                    columns,
                    counts_b.data(),
                    displs_b.data(),
                    MPI_DOUBLE,
                    mpi_comm);
    }


    template <int dim>
    void
    SeparableSolver<dim>::transpose_to_slabs()
    {
      MPI_Alltoallv(columns,
                    counts_b.data(),
                    displs_b.data(),
                    MPI_DOUBLE,
                    pack.data(),
                    counts_a.data(),
                    displs_a.data(),
                    MPI_DOUBLE,
                    mpi_comm);
      const int rows = row_size[rank];
      for (int r = 0; r < n_ranks; ++r)
        {
          const double *p = pack.data() + displs_a[r];
          for (int k = 0; k < rows; ++k)
            for (int j = 0; j < col_size[r]; ++j)
              buffer[col_begin[r] + j + n_columns * k] = *p++;
        }
    }


    template <int dim>
    void
    SeparableSolver<dim>::solve_distributed(const double a, const double b)
    {
      const unsigned int  L      = dim - 1;
      const AxisOperator &olast  = ops[L];
      const std::size_t   n_last = olast.n;
      const int           nc     = col_size[rank];
      // Eigenvalue sum of the first dim-1 axes (except the tridiagonal one) of
      // global column J.
      auto column_shift = [&](std::size_t J, const int skip) {
        double s = 0;
        for (unsigned int d = 0; d < L; ++d)
          {
            const std::size_t i = J % ops[d].n;
            J /= ops[d].n;
            if (int(d) != skip)
              s += ops[d].eigenvalues[i];
          }
        return s;
      };

      if (forward_plan)
        fftw_execute(forward_plan);
      transpose_to_columns();
      if (column_forward)
        fftw_execute(column_forward);
      if (tridiagonal_axis < 0 || tridiagonal_axis == int(L))
        {
          if (tridiagonal_axis < 0)
            for (int j = 0; j < nc; ++j)
              {
                const double shift = column_shift(col_begin[rank] + j, -1);
                for (std::size_t k = 0; k < n_last; ++k)
                  {
                    const double den = a - b * (shift + olast.eigenvalues[k]);
                    double      &x   = columns[j + nc * k];
                    x                = (den != 0.0 ? x * scale / den : 0.0);
                  }
              }
          else
            {
              // Neighbouring columns are neighbouring lines along the last
              // axis.
              constexpr unsigned int W = thomas_block;
              for_line_blocks(
                (nc + W - 1) / W,
                n_threads,
                thomas_scratch,
                [&](const std::size_t blk, auto &cv, auto &dv) {
                  const int          j0 = blk * W;
                  const unsigned int w  = std::min<int>(W, nc - j0);
                  double             shift[W];
                  for (unsigned int i = 0; i < w; ++i)
                    shift[i] = column_shift(col_begin[rank] + j0 + i, -1);
                  thomas_lines(
                    columns + j0, nc, 1, w, olast, a, b, shift, scale, cv, dv);
                });
            }
          if (column_backward)
            fftw_execute(column_backward);
          transpose_to_slabs();
        }
      else
        {
          // Tridiagonal axis t among the local ones: back to slabs, last axis
          // now spectral.
          transpose_to_slabs();
          const unsigned int t      = tridiagonal_axis;
          std::size_t        stride = 1;
          for (unsigned int d = 0; d < t; ++d)
            stride *= ops[d].n;
          // Lines along t start at J = i + stride n_t o (i < stride): blocks
          // of neighbours in i. Along x (stride 1) every line starts at a
          // multiple of n_t: blocks of consecutive lines.
          const int              rows  = row_size[rank];
          const std::size_t      block = stride * ops[t].n;
          constexpr unsigned int W     = thomas_block;
          if (stride == 1)
            {
              const std::size_t per_row = n_columns / block,
                                n_lines = per_row * rows;
              constexpr unsigned int Ws = thomas_block_strided;
              for_line_blocks(
                (n_lines + Ws - 1) / Ws,
                n_threads,
                thomas_scratch,
                [&](const std::size_t blk, auto &cv, auto &dv) {
                  const std::size_t  g0 = blk * Ws;
                  const unsigned int w =
                    std::min<std::size_t>(Ws, n_lines - g0);
                  double shift[Ws];
                  for (unsigned int i = 0; i < w; ++i)
                    shift[i] =
                      column_shift(((g0 + i) % per_row) * block, t) +
                      olast.eigenvalues[row_begin[rank] + (g0 + i) / per_row];
                  thomas_lines(buffer + g0 * block,
                               1,
                               block,
                               w,
                               ops[t],
                               a,
                               b,
                               shift,
                               scale,
                               cv,
                               dv);
                });
            }
          else
            {
              // Blocks (i0, J0, k), i0 fastest.
              const std::size_t nb_i = (stride + W - 1) / W,
                                nb_J = n_columns / block;
              for_line_blocks(nb_i * nb_J * rows,
                              n_threads,
                              thomas_scratch,
                              [&](const std::size_t blk, auto &cv, auto &dv) {
                                const std::size_t i0 = (blk % nb_i) * W;
                                const std::size_t J0 =
                                  ((blk / nb_i) % nb_J) * block;
                                const int          k = blk / (nb_i * nb_J);
                                const unsigned int w =
                                  std::min<std::size_t>(W, stride - i0);
                                double shift[W];
                                for (unsigned int i = 0; i < w; ++i)
                                  shift[i] =
                                    column_shift(J0 + i0 + i, t) +
                                    olast.eigenvalues[row_begin[rank] + k];
                                thomas_lines(buffer + J0 + i0 + n_columns * k,
                                             stride,
                                             1,
                                             w,
                                             ops[t],
                                             a,
                                             b,
                                             shift,
                                             scale,
                                             cv,
                                             dv);
                              });
            }
          transpose_to_columns();
          if (column_backward)
            fftw_execute(column_backward);
          transpose_to_slabs();
        }
      if (backward_plan)
        fftw_execute(backward_plan);
    }


    template <int dim>
    void
    SeparableSolver<dim>::solve(const double a, const double b)
    {
      if (n_ranks > 1)
        {
          solve_distributed(a, b);
          return;
        }
      if (forward_plan)
        fftw_execute(forward_plan);

      // Pad to three axes so one loop nest serves 2D and 3D.
      std::array<unsigned int, 3>   n{{1, 1, 1}};
      std::array<const double *, 3> lam;
      static const double           zero = 0;
      for (unsigned int d = 0; d < 3; ++d)
        lam[d] = &zero;
      for (unsigned int d = 0; d < dim; ++d)
        {
          n[d]   = ops[d].n;
          lam[d] = (ops[d].tridiagonal ? nullptr : ops[d].eigenvalues.data());
        }

      if (tridiagonal_axis < 0)
        {
          // Rows along x, one per (j, k).
          for_line_blocks(std::size_t(n[1]) * n[2],
                          n_threads,
                          thomas_scratch,
                          [&](const std::size_t r, auto &, auto &) {
                            const unsigned int j = r % n[1], k = r / n[1];
                            const double       ljk =
                              (dim == 3 ? lam[2][k] : 0.0) + lam[1][j];
                            double *x = buffer + r * n[0];
                            for (unsigned int i = 0; i < n[0]; ++i)
                              {
                                const double den = a - b * (ljk + lam[0][i]);
                                x[i] = (den != 0.0 ? x[i] * scale / den : 0.0);
                              }
                          });
        }
      else
        {
          // Thomas algorithm along the tridiagonal axis t for every line.
          const unsigned int         t  = tridiagonal_axis;
          const AxisOperator        &op = ops[t];
          std::array<std::size_t, 3> stride{{1, 1, 1}};
          stride[0]                     = 1;
          stride[1]                     = n[0];
          stride[2]                     = std::size_t(n[0]) * n[1];
          std::array<unsigned int, 3> m = n;
          m[t]                          = 1;
          if (t == 0)
            {
              // Lines along x start at multiples of n_x: blocks of
              // consecutive lines.
              constexpr unsigned int W       = thomas_block_strided;
              const std::size_t      n_lines = std::size_t(m[1]) * m[2];
              for_line_blocks((n_lines + W - 1) / W,
                              n_threads,
                              thomas_scratch,
                              [&](const std::size_t blk, auto &cv, auto &dv) {
                                const std::size_t  g0 = blk * W;
                                const unsigned int w =
                                  std::min<std::size_t>(W, n_lines - g0);
                                double shift[W];
                                for (unsigned int i = 0; i < w; ++i)
                                  shift[i] = lam[1][(g0 + i) % m[1]] +
                                             lam[2][(g0 + i) / m[1]];
                                thomas_lines(buffer + g0 * stride[1],
                                             1,
                                             stride[1],
                                             w,
                                             op,
                                             a,
                                             b,
                                             shift,
                                             scale,
                                             cv,
                                             dv);
                              });
            }
          else
            {
              // Lines along y or z: blocks of neighbours along x, (i0, j, k)
              // with i0 fastest.
              constexpr unsigned int W    = thomas_block;
              const std::size_t      nb_i = (n[0] + W - 1) / W;
              for_line_blocks(nb_i * m[1] * m[2],
                              n_threads,
                              thomas_scratch,
                              [&](const std::size_t blk, auto &cv, auto &dv) {
                                const unsigned int i0 = (blk % nb_i) * W;
                                const unsigned int j  = (blk / nb_i) % m[1];
                                const unsigned int k  = blk / (nb_i * m[1]);
                                const unsigned int w  = std::min(W, n[0] - i0);
                                const std::array<unsigned int, 3> l{{i0, j, k}};
                                // Eigenvalue of the axis that is neither x nor
                                // t.
                                double other = 0;
                                for (unsigned int d = 1; d < dim; ++d)
                                  if (d != t)
                                    other += lam[d][l[d]];
                                double shift[W];
                                for (unsigned int i = 0; i < w; ++i)
                                  shift[i] = lam[0][i0 + i] + other;
                                thomas_lines(buffer + i0 + j * stride[1] +
                                               k * stride[2],
                                             stride[t],
                                             1,
                                             w,
                                             op,
                                             a,
                                             b,
                                             shift,
                                             scale,
                                             cv,
                                             dv);
                              });
            }
        }

      if (backward_plan)
        fftw_execute(backward_plan);
    }

    template <int dim>
    void
    SeparableSolver<dim>::transforms_only()
    {
      if (n_ranks == 1)
        {
          if (forward_plan)
            fftw_execute(forward_plan);
          if (backward_plan)
            fftw_execute(backward_plan);
          return;
        }
      // The same sequence as solve_distributed().
      if (forward_plan)
        fftw_execute(forward_plan);
      transpose_to_columns();
      if (column_forward)
        fftw_execute(column_forward);
      if (tridiagonal_axis >= 0 && tridiagonal_axis < dim - 1)
        {
          transpose_to_slabs();
          transpose_to_columns();
        }
      if (column_backward)
        fftw_execute(column_backward);
      transpose_to_slabs();
      if (backward_plan)
        fftw_execute(backward_plan);
    }


    template <int dim>
    std::size_t
    SeparableSolver<dim>::memory_consumption() const
    {
      std::size_t n = (buffer ? n_total : 0) + pack.capacity();
      // The Thomas scratch, two vectors per thread, at most thomas_block
      // lines each.
      if (tridiagonal_axis >= 0)
        n +=
          2 * std::size_t(n_threads) * ops[tridiagonal_axis].n * thomas_block;
      if (columns)
        n += std::max<std::size_t>(col_size[rank] * ops[dim - 1].n, 1);
      for (const AxisOperator &op : ops)
        n += op.eigenvalues.capacity() + op.lower.capacity() +
             op.diag.capacity() + op.upper.capacity();
      return n * sizeof(double);
    }


    AxisDiscretization
    second_difference(const unsigned int n,
                      const AxisEnd      low,
                      const AxisEnd      high,
                      const bool         face,
                      const bool         tridiagonal,
                      const bool         quadratic,
                      const double       h)
    {
      AxisDiscretization s;
      AxisOperator      &op  = s.op;
      const double       ih2 = 1.0 / (h * h);
      const double       pi  = M_PI;
      auto               eig = [&](const unsigned int m, const auto &theta) {
        op.n = m;
        op.eigenvalues.resize(m);
        for (unsigned int k = 0; k < m; ++k)
          op.eigenvalues[k] = -(2.0 - 2.0 * std::cos(theta(k))) * ih2;
      };
      if (low == AxisEnd::periodic)
        {
          eig(n, [&](unsigned int k) { return 2 * pi * k / n; });
          op.forward       = FFTW_R2HC;
          op.backward      = FFTW_HC2R;
          op.normalization = n;
          s.begin          = 0;
          s.end            = n;
          return s;
        }
      const bool lD    = (low == AxisEnd::dirichlet),
                 hD    = (high == AxisEnd::dirichlet);
      op.normalization = 2.0 * n;
      if (face)
        {
          // Vertex-centred along the axis: Dirichlet faces are not unknowns.
          if (lD && hD)
            {
              eig(n - 1, [&](unsigned int k) { return pi * (k + 1.0) / n; });
              op.forward = op.backward = FFTW_RODFT00;
              s.begin = 1, s.end = n;
            }
          else if (lD && !hD)
            {
              eig(n, [&](unsigned int k) { return pi * (k + 0.5) / n; });
              op.forward = FFTW_RODFT01, op.backward = FFTW_RODFT10;
              s.begin = 1, s.end = n + 1;
            }
          else if (!lD && hD)
            {
              eig(n, [&](unsigned int k) { return pi * (k + 0.5) / n; });
              op.forward = FFTW_REDFT01, op.backward = FFTW_REDFT10;
              s.begin = 0, s.end = n;
            }
          else
            {
              eig(n + 1, [&](unsigned int k) { return pi * double(k) / n; });
              op.forward = op.backward = FFTW_REDFT00;
              s.begin = 0, s.end = n + 1;
            }
          return s;
        }
      s.begin = 0;
      s.end   = n;
      if (tridiagonal)
        {
          // Cell-centred, quadratic (or linear) wall closure: not a trig
          // eigenbasis, so this axis is solved by the Thomas algorithm.
          op.tridiagonal = true;
          op.n           = n;
          op.lower.assign(n, ih2);
          op.upper.assign(n, ih2);
          op.diag.assign(n, -2 * ih2);
          const double dq = quadratic ? -4.0 : -3.0,
                       oq = quadratic ? 4.0 / 3.0 : 1.0;
          op.diag[0]      = (lD ? dq : -1.0) * ih2;
          op.upper[0]     = (lD ? oq : 1.0) * ih2;
          op.diag[n - 1]  = (hD ? dq : -1.0) * ih2;
          op.lower[n - 1] = (hD ? oq : 1.0) * ih2;
          op.lower[0]     = 0;
          op.upper[n - 1] = 0;
          return s;
        }
      if (lD && hD)
        {
          eig(n, [&](unsigned int k) { return pi * (k + 1.0) / n; });
          op.forward = FFTW_RODFT10, op.backward = FFTW_RODFT01;
        }
      else if (lD && !hD)
        {
          eig(n, [&](unsigned int k) { return pi * (k + 0.5) / n; });
          op.forward = op.backward = FFTW_RODFT11;
        }
      else if (!lD && hD)
        {
          eig(n, [&](unsigned int k) { return pi * (k + 0.5) / n; });
          op.forward = op.backward = FFTW_REDFT11;
        }
      else
        {
          eig(n, [&](unsigned int k) { return pi * double(k) / n; });
          op.forward = FFTW_REDFT10, op.backward = FFTW_REDFT01;
        }
      return s;
    }


    template class SeparableSolver<2>;
    template class SeparableSolver<3>;
  } // namespace Fluid
} // namespace fdas

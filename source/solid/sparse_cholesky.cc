#include <deal.II/lac/trilinos_index_access.h>

#include <fdas/solid/sparse_cholesky.h>

#include <Epetra_CrsMatrix.h>
#include <algorithm>
#include <cholmod.h>
#include <utility>
#include <vector>

namespace fdas
{
  namespace Solid
  {
    using namespace dealii;

    struct SparseCholesky::Data
    {
      cholmod_common  common;
      cholmod_sparse *matrix = nullptr;
      cholmod_factor *factor = nullptr;
      cholmod_dense  *rhs = nullptr, *solution = nullptr, *work_y = nullptr,
                    *work_e = nullptr;
      bool factorized       = false;
      // For each stored entry of the Trilinos matrix (row by row, in the
      // order of its row views) its place in the CHOLMOD values, or -1 for
      // the strict upper triangle, which CHOLMOD does not read.
      std::vector<SuiteSparse_long> destination;
      std::size_t                   n_rows = 0, n_stored = 0;
    };


    SparseCholesky::SparseCholesky()
      : data(std::make_unique<Data>())
    {
      cholmod_l_start(&data->common);
      // A failed factorization only has to say so: the caller falls back to
      // LU.
      data->common.quick_return_if_not_posdef = 1;
      data->common.print                      = 0;
      // The analysis is done once per pattern: try the three orderings and
      // keep the one with the least fill (on the undulating plate 84 x 3 x 21
      // nested dissection needs 40 % fewer flops than AMD).
      data->common.nmethods           = 3;
      data->common.method[0].ordering = CHOLMOD_AMD;
      data->common.method[1].ordering = CHOLMOD_METIS;
      data->common.method[2].ordering = CHOLMOD_NESDIS;
      data->common.supernodal         = CHOLMOD_SUPERNODAL;
    }


    SparseCholesky::~SparseCholesky()
    {
      clear();
      cholmod_l_finish(&data->common);
    }


    void
    SparseCholesky::clear()
    {
      cholmod_common *c = &data->common;
      for (cholmod_dense **d :
           {&data->rhs, &data->solution, &data->work_y, &data->work_e})
        if (*d)
          cholmod_l_free_dense(d, c);
      if (data->factor)
        cholmod_l_free_factor(&data->factor, c);
      if (data->matrix)
        cholmod_l_free_sparse(&data->matrix, c);
      cholmod_l_free_work(c);
      data->factorized = false;
      data->destination.clear();
      data->destination.shrink_to_fit();
      data->n_rows = data->n_stored = 0;
    }


    void
    SparseCholesky::analyze(const TrilinosWrappers::SparseMatrix &A)
    {
      cholmod_common         *c = &data->common;
      const Epetra_CrsMatrix &M = A.trilinos_matrix();
      const std::size_t       n = M.NumMyRows();
      if (data->factor)
        cholmod_l_free_factor(&data->factor, c);
      if (data->matrix)
        cholmod_l_free_sparse(&data->matrix, c);

      // Lower triangle in compressed columns: row r of the (symmetric)
      // Trilinos matrix, entries in columns >= r, is column r of it.
      std::vector<std::vector<std::pair<SuiteSparse_long, std::size_t>>>
                  columns(n);
      std::size_t flat = 0;
      for (std::size_t r = 0; r < n; ++r)
        {
          int     n_entries;
          double *values;
          int    *indices;
          M.ExtractMyRowView(r, n_entries, values, indices);
          const auto row = TrilinosWrappers::global_row_index(M, r);
          for (int k = 0; k < n_entries; ++k, ++flat)
            {
              const auto col =
                TrilinosWrappers::global_column_index(M, indices[k]);
              if (col >= row)
                columns[row].emplace_back(col, flat);
            }
        }
      std::size_t n_lower = 0;
      for (const auto &col : columns)
        n_lower += col.size();
      data->matrix = cholmod_l_allocate_sparse(n,
                                               n,
                                               n_lower,
                                               /*sorted=*/1,
                                               /*packed=*/1,
                                               /*stype=*/-1,
                                               CHOLMOD_REAL,
                                               c);
      auto *p      = static_cast<SuiteSparse_long *>(data->matrix->p);
      auto *i      = static_cast<SuiteSparse_long *>(data->matrix->i);
      data->destination.assign(flat, -1);
      SuiteSparse_long position = 0;
      for (std::size_t j = 0; j < n; ++j)
        {
          p[j] = position;
          std::sort(columns[j].begin(), columns[j].end());
          for (const auto &[row, source] : columns[j])
            {
              i[position]               = row;
              data->destination[source] = position++;
            }
        }
      p[n]           = position;
      data->n_rows   = n;
      data->n_stored = flat;
      data->factor   = cholmod_l_analyze(data->matrix, c);
      AssertThrow(data->factor != nullptr && c->status >= CHOLMOD_OK,
                  ExcMessage("CHOLMOD could not analyze the solid's tangent "
                             "(status " +
                             std::to_string(c->status) + ")"));
    }


    bool
    SparseCholesky::factorize(const TrilinosWrappers::SparseMatrix &A)
    {
      const Epetra_CrsMatrix &M = A.trilinos_matrix();
      if (data->factor == nullptr ||
          data->n_rows != static_cast<std::size_t>(M.NumMyRows()) ||
          data->n_stored != static_cast<std::size_t>(M.NumMyNonzeros()))
        analyze(A);

      auto       *x    = static_cast<double *>(data->matrix->x);
      std::size_t flat = 0;
      for (int r = 0; r < M.NumMyRows(); ++r)
        {
          int     n_entries;
          double *values;
          int    *indices;
          M.ExtractMyRowView(r, n_entries, values, indices);
          for (int k = 0; k < n_entries; ++k, ++flat)
            if (data->destination[flat] >= 0)
              x[data->destination[flat]] = values[k];
        }
      cholmod_common *c = &data->common;
      cholmod_l_factorize(data->matrix, data->factor, c);
      data->factorized = (c->status == CHOLMOD_OK);
      return data->factorized;
    }


    void
    SparseCholesky::solve(TrilinosWrappers::MPI::Vector       &x,
                          const TrilinosWrappers::MPI::Vector &b)
    {
      AssertThrow(data->factorized,
                  ExcMessage("SparseCholesky::solve() without a factor"));
      AssertDimension(b.locally_owned_size(), data->n_rows);
      cholmod_common *c = &data->common;
      if (data->rhs == nullptr)
        data->rhs = cholmod_l_allocate_dense(
          data->n_rows, 1, data->n_rows, CHOLMOD_REAL, c);
      // One rank owns every entry, in order.
      std::copy(b.begin(), b.end(), static_cast<double *>(data->rhs->x));
      // solve2 keeps its result and workspace between calls: no allocation.
      cholmod_l_solve2(CHOLMOD_A,
                       data->factor,
                       data->rhs,
                       nullptr,
                       &data->solution,
                       nullptr,
                       &data->work_y,
                       &data->work_e,
                       c);
      const auto *s = static_cast<const double *>(data->solution->x);
      std::copy(s, s + data->n_rows, x.begin());
    }


    double
    SparseCholesky::factor_nonzeros() const
    {
      return data->common.lnz;
    }
  } // namespace Solid
} // namespace fdas

#include <deal.II/lac/trilinos_index_access.h>

#include <fdas/core/input_error.h>
#include <fdas/solid/sparse_lu.h>

#include <Epetra_CrsMatrix.h>
#include <algorithm>
#include <umfpack.h>
#include <utility>
#include <vector>

namespace fdas
{
  namespace Solid
  {
    using namespace dealii;

    struct SparseLU::Data
    {
      double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
      void  *symbolic = nullptr, *numeric = nullptr;
      // Row r of the Trilinos matrix, sorted by column, is column r of
      // UMFPACK's matrix: UMFPACK factors A^T, and solve() asks for A x = b.
      std::vector<SuiteSparse_long> starts, columns;
      std::vector<double>           values, rhs, solution;
      // For each stored entry of the Trilinos matrix (row by row, in the
      // order of its row views) its place in 'values'.
      std::vector<SuiteSparse_long> destination;
      std::size_t                   n_rows          = 0;
      unsigned int                  n_analyses      = 0;
      double                        factor_nonzeros = 0;
    };


    SparseLU::SparseLU()
      : data(std::make_unique<Data>())
    {
      umfpack_dl_defaults(data->control);
      // The tangent is symmetric: AMD-type orderings of A + A^T with
      // diagonal pivots preferred. Chosen here, not by UMFPACK's automatic
      // choice, which looks for a zero-free diagonal in the values (the
      // analysis sees none; the unsymmetric strategy has 4 times the flops
      // on the jellyfish bell).
      data->control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
      // Once per pattern: try several of UMFPACK's orderings and keep the
      // one of least fill (on the bell METIS, 25 % fewer flops than AMD).
      data->control[UMFPACK_ORDERING] = UMFPACK_ORDERING_BEST;
      // No iterative refinement: Newton corrects the solve's round-off in
      // its next iteration anyway, and on the bell one refinement step made
      // each solve 5 times as expensive for the same Newton iterations
      // (doc/swimming_3d_performance.md).
      data->control[UMFPACK_IRSTEP] = 0;
    }


    SparseLU::~SparseLU()
    {
      if (data->numeric)
        umfpack_dl_free_numeric(&data->numeric);
      if (data->symbolic)
        umfpack_dl_free_symbolic(&data->symbolic);
    }


    void
    SparseLU::analyze(const TrilinosWrappers::SparseMatrix &A)
    {
      const Epetra_CrsMatrix &M = A.trilinos_matrix();
      const std::size_t       n = M.NumMyRows();
      if (data->numeric)
        umfpack_dl_free_numeric(&data->numeric);
      if (data->symbolic)
        umfpack_dl_free_symbolic(&data->symbolic);

      data->starts.assign(n + 1, 0);
      data->columns.resize(M.NumMyNonzeros());
      data->values.assign(M.NumMyNonzeros(), 0.);
      data->destination.resize(M.NumMyNonzeros());
      std::vector<std::pair<SuiteSparse_long, std::size_t>> row_entries;
      std::size_t                                           flat = 0;
      for (std::size_t r = 0; r < n; ++r)
        {
          int     n_entries;
          double *values;
          int    *indices;
          M.ExtractMyRowView(r, n_entries, values, indices);
          const auto row = TrilinosWrappers::global_row_index(M, r);
          AssertThrow(static_cast<std::size_t>(row) == r,
                      ExcMessage("SparseLU needs all rows on one rank"));
          row_entries.clear();
          for (int k = 0; k < n_entries; ++k)
            row_entries.emplace_back(
              TrilinosWrappers::global_column_index(M, indices[k]), flat + k);
          std::sort(row_entries.begin(), row_entries.end());
          SuiteSparse_long position = data->starts[r];
          for (const auto &[col, source] : row_entries)
            {
              data->columns[position]   = col;
              data->destination[source] = position++;
            }
          data->starts[r + 1] = position;
          flat += n_entries;
        }
      data->n_rows = n;
      data->rhs.resize(n);
      data->solution.resize(n);
    }


    void
    SparseLU::factorize(const TrilinosWrappers::SparseMatrix &A)
    {
      const Epetra_CrsMatrix &M = A.trilinos_matrix();
      bool                    same_pattern =
        !data->destination.empty() &&
        data->n_rows == static_cast<std::size_t>(M.NumMyRows()) &&
        data->columns.size() == static_cast<std::size_t>(M.NumMyNonzeros());
      // Copy the values; an entry that lands on another column means a new
      // pattern (checked in the same pass: one comparison per entry).
      for (int pass = same_pattern ? 0 : 1; pass < 2; ++pass)
        {
          if (pass == 1)
            analyze(A);
          std::size_t flat = 0;
          same_pattern     = true;
          for (int r = 0; r < M.NumMyRows() && same_pattern; ++r)
            {
              int     n_entries;
              double *values;
              int    *indices;
              M.ExtractMyRowView(r, n_entries, values, indices);
              for (int k = 0; k < n_entries; ++k, ++flat)
                {
                  const SuiteSparse_long p = data->destination[flat];
                  if (data->columns[p] !=
                      static_cast<SuiteSparse_long>(
                        TrilinosWrappers::global_column_index(M, indices[k])))
                    {
                      same_pattern = false;
                      break;
                    }
                  data->values[p] = values[k];
                }
            }
          if (same_pattern)
            break;
        }
      Assert(same_pattern, ExcInternalError());

      if (data->symbolic == nullptr)
        {
          // The pattern only (values would only enter the strategy choice,
          // made above): the analysis is the same for every matrix of the
          // pattern, and a resumed run factorizes as the uninterrupted one.
          const SuiteSparse_long sym_status =
            umfpack_dl_symbolic(data->n_rows,
                                data->n_rows,
                                data->starts.data(),
                                data->columns.data(),
                                nullptr,
                                &data->symbolic,
                                data->control,
                                data->info);
          AssertThrow(sym_status == UMFPACK_OK,
                      ExcMessage(
                        "UMFPACK could not analyze the solid's tangent "
                        "(umfpack_dl_symbolic status " +
                        std::to_string(sym_status) + ")"));
          ++data->n_analyses;
        }
      if (data->numeric)
        umfpack_dl_free_numeric(&data->numeric);
      const SuiteSparse_long status = umfpack_dl_numeric(data->starts.data(),
                                                         data->columns.data(),
                                                         data->values.data(),
                                                         data->symbolic,
                                                         &data->numeric,
                                                         data->control,
                                                         data->info);
      data->factor_nonzeros = data->info[UMFPACK_LNZ] + data->info[UMFPACK_UNZ];
      // A numerical failure (Newton reports it with its step and time).
      if (status == UMFPACK_WARNING_singular_matrix)
        throw NumericalError(
          0,
          0,
          "the solid's tangent is singular (UMFPACK found a zero pivot): "
          "check that the body is held (a Dirichlet boundary or a mass "
          "term) and that no element is inverted, or shorten the time step");
      AssertThrow(status == UMFPACK_OK,
                  ExcMessage("UMFPACK could not factorize the solid's tangent "
                             "(umfpack_dl_numeric status " +
                             std::to_string(status) + ")"));
    }


    void
    SparseLU::solve(TrilinosWrappers::MPI::Vector       &x,
                    const TrilinosWrappers::MPI::Vector &b)
    {
      AssertThrow(data->numeric != nullptr,
                  ExcMessage("SparseLU::solve() without a factor"));
      AssertDimension(b.locally_owned_size(), data->n_rows);
      // One rank owns every entry, in order.
      std::copy(b.begin(), b.end(), data->rhs.begin());
      // UMFPACK holds A^T: its transposed solve is A x = b.
      const SuiteSparse_long status = umfpack_dl_solve(UMFPACK_At,
                                                       data->starts.data(),
                                                       data->columns.data(),
                                                       data->values.data(),
                                                       data->solution.data(),
                                                       data->rhs.data(),
                                                       data->numeric,
                                                       data->control,
                                                       data->info);
      AssertThrow(status == UMFPACK_OK,
                  ExcMessage("UMFPACK could not solve with the solid's "
                             "tangent (umfpack_dl_solve status " +
                             std::to_string(status) + ")"));
      std::copy(data->solution.begin(), data->solution.end(), x.begin());
    }


    unsigned int
    SparseLU::n_analyses() const
    {
      return data->n_analyses;
    }


    double
    SparseLU::factor_nonzeros() const
    {
      return data->factor_nonzeros;
    }
  } // namespace Solid
} // namespace fdas

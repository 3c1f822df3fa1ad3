#ifndef fdas_solid_sparse_lu_h
#define fdas_solid_sparse_lu_h

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>

namespace fdas
{
  namespace Solid
  {
    /**
     * Sparse LU factorization (UMFPACK's C API) of a square matrix held by one
     * rank, for tangents that are not positive definite. Unlike deal.II's
     * SparseDirectUMFPACK, the fill-reducing ordering and symbolic analysis
     * are computed for the first matrix and reused while the sparsity pattern
     * stays the same: a new tangent costs only the numeric factorization, and
     * solve() does no iterative refinement. The analysis reads the pattern
     * only (no values), so it is the same for any matrix of the pattern, and
     * a resumed run factorizes exactly as the uninterrupted one.
     */
    class SparseLU
    {
    public:
      /// UMFPACK's symmetric strategy, the best of its orderings, no
      /// iterative refinement.
      SparseLU();
      ~SparseLU();
      SparseLU(const SparseLU &) = delete;
      SparseLU &
      operator=(const SparseLU &) = delete;

      /// Factorizes @p A (all rows on this rank); throws if it is singular.
      void
      factorize(const dealii::TrilinosWrappers::SparseMatrix &A);

      /// x = A^-1 b with the last factor.
      void
      solve(dealii::TrilinosWrappers::MPI::Vector       &x,
            const dealii::TrilinosWrappers::MPI::Vector &b);

      /// Symbolic analyses so far (one per sparsity pattern).
      unsigned int
      n_analyses() const;

      /// Nonzeros of the factors L and U of the last factorization (0
      /// before).
      double
      factor_nonzeros() const;

    private:
      /// Copies the pattern of @p A (rows as the columns of UMFPACK's
      /// compressed-column matrix, i.e. A^T) and analyzes it.
      void
      analyze(const dealii::TrilinosWrappers::SparseMatrix &A);

      struct Data;
      std::unique_ptr<Data> data;
    };
  } // namespace Solid
} // namespace fdas

#endif

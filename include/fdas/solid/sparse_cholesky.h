#ifndef fdas_solid_sparse_cholesky_h
#define fdas_solid_sparse_cholesky_h

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>

namespace fdas
{
  namespace Solid
  {
    /**
     * Supernodal sparse Cholesky factorization (SuiteSparse CHOLMOD, which
     * deal.II's UMFPACK brings along) of a symmetric matrix held by one rank.
     * The fill-reducing ordering (the best of AMD, METIS and CHOLMOD's nested
     * dissection) and the symbolic analysis are computed for the first matrix
     * and reused while the sparsity pattern stays the same: a new tangent
     * costs only the numeric factorization. Only the lower triangle is read.
     */
    class SparseCholesky
    {
    public:
      SparseCholesky();
      ~SparseCholesky();
      SparseCholesky(const SparseCholesky &) = delete;
      SparseCholesky &
      operator=(const SparseCholesky &) = delete;

      /**
       * Factorizes @p A (all rows on this rank). Returns false, and keeps no
       * factor, if @p A is not positive definite.
       */
      bool
      factorize(const dealii::TrilinosWrappers::SparseMatrix &A);

      /// x = A^-1 b with the last factor.
      void
      solve(dealii::TrilinosWrappers::MPI::Vector       &x,
            const dealii::TrilinosWrappers::MPI::Vector &b);

      /// Nonzeros of the factor L (0 before the first analysis).
      double
      factor_nonzeros() const;

      /// Frees the factor, the analysis and the copy of the matrix (a
      /// solver that has switched to LU for good needs none of them); the
      /// next factorize() analyzes again.
      void
      clear();

    private:
      /// Builds the lower-triangle copy of the pattern of @p A and analyzes
      /// it.
      void
      analyze(const dealii::TrilinosWrappers::SparseMatrix &A);

      struct Data;
      std::unique_ptr<Data> data;
    };
  } // namespace Solid
} // namespace fdas

#endif

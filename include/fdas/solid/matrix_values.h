#ifndef fdas_solid_matrix_values_h
#define fdas_solid_matrix_values_h

#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <string>
#include <vector>

namespace fdas
{
  namespace Solid
  {
    /// The values of this rank's rows of @p A, row after row in the order of
    /// the matrix's storage (checkpoints, kept factorized tangents).
    std::vector<double>
    matrix_values(const dealii::TrilinosWrappers::SparseMatrix &A);

    /// Writes @p values (from matrix_values() of a matrix with the same
    /// sparsity) into @p A; a count that does not match is an error naming
    /// @p what.
    void
    set_matrix_values(dealii::TrilinosWrappers::SparseMatrix &A,
                      const std::vector<double>              &values,
                      const std::string                      &what);
  } // namespace Solid
} // namespace fdas

#endif

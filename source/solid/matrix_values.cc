#include <deal.II/base/exceptions.h>

#include <fdas/solid/matrix_values.h>

#include <algorithm>

namespace fdas
{
  namespace Solid
  {
    std::vector<double>
    matrix_values(const dealii::TrilinosWrappers::SparseMatrix &A)
    {
      const Epetra_CrsMatrix &E = A.trilinos_matrix();
      std::vector<double>     values;
      values.reserve(E.NumMyNonzeros());
      for (int row = 0; row < E.NumMyRows(); ++row)
        {
          int     n = 0;
          double *v = nullptr;
          int    *c = nullptr;
          E.ExtractMyRowView(row, n, v, c);
          values.insert(values.end(), v, v + n);
        }
      return values;
    }


    void
    set_matrix_values(dealii::TrilinosWrappers::SparseMatrix &A,
                      const std::vector<double>              &values,
                      const std::string                      &what)
    {
      const Epetra_CrsMatrix &E = A.trilinos_matrix();
      AssertThrow(values.size() == std::size_t(E.NumMyNonzeros()),
                  dealii::ExcMessage("checkpoint: " + what +
                                     " has another sparsity than the scene's"));
      std::size_t k = 0;
      for (int row = 0; row < E.NumMyRows(); ++row)
        {
          int     n = 0;
          double *v = nullptr;
          int    *c = nullptr;
          E.ExtractMyRowView(row, n, v, c);
          std::copy(values.begin() + k, values.begin() + k + n, v);
          k += n;
        }
    }
  } // namespace Solid
} // namespace fdas

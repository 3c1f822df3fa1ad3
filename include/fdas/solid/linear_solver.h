#ifndef fdas_solid_linear_solver_h
#define fdas_solid_linear_solver_h

#include <deal.II/base/parameter_handler.h>

#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <fdas/solid/sparse_cholesky.h>
#include <fdas/solid/sparse_lu.h>

#include <memory>
#include <string>
#include <vector>

namespace fdas
{
  namespace Solid
  {
    /**
     * The linear solver of the solid's Newton iterations: set_matrix() takes a
     * new tangent (factorizes it or builds the preconditioner), solve() may
     * then be called for several right-hand sides (modified Newton reuses
     * one tangent over iterations or steps).
     *   direct: on one rank a sparse Cholesky factorization (CHOLMOD,
     *     SparseCholesky: ordering and symbolic analysis once, about half the
     *     flops of LU and a several times faster back-substitution), UMFPACK
     *     LU (SparseLU, also with its analysis kept) for a tangent that is not
     *     positive definite and all later ones; Trilinos Amesos MUMPS on
     *     several ranks;
     *   cg-amg, gmres-amg: Trilinos CG / GMRES with ML algebraic multigrid
     *     (the rigid-body translations as near-null space);
     *   cg-jacobi: CG with the diagonal (enough where the rho_r/dt^2 mass term
     *     dominates the tangent);
     *   gmres-ilu: GMRES with Trilinos' incomplete LU.
     */
    class LinearSolver
    {
    public:
      /// Declares "Linear solver" and "Linear solver tolerance" in the current
      /// subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads them.
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /// The method's name.
      const std::string &
      method() const
      {
        return the_method;
      }

      /// Selects the method (a name of declare_parameters()' selection).
      void
      set_method(const std::string &name, const double tolerance = 1e-12);

      /// Keeps the near-null space @p constant_modes for AMG and notes
      /// whether @p comm has one rank.
      void
      initialize(const std::vector<std::vector<bool>> &constant_modes,
                 const MPI_Comm                        comm);

      /**
       * A new matrix (kept by reference): the next solve() factorizes it or
       * sets up the preconditioner (a tangent that no solve uses costs
       * nothing).
       */
      void
      set_matrix(const dealii::TrilinosWrappers::SparseMatrix &matrix);

      /// x = A^-1 b with the last matrix (x need not be zero).
      void
      solve(dealii::TrilinosWrappers::MPI::Vector       &x,
            const dealii::TrilinosWrappers::MPI::Vector &b);

      /// Wall time of set_matrix() calls and of solve() calls so far.
      double setup_time = 0, solve_time = 0;
      /// Number of Krylov iterations.
      unsigned int n_iterations = 0;
      /// 'direct' on one rank: factorizations by Cholesky and by LU.
      unsigned int n_cholesky = 0, n_lu = 0;

      /// The choice between Cholesky and LU (a checkpoint): a run that fell
      /// back to LU keeps LU when resumed. (The counters count this process's
      /// factorizations: a resumed run factorizes the restored tangent once
      /// more.)
      template <class Archive>
      void
      serialize(Archive &ar, const unsigned int)
      {
        ar &use_cholesky;
      }

    private:
      /// Factorizes the matrix or builds the preconditioner.
      void
      prepare();

      std::string                                   the_method = "direct";
      double                                        tolerance  = 1e-12;
      bool                                          serial     = true;
      const dealii::TrilinosWrappers::SparseMatrix *matrix     = nullptr;
      bool                                          prepared   = false;
      std::vector<std::vector<bool>>                modes;
      SparseCholesky                                cholesky;
      SparseLU                                      lu;
      // The last factorization was Cholesky's; false after a tangent that
      // was not positive definite, and from then on (LU for all later ones).
      bool                  use_cholesky = true, factor_is_cholesky = false;
      dealii::SolverControl direct_control{1, 0, false, false};
      std::unique_ptr<dealii::TrilinosWrappers::SolverDirect> amesos;
      std::unique_ptr<dealii::TrilinosWrappers::PreconditionBase>
        preconditioner;
    };
  } // namespace Solid
} // namespace fdas

#endif

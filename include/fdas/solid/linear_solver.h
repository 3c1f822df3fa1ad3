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
     *   gmres-ilu: GMRES with Trilinos' incomplete LU;
     *   lagged-direct: the factorization of 'direct' kept over later
     *     tangents as the preconditioner of a Krylov method (CG after a
     *     Cholesky factorization, GMRES otherwise); a tangent is factorized
     *     anew only when that Krylov solve needs more than 'Lagged
     *     factorization iterations' iterations. A tangent that changes a
     *     little from step to step then costs a few back-substitutions
     *     instead of a factorization.
     */
    class LinearSolver
    {
    public:
      /// Declares "Linear solver", "Linear solver tolerance" and "Lagged
      /// factorization iterations" in the current subsection.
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

      /// Selects the method (a name of declare_parameters()' selection) and,
      /// for 'lagged-direct', the Krylov iterations above which the tangent is
      /// factorized anew.
      void
      set_method(const std::string &name,
                 const double       tolerance      = 1e-12,
                 const unsigned int lag_iterations = 10);

      /// Whether the method factorizes ('direct', 'lagged-direct').
      bool
      is_direct() const
      {
        return the_method == "direct" || the_method == "lagged-direct";
      }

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
      /// 'lagged-direct': factorizations on several ranks (MUMPS), solves
      /// with the factor of the matrix itself and solves preconditioned by
      /// the factor of an earlier matrix.
      unsigned int n_mumps = 0, n_exact_solves = 0, n_lagged_solves = 0;

      /// The choice between Cholesky and LU (a checkpoint): a run that fell
      /// back to LU keeps LU when resumed. (The counters count this process's
      /// factorizations: a resumed run factorizes the restored tangent once
      /// more.)
      template <class Archive>
      void
      serialize(Archive &ar, const unsigned int)
      {
        ar &use_cholesky &prepared &factor_exists &factor_is_current;
      }

      /// 'lagged-direct' (a checkpoint): the values of the factorized matrix,
      /// which may be older than the current tangent (empty without a
      /// factor). The sparsity is the tangent's.
      std::vector<double>
      factored_values() const;

      /**
       * After load (serialize()) from a checkpoint: @p A is the restored
       * tangent (its values may be stale if Newton kept none). 'lagged-direct'
       * factorizes the matrix of @p A's sparsity with @p values
       * (factored_values() of the saved run), so that the resumed run is
       * preconditioned exactly as the uninterrupted one.
       */
      void
      restore(const dealii::TrilinosWrappers::SparseMatrix &A,
              const std::vector<double>                    &values);

    private:
      /// Factorizes the matrix or builds the preconditioner.
      void
      prepare();

      /// Factorizes @p A ('direct', 'lagged-direct').
      void
      factorize(const dealii::TrilinosWrappers::SparseMatrix &A);

      /// x = F^-1 b with the last factorization F.
      void
      apply_factor(dealii::TrilinosWrappers::MPI::Vector       &x,
                   const dealii::TrilinosWrappers::MPI::Vector &b);

      /// 'lagged-direct': Krylov iterations with the factor of an earlier
      /// matrix; returns false (x undefined) if they do not converge within
      /// twice the lag limit.
      bool
      lagged_solve(dealii::TrilinosWrappers::MPI::Vector       &x,
                   const dealii::TrilinosWrappers::MPI::Vector &b);

      std::string                                   the_method = "direct";
      double                                        tolerance  = 1e-12;
      bool                                          serial     = true;
      const dealii::TrilinosWrappers::SparseMatrix *matrix     = nullptr;
      bool                                          prepared   = false;
      unsigned int                                  lag_limit  = 10;
      // 'lagged-direct': a factor exists, and it is the factor of *matrix
      // (not of an earlier tangent); the values it was computed from.
      bool                factor_exists = false, factor_is_current = false;
      std::vector<double> factor_values;
      std::vector<std::vector<bool>> modes;
      SparseCholesky                 cholesky;
      SparseLU                       lu;
      // The last factorization was Cholesky's; false after a tangent that
      // was not positive definite, and from then on (LU for all later ones).
      bool                  use_cholesky = true, factor_is_cholesky = false;
      dealii::SolverControl direct_control{1, 0, false, false};
      std::unique_ptr<dealii::TrilinosWrappers::SolverDirect> amesos;
      // restore(): the matrix of the saved factor's values. MUMPS (through
      // Amesos) keeps a pointer to the matrix it factorized, so it lives
      // until the next factorization.
      std::unique_ptr<dealii::TrilinosWrappers::SparseMatrix> restored_matrix;
      std::unique_ptr<dealii::TrilinosWrappers::PreconditionBase>
        preconditioner;
    };
  } // namespace Solid
} // namespace fdas

#endif

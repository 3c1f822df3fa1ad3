#include <deal.II/base/timer.h>

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_solver.h>

#include <fdas/core/input_error.h>
#include <fdas/solid/linear_solver.h>
#include <fdas/solid/matrix_values.h>

#include <functional>
#include <iomanip>
#include <sstream>


namespace fdas
{
  namespace Solid
  {
    using namespace dealii;

    void
    LinearSolver::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry(
        "Linear solver",
        "direct",
        Patterns::Selection(
          "direct|lagged-direct|cg-amg|gmres-amg|cg-jacobi|gmres-ilu"),
        "direct: on one rank sparse Cholesky (CHOLMOD; ordering and "
        "symbolic analysis once per run), UMFPACK LU for a tangent that is "
        "not positive definite; Trilinos Amesos (MUMPS) on several ranks; "
        "cg-amg / gmres-amg: conjugate gradients / GMRES with Trilinos ML "
        "algebraic multigrid (cg needs a positive definite tangent); "
        "cg-jacobi: CG with the diagonal, enough where the rho_r/dt^2 mass "
        "term dominates; gmres-ilu: GMRES with Trilinos' incomplete LU; "
        "lagged-direct: the factorization of 'direct' kept over later "
        "tangents as the preconditioner of CG (after a Cholesky "
        "factorization) or GMRES, a tangent factorized anew only when that "
        "needs more than 'Lagged factorization iterations' iterations "
        "(for tangents that change little from step to step, e.g. a "
        "plate that needs a new tangent every step). "
        "doc/solid_linear_solver.md compares them.");
      prm.declare_entry(
        "Linear solver tolerance",
        "1e-12",
        Patterns::Double(0, 1),
        "Iterative solvers stop at this residual relative to the right-hand "
        "side (ignored by 'direct'; 'lagged-direct' with a factor of an "
        "earlier tangent).");
      prm.declare_entry(
        "Lagged factorization iterations",
        "10",
        Patterns::Integer(1, 1000),
        "'lagged-direct': a Krylov solve preconditioned by the factor of an "
        "earlier tangent that needs more iterations than this makes the "
        "next solve factorize the current tangent (one that does not "
        "converge in twice as many factorizes it at once).");
    }


    void
    LinearSolver::parse_parameters(ParameterHandler &prm)
    {
      set_method(prm.get("Linear solver"),
                 prm.get_double("Linear solver tolerance"),
                 prm.get_integer("Lagged factorization iterations"));
    }


    void
    LinearSolver::set_method(const std::string &name,
                             const double       tol,
                             const unsigned int lag_iterations)
    {
      the_method = name;
      tolerance  = tol;
      lag_limit  = lag_iterations;
    }


    void
    LinearSolver::initialize(
      const std::vector<std::vector<bool>> &constant_modes,
      const MPI_Comm                        comm)
    {
      serial = Utilities::MPI::n_mpi_processes(comm) == 1;
      modes  = constant_modes;
    }


    void
    LinearSolver::set_matrix(const TrilinosWrappers::SparseMatrix &A)
    {
      matrix   = &A;
      prepared = false;
    }


    void
    LinearSolver::factorize(const TrilinosWrappers::SparseMatrix &A)
    {
      if (serial)
        {
          factor_is_cholesky = use_cholesky && cholesky.factorize(A);
          if (factor_is_cholesky)
            ++n_cholesky;
          else
            {
              // Not positive definite (a buckling or strongly compressed
              // body): LU, for this tangent and all later ones, so CHOLMOD's
              // analysis and partial factor are of no more use.
              if (use_cholesky)
                cholesky.clear();
              use_cholesky = false;
              lu.factorize(A);
              ++n_lu;
            }
        }
      else
        {
          amesos = std::make_unique<TrilinosWrappers::SolverDirect>(
            direct_control,
            TrilinosWrappers::SolverDirect::AdditionalData(false,
                                                           "Amesos_Mumps"));
          amesos->initialize(A);
          ++n_mumps;
        }
      if (the_method == "lagged-direct")
        factor_values = matrix_values(A);
      // The factor of a restored checkpoint no longer needs its matrix (the
      // Amesos solver that held it is gone).
      if (restored_matrix && &A != restored_matrix.get())
        restored_matrix.reset();
      factor_exists     = true;
      factor_is_current = true;
    }


    void
    LinearSolver::apply_factor(TrilinosWrappers::MPI::Vector       &x,
                               const TrilinosWrappers::MPI::Vector &b)
    {
      if (serial && factor_is_cholesky)
        cholesky.solve(x, b);
      else if (serial)
        lu.solve(x, b);
      else
        amesos->solve(x, b);
    }


    void
    LinearSolver::prepare()
    {
      Timer                                 timer;
      const TrilinosWrappers::SparseMatrix &A = *matrix;
      if (the_method == "direct")
        factorize(A);
      else if (the_method == "lagged-direct")
        {
          // The first tangent is factorized; later ones are preconditioned
          // by that factor until it no longer serves (lagged_solve()).
          if (factor_exists)
            factor_is_current = false;
          else
            factorize(A);
        }
      else if (the_method == "cg-amg" || the_method == "gmres-amg")
        {
          auto amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
          TrilinosWrappers::PreconditionAMG::AdditionalData data;
          data.elliptic              = true;
          data.higher_order_elements = false;
          data.smoother_sweeps       = 2;
          data.aggregation_threshold = 0.02;
          data.constant_modes        = modes;
          amg->initialize(A, data);
          preconditioner = std::move(amg);
        }
      else if (the_method == "cg-jacobi")
        {
          auto jacobi =
            std::make_unique<TrilinosWrappers::PreconditionJacobi>();
          jacobi->initialize(A);
          preconditioner = std::move(jacobi);
        }
      else
        {
          auto ilu = std::make_unique<TrilinosWrappers::PreconditionILU>();
          ilu->initialize(A);
          preconditioner = std::move(ilu);
        }
      prepared = true;
      setup_time += timer.wall_time();
    }


    namespace
    {
      /// An earlier factorization as a preconditioner (vmult = F^-1).
      class FactorPreconditioner
      {
      public:
        explicit FactorPreconditioner(
          std::function<void(TrilinosWrappers::MPI::Vector &,
                             const TrilinosWrappers::MPI::Vector &)> apply)
          : apply(std::move(apply))
        {}

        void
        vmult(TrilinosWrappers::MPI::Vector       &x,
              const TrilinosWrappers::MPI::Vector &b) const
        {
          apply(x, b);
        }

      private:
        std::function<void(TrilinosWrappers::MPI::Vector &,
                           const TrilinosWrappers::MPI::Vector &)>
          apply;
      };
    } // namespace


    bool
    LinearSolver::lagged_solve(TrilinosWrappers::MPI::Vector       &x,
                               const TrilinosWrappers::MPI::Vector &b)
    {
      // (GMRES right-preconditioned: the tolerance is on the residual, as
      // CG's.)
      const FactorPreconditioner P(
        [this](TrilinosWrappers::MPI::Vector       &y,
               const TrilinosWrappers::MPI::Vector &r) { apply_factor(y, r); });
      // The factor's solution as the start: the first iterate of the
      // preconditioned iteration from zero, at no extra cost.
      apply_factor(x, b);
      SolverControl control(2 * lag_limit,
                            tolerance * b.l2_norm() + 1e-300,
                            false,
                            false);
      try
        {
          if (serial && factor_is_cholesky)
            {
              SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
              cg.solve(*matrix, x, b, P);
            }
          else
            {
              SolverGMRES<TrilinosWrappers::MPI::Vector> gmres(
                control,
                SolverGMRES<TrilinosWrappers::MPI::Vector>::AdditionalData(
                  2 * lag_limit + 2, true));
              gmres.solve(*matrix, x, b, P);
            }
        }
      catch (const SolverControl::NoConvergence &)
        {
          n_iterations += control.last_step();
          return false;
        }
      n_iterations += control.last_step();
      ++n_lagged_solves;
      // A slow solve: the factor no longer resembles the tangent.
      if (control.last_step() > lag_limit)
        factor_exists = false;
      return true;
    }


    std::vector<double>
    LinearSolver::factored_values() const
    {
      return factor_exists ? factor_values : std::vector<double>();
    }


    void
    LinearSolver::restore(const TrilinosWrappers::SparseMatrix &A,
                          const std::vector<double>            &values)
    {
      matrix = &A;
      if (the_method != "lagged-direct")
        {
          // The next solve factorizes the restored tangent: the factor the
          // uninterrupted run uses.
          prepared = false;
          return;
        }
      // Without a factor the next solve factorizes, as in the
      // uninterrupted run.
      if (!factor_exists)
        return;
      // The flags are the archive's; factorize() would set them.
      const bool was_prepared = prepared, was_current = factor_is_current;
      auto       F = std::make_unique<TrilinosWrappers::SparseMatrix>();
      F->copy_from(A);
      set_matrix_values(*F, values, "the solid's factorized tangent");
      Timer timer;
      factorize(*F);
      setup_time += timer.wall_time();
      restored_matrix   = std::move(F);
      prepared          = was_prepared;
      factor_is_current = was_current;
    }


    void
    LinearSolver::solve(TrilinosWrappers::MPI::Vector       &x,
                        const TrilinosWrappers::MPI::Vector &b)
    {
      AssertThrow(matrix != nullptr,
                  ExcMessage("LinearSolver::solve() before set_matrix()"));
      if (!prepared)
        prepare();
      Timer  timer;
      double setup_here = 0;
      if (the_method == "direct")
        apply_factor(x, b);
      else if (the_method == "lagged-direct")
        {
          if (!factor_exists)
            {
              // The last lagged solve was slow: this tangent is factorized.
              Timer setup;
              factorize(*matrix);
              setup_here += setup.wall_time();
            }
          if (factor_is_current)
            {
              apply_factor(x, b);
              ++n_exact_solves;
            }
          else if (!lagged_solve(x, b))
            {
              Timer setup;
              factorize(*matrix);
              setup_here += setup.wall_time();
              apply_factor(x, b);
              ++n_exact_solves;
            }
        }
      else
        {
          SolverControl control(10000, tolerance * b.l2_norm() + 1e-300);
          try
            {
              if (the_method.rfind("cg", 0) == 0)
                {
                  SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
                  cg.solve(*matrix, x, b, *preconditioner);
                }
              else
                {
                  // Right preconditioning: the tolerance applies to the
                  // residual itself, as the parameter says (left
                  // preconditioning would measure P^-1 r against b).
                  SolverGMRES<TrilinosWrappers::MPI::Vector> gmres(
                    control,
                    SolverGMRES<TrilinosWrappers::MPI::Vector>::AdditionalData(
                      100, true));
                  gmres.solve(*matrix, x, b, *preconditioner);
                }
            }
          catch (const SolverControl::NoConvergence &e)
            {
              std::ostringstream s;
              s << "the '" << the_method
                << "' linear solver did not converge in " << e.last_step
                << " iterations (residual " << std::setprecision(3)
                << std::scientific << e.last_residual << ", relative "
                << e.last_residual / (b.l2_norm() + 1e-300) << ", tolerance "
                << tolerance
                << "); use 'Linear solver = direct' or another preconditioner";
              throw NumericalError(0, 0, s.str());
            }
          n_iterations += control.last_step();
        }
      setup_time += setup_here;
      solve_time += timer.wall_time() - setup_here;
    }
  } // namespace Solid
} // namespace fdas

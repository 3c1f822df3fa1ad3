#include <deal.II/base/timer.h>

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_solver.h>

#include <fdas/core/input_error.h>
#include <fdas/solid/linear_solver.h>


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
        Patterns::Selection("direct|cg-amg|gmres-amg|cg-jacobi|gmres-ilu"),
        "direct: on one rank sparse Cholesky (CHOLMOD; ordering and "
        "symbolic analysis once per run), UMFPACK LU for a tangent that is "
        "not positive definite; Trilinos Amesos (MUMPS) on several ranks; "
        "cg-amg / gmres-amg: conjugate gradients / GMRES with Trilinos ML "
        "algebraic multigrid (cg needs a positive definite tangent); "
        "cg-jacobi: CG with the diagonal, enough where the rho_r/dt^2 mass "
        "term dominates; gmres-ilu: GMRES with Trilinos' incomplete LU. "
        "doc/solid_linear_solver.md compares them.");
      prm.declare_entry(
        "Linear solver tolerance",
        "1e-12",
        Patterns::Double(0, 1),
        "Iterative solvers stop at this residual relative to the right-hand "
        "side (ignored by 'direct').");
    }


    void
    LinearSolver::parse_parameters(ParameterHandler &prm)
    {
      set_method(prm.get("Linear solver"),
                 prm.get_double("Linear solver tolerance"));
    }


    void
    LinearSolver::set_method(const std::string &name, const double tol)
    {
      the_method = name;
      tolerance  = tol;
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
    LinearSolver::prepare()
    {
      Timer                                 timer;
      const TrilinosWrappers::SparseMatrix &A = *matrix;
      if (the_method == "direct" && serial)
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
      else if (the_method == "direct")
        {
          amesos = std::make_unique<TrilinosWrappers::SolverDirect>(
            direct_control,
            TrilinosWrappers::SolverDirect::AdditionalData(false,
                                                           "Amesos_Mumps"));
          amesos->initialize(A);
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


    void
    LinearSolver::solve(TrilinosWrappers::MPI::Vector       &x,
                        const TrilinosWrappers::MPI::Vector &b)
    {
      AssertThrow(matrix != nullptr,
                  ExcMessage("LinearSolver::solve() before set_matrix()"));
      if (!prepared)
        prepare();
      Timer timer;
      if (the_method == "direct" && serial && factor_is_cholesky)
        cholesky.solve(x, b);
      else if (the_method == "direct" && serial)
        lu.solve(x, b);
      else if (the_method == "direct")
        amesos->solve(x, b);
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
                  SolverGMRES<TrilinosWrappers::MPI::Vector> gmres(
                    control,
                    SolverGMRES<TrilinosWrappers::MPI::Vector>::AdditionalData(
                      100));
                  gmres.solve(*matrix, x, b, *preconditioner);
                }
            }
          catch (const SolverControl::NoConvergence &e)
            {
              throw NumericalError(0,
                                   0,
                                   "the '" + the_method +
                                     "' linear solver did not converge in " +
                                     std::to_string(e.last_step) +
                                     " iterations (residual " +
                                     std::to_string(e.last_residual) +
                                     "); use 'Linear solver = "
                                     "direct' or another preconditioner");
            }
          n_iterations += control.last_step();
        }
      solve_time += timer.wall_time();
    }
  } // namespace Solid
} // namespace fdas

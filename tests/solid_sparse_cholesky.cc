// The solid's 'direct' linear solver on one rank: the sparse Cholesky factor
// (CHOLMOD) of a 3D elasticity + mass matrix solves it to round-off, also
// after new values on the same pattern (the analysis of the first matrix is
// reused); an indefinite matrix is refused by the Cholesky factorization and
// 'direct' then falls back to UMFPACK LU and still solves it; the LU
// (SparseLU) solves indefinite matrices to round-off and analyzes a pattern
// once. 'lagged-direct' keeps a factor over later matrices as a Krylov
// preconditioner: it solves them to its tolerance with one factorization,
// accepts a solve that needs more iterations than the limit and factorizes at
// the next, falls back at once to a factorization (LU) for an indefinite
// matrix, and a solver restored from its checkpoint state (with a stale or a
// current factor) solves exactly as the original.
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

#include <fdas/core/checkpoint.h>
#include <fdas/core/input_error.h>
#include <fdas/solid/linear_solver.h>
#include <fdas/solid/sparse_cholesky.h>
#include <fdas/solid/sparse_lu.h>

#include <functional>
#include <memory>
#include <sstream>

#include "tests.h"

using namespace dealii;
using namespace fdas;

// K + c M of a box of 4 x 2 x 3 cells, clamped at x = 0 (shift: subtracted
// from the diagonal, which makes the matrix indefinite for a large value).
void
assemble(const DoFHandler<3>             &dh,
         const AffineConstraints<double> &constraints,
         const double                     c,
         const double                     shift,
         TrilinosWrappers::SparseMatrix  &A)
{
  const FiniteElement<3> &fe = dh.get_fe();
  const QGauss<3>         q(2);
  FEValues<3> fev(fe, q, update_values | update_gradients | update_JxW_values);
  const unsigned int                   n = fe.n_dofs_per_cell();
  FullMatrix<double>                   cell(n, n);
  std::vector<types::global_dof_index> dofs(n);
  const double                         mu = 1000, lambda = 1e4;
  A = 0;
  for (const auto &c_it : dh.active_cell_iterators())
    {
      fev.reinit(c_it);
      cell = 0;
      for (unsigned int k = 0; k < q.size(); ++k)
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            {
              const unsigned int ci = fe.system_to_component_index(i).first;
              const unsigned int cj = fe.system_to_component_index(j).first;
              const auto         gi = fev.shape_grad(i, k);
              const auto         gj = fev.shape_grad(j, k);
              double v = lambda * gi[ci] * gj[cj] + mu * gi[cj] * gj[ci];
              if (ci == cj)
                v += mu * (gi * gj) + (c - shift) * fev.shape_value(i, k) *
                                        fev.shape_value(j, k);
              cell(i, j) += v * fev.JxW(k);
            }
      c_it->get_dof_indices(dofs);
      constraints.distribute_local_to_global(cell, dofs, A);
    }
  A.compress(VectorOperation::add);
}

double
relative_residual(const TrilinosWrappers::SparseMatrix &A,
                  const TrilinosWrappers::MPI::Vector  &x,
                  const TrilinosWrappers::MPI::Vector  &b)
{
  TrilinosWrappers::MPI::Vector r(b);
  A.vmult(r, x);
  r -= b;
  return r.l2_norm() / b.l2_norm();
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;

  Triangulation<3> tria;
  GridGenerator::subdivided_hyper_rectangle(tria,
                                            {4u, 2u, 3u},
                                            Point<3>(0, 0, 0),
                                            Point<3>(1, 0.5, 0.75));
  FESystem<3>   fe(FE_Q<3>(1), 3);
  DoFHandler<3> dh(tria);
  dh.distribute_dofs(fe);
  AffineConstraints<double> constraints;
  for (const auto &cell : tria.active_cell_iterators())
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary() && cell->face(f)->center()[0] < 1e-12)
        cell->face(f)->set_boundary_id(1);
  VectorTools::interpolate_boundary_values(dh,
                                           1,
                                           Functions::ZeroFunction<3>(3),
                                           constraints);
  constraints.close();
  DynamicSparsityPattern dsp(dh.n_dofs());
  DoFTools::make_sparsity_pattern(dh, dsp, constraints, false);
  const IndexSet                 all = complete_index_set(dh.n_dofs());
  TrilinosWrappers::SparseMatrix A;
  A.reinit(all, all, dsp, MPI_COMM_WORLD);

  TrilinosWrappers::MPI::Vector b(all, MPI_COMM_WORLD), x(b);
  for (unsigned int i = 0; i < b.size(); ++i)
    b[i] = constraints.is_constrained(i) ? 0. : std::sin(0.37 * i) + 0.1;
  deallog << "dofs " << dh.n_dofs() << std::endl;

  // Two matrices of one pattern: the second factorization reuses the first
  // analysis and must still solve its own matrix.
  Solid::SparseCholesky cholesky;
  for (const double c : {4e4, 1e3})
    {
      assemble(dh, constraints, c, 0, A);
      const bool ok = cholesky.factorize(A);
      x             = 0;
      if (ok)
        cholesky.solve(x, b);
      const double res = relative_residual(A, x, b);
      check(ok && res < 1e-12,
            "Cholesky of K + " + std::to_string(int(c)) +
              " M solves it (relative residual < 1e-12)",
            std::to_string(res));
    }
  check(cholesky.factor_nonzeros() > A.n_nonzero_elements() / 2,
        "the factor holds at least the lower triangle");

  // Indefinite: a negative mass term far beyond the smallest stiffness
  // eigenvalue.
  assemble(dh, constraints, 0, 1e8, A);
  check(!cholesky.factorize(A), "Cholesky refuses an indefinite matrix");

  // UMFPACK LU with its analysis kept: two indefinite matrices of one
  // pattern (the second with other values: a factor of the first would leave
  // a residual of order one) take one analysis; a new pattern takes another.
  Solid::SparseLU lu;
  for (const double shift : {1e8, 3e6})
    {
      assemble(dh, constraints, 0, shift, A);
      check(!cholesky.factorize(A),
            "K - " + std::to_string(int(shift)) + " M is indefinite");
      lu.factorize(A);
      x = 0;
      lu.solve(x, b);
      const double res = relative_residual(A, x, b);
      check(res < 1e-12,
            "LU of K - " + std::to_string(int(shift)) +
              " M solves it (relative residual < 1e-12)",
            std::to_string(res));
    }
  check(lu.n_analyses() == 1,
        "the second LU factorization reused the analysis",
        std::to_string(lu.n_analyses()) + " analyses");
  check(lu.factor_nonzeros() >= A.n_nonzero_elements(),
        "the LU factors hold at least the matrix's nonzeros");
  {
    // The constrained rows with their couplings kept: another pattern of the
    // same size.
    DynamicSparsityPattern dsp_full(dh.n_dofs());
    DoFTools::make_sparsity_pattern(dh, dsp_full, constraints, true);
    TrilinosWrappers::SparseMatrix C;
    C.reinit(all, all, dsp_full, MPI_COMM_WORLD);
    assemble(dh, constraints, 0, 1e8, C);
    lu.factorize(C);
    x = 0;
    lu.solve(x, b);
    const double res = relative_residual(C, x, b);
    check(lu.n_analyses() == 2 && res < 1e-12,
          "a new pattern is analyzed again and solved",
          std::to_string(lu.n_analyses()) + " analyses, residual " +
            std::to_string(res));
  }

  // A singular matrix (all entries zero) is a numerical failure with a
  // message, not a factor.
  {
    A           = 0;
    bool thrown = false;
    try
      {
        lu.factorize(A);
      }
    catch (const NumericalError &e)
      {
        thrown = e.description().find("singular") != std::string::npos;
      }
    check(thrown, "LU of a singular matrix throws a NumericalError");
  }

  // LinearSolver 'direct': Cholesky for the definite matrix, LU after the
  // indefinite one, both solved.
  Solid::LinearSolver solver;
  solver.set_method("direct");
  std::vector<std::vector<bool>> modes;
  solver.initialize(modes, MPI_COMM_WORLD);
  TrilinosWrappers::SparseMatrix B;
  B.reinit(all, all, dsp, MPI_COMM_WORLD);
  for (const double shift : {0., 1e8})
    {
      assemble(dh, constraints, 4e4, shift, B);
      solver.set_matrix(B);
      x = 0;
      solver.solve(x, b);
      const double res = relative_residual(B, x, b);
      check(res < 1e-10,
            std::string("'direct' solves the ") +
              (shift > 0 ? "indefinite" : "definite") + " matrix",
            std::to_string(res));
    }
  deallog << "factorizations: " << solver.n_cholesky << " Cholesky, "
          << solver.n_lu << " LU" << std::endl;
  check(solver.n_cholesky == 1 && solver.n_lu == 1,
        "'direct' used Cholesky, then fell back to LU");

  // 'lagged-direct': the mass coefficient drifts by 0.5 % per matrix (a
  // tangent from step to step); tolerance 1e-8, at most 10 iterations.
  {
    Solid::LinearSolver lagged;
    lagged.set_method("lagged-direct", 1e-8, 10);
    lagged.initialize(modes, MPI_COMM_WORLD);
    TrilinosWrappers::SparseMatrix C;
    C.reinit(all, all, dsp, MPI_COMM_WORLD);
    bool         all_solved = true;
    double       worst      = 0;
    const double c0         = 4e4;
    for (unsigned int k = 0; k < 6; ++k)
      {
        assemble(dh, constraints, c0 * (1 - 0.005 * k), 0, C);
        lagged.set_matrix(C);
        x = 0;
        lagged.solve(x, b);
        const double res = relative_residual(C, x, b);
        worst            = std::max(worst, res);
        all_solved       = all_solved && res < 1e-8;
      }
    check(all_solved,
          "'lagged-direct' solves 6 drifting matrices to 1e-8",
          std::to_string(worst));
    deallog << "lagged-direct: " << lagged.n_cholesky << " Cholesky, "
            << lagged.n_exact_solves << " solves with the matrix's factor, "
            << lagged.n_lagged_solves << " preconditioned" << std::endl;
    check(lagged.n_cholesky == 1 && lagged.n_exact_solves == 1 &&
            lagged.n_lagged_solves == 5 && lagged.n_iterations > 0 &&
            lagged.n_iterations <= 5 * 10,
          "'lagged-direct' factorized once, later matrices by CG with that "
          "factor");

    // Saves the state of 'lagged', gives it its next matrix (next()), and
    // solves with it and with a solver restored from the saved state over C:
    // the restored solver (its counters) and |x_restored - x_original|.
    auto restored_solve = [&](const std::function<void()> &next) {
      std::ostringstream        out;
      const std::vector<double> values = lagged.factored_values();
      {
        OutputArchive ar(out);
        ar           &lagged;
      }
      next();
      TrilinosWrappers::MPI::Vector x_original(b), x_restored(b);
      x_original = 0;
      lagged.solve(x_original, b);
      auto restored = std::make_unique<Solid::LinearSolver>();
      restored->set_method("lagged-direct", 1e-8, 10);
      restored->initialize(modes, MPI_COMM_WORLD);
      {
        std::istringstream in(out.str());
        InputArchive       ar(in);
        ar               &*restored;
      }
      restored->restore(C, values);
      x_restored = 0;
      restored->solve(x_restored, b);
      x_restored -= x_original;
      return std::make_pair(std::move(restored), x_restored.linfty_norm());
    };

    // A checkpoint of its state, restored into a new solver over a matrix
    // with other values: the next solve is the original's, bit for bit.
    check(lagged.factored_values().size() == C.n_nonzero_elements(),
          "the checkpoint holds the factorized matrix's values");
    {
      const auto [restored, difference] = restored_solve([&]() {
        assemble(dh, constraints, c0 * 0.97, 0, C);
        lagged.set_matrix(C);
      });
      check(difference == 0 && restored->n_lagged_solves == 1,
            "a restored 'lagged-direct' solves as the original",
            std::to_string(difference));
    }

    // A larger change (K + 8000 M against the factor of K + 40000 M): CG
    // converges, in more iterations than the limit (16 of at most 20); the
    // solve is accepted, and the next solve factorizes.
    const unsigned int cholesky_before = lagged.n_cholesky,
                       lagged_before   = lagged.n_lagged_solves,
                       exact_before    = lagged.n_exact_solves,
                       its_before      = lagged.n_iterations;
    assemble(dh, constraints, 8e3, 0, C);
    lagged.set_matrix(C);
    x = 0;
    lagged.solve(x, b);
    const unsigned int its = lagged.n_iterations - its_before;
    check(relative_residual(C, x, b) < 1e-8 &&
            lagged.n_cholesky == cholesky_before &&
            lagged.n_lagged_solves == lagged_before + 1 && its > 10 &&
            its <= 20,
          "K + 8000 M: solved by CG with the old factor in more iterations "
          "than the limit, no factorization",
          std::to_string(its));
    x = 0;
    lagged.solve(x, b);
    check(relative_residual(C, x, b) < 1e-12 &&
            lagged.n_cholesky == cholesky_before + 1 &&
            lagged.n_exact_solves == exact_before + 1,
          "the next solve factorizes K + 8000 M and solves it exactly");

    // A checkpoint while the factor is the current matrix's (no new matrix
    // since): the restored solver's next solve is exact, as the original's.
    {
      const auto [restored, difference] = restored_solve([]() {});
      check(difference == 0 && restored->n_exact_solves == 1 &&
              restored->n_lagged_solves == 0,
            "restored with a current factor: the next solve is exact, as "
            "the original's",
            std::to_string(difference));
    }

    // Indefinite: CG with the Cholesky factor does not converge; the
    // matrix is factorized at once (LU) and solved to round-off.
    const unsigned int lagged_before_indefinite = lagged.n_lagged_solves;
    assemble(dh, constraints, 4e4, 1e8, C);
    lagged.set_matrix(C);
    x = 0;
    lagged.solve(x, b);
    const double res = relative_residual(C, x, b);
    check(res < 1e-10 && lagged.n_lu == 1 &&
            lagged.n_lagged_solves == lagged_before_indefinite,
          "'lagged-direct' falls back to an LU factor for an indefinite "
          "matrix after CG fails",
          std::to_string(res));
  }
  return n_failed_checks() != 0;
}

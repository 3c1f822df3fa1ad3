#include <fdas/core/input_error.h>
#include <fdas/solid/newton_solver.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace fdas
{
  namespace Solid
  {
    using namespace dealii;

    namespace
    {
      std::string
      sci(const double x)
      {
        std::ostringstream s;
        s << std::setprecision(3) << std::scientific << x;
        return s.str();
      }
    } // namespace


    void
    NewtonSolver::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Newton relative tolerance",
                        "1e-10",
                        Patterns::Double(0),
                        "Newton stops when the residual norm falls below this "
                        "fraction of the step's first residual norm.");
      prm.declare_entry("Newton absolute tolerance",
                        "1e-12",
                        Patterns::Double(0),
                        "... or below this absolute value.");
      prm.declare_entry(
        "Newton maximum iterations",
        "25",
        Patterns::Integer(1),
        "A step that needs more stops the run with a diagnosis.");
      prm.declare_entry("Line search",
                        "true",
                        Patterns::Bool(),
                        "Backtracking on the residual norm (halving up to 12 "
                        "times); also rejects steps that invert an element.");
      prm.declare_entry(
        "Tangent update",
        "automatic",
        Patterns::Selection("automatic|every iteration|every step|when slow"),
        "automatic: 'when slow' for a solid in the fluid (the fastest on the "
        "FSI2 bar, the flag and the undulating plate, "
        "doc/coupled_performance.md), 'every iteration' in vacuum; "
        "every iteration: Newton's method; every step: the tangent of the "
        "first iteration of each step is reused for the others (modified "
        "Newton); when slow: a tangent is kept across steps and rebuilt only "
        "when an iteration reduces the residual by less than a factor 10 "
        "(cheap where the rho_r/dt^2 mass term dominates the tangent).");
      prm.declare_entry("Report iterations",
                        "false",
                        Patterns::Bool(),
                        "Print residual, update and line-search step of "
                        "every Newton iteration on the terminal.");
    }


    void
    NewtonSolver::parse_parameters(ParameterHandler &prm)
    {
      relative_tolerance = prm.get_double("Newton relative tolerance");
      absolute_tolerance = prm.get_double("Newton absolute tolerance");
      max_iterations     = prm.get_integer("Newton maximum iterations");
      line_search        = prm.get_bool("Line search");
      tangent_choice     = prm.get("Tangent update");
      tangent_update =
        tangent_choice == "automatic" ? "every iteration" : tangent_choice;
      print_iterations = prm.get_bool("Report iterations");
    }


    unsigned int
    NewtonSolver::solve(NonlinearProblem              &problem,
                        TrilinosWrappers::MPI::Vector &u,
                        const unsigned int             step,
                        const double                   t,
                        const double                   length,
                        const ConditionalOStream      &report)
    {
      auto fail = [&](const std::string &what) {
        have_tangent = false;
        throw NumericalError(
          step,
          t,
          what +
            ". Reduce 'Time step', ramp the actuation more gently, or raise "
            "'Solid/Solver/Newton maximum iterations'; for very stiff or "
            "strongly contracted bodies refine the solid mesh.");
      };

      TrilinosWrappers::MPI::Vector residual(u.locally_owned_elements(),
                                             u.get_mpi_communicator());
      TrilinosWrappers::MPI::Vector update(residual), trial(residual),
        trial_residual(residual);
      double first_norm = -1, previous_norm = 0;
      // Positions converged to round-off also end the iteration: a residual
      // of stiff bodies cannot fall below ~1e-16 of its stress scale.
      const double position_tolerance = 1e-12 * length;
      double       last_update        = std::numeric_limits<double>::max();
      const bool   print              = print_iterations;
      unsigned int iterations         = 0;
      // The line search leaves the residual at the accepted iterate: the next
      // iteration assembles only the tangent it needs (none after the last).
      NonlinearProblem::Evaluation e;
      bool                         have_residual = false;
      for (;; ++iterations)
        {
          const bool tangent =
            tangent_update == "every iteration" || !have_tangent ||
            (tangent_update == "every step" && iterations == 0);
          if (!have_residual)
            {
              e = problem.evaluate(u, tangent, residual);
              if (tangent)
                have_tangent = true, ++n_tangents;
            }
          if (!e.valid)
            fail("the current iterate inverts an element (det F <= 0)");
          double norm = residual.l2_norm();
          if (!std::isfinite(norm))
            fail("the residual norm is " + sci(norm));
          if (first_norm < 0)
            first_norm = norm;
          // A reused tangent that reduces the residual by less than a factor
          // 10 per iteration is rebuilt (a fresh one converges
          // quadratically).
          const bool rebuild =
            !tangent && iterations > 0 && norm > 0.1 * previous_norm;
          if (print)
            report << "    Newton " << std::setw(2) << iterations
                   << ": residual " << sci(norm) << ", last update "
                   << (iterations == 0 ? std::string("-") : sci(last_update))
                   << (tangent || rebuild ? "" : " (reused tangent)")
                   << std::endl;
          // Converged, or at the round-off floor: the residual no longer
          // decreases while the update is a round-off change of the positions.
          if (norm <= absolute_tolerance ||
              norm <= relative_tolerance * first_norm ||
              norm <= 1e-13 * e.scale || last_update <= position_tolerance ||
              (iterations > 0 && norm > 0.9 * previous_norm &&
               last_update <= 1e3 * position_tolerance))
            break;
          if (iterations >= max_iterations)
            fail("Newton did not converge in " +
                 std::to_string(max_iterations) + " iterations (residual " +
                 sci(norm) + ", first residual " + sci(first_norm) +
                 ", last update " + sci(last_update) + ")");
          previous_norm = norm;
          if ((have_residual && tangent) || rebuild)
            {
              e            = problem.evaluate(u, true, residual);
              have_tangent = true, ++n_tangents;
            }
          have_residual = false;

          residual *= -1.;
          update = 0;
          try
            {
              problem.solve_linearized(update, residual);
            }
          catch (const NumericalError &error)
            {
              fail(error.description());
            }
          ++total_iterations;

          // Line search on the potential (the problem is conservative); a
          // step that lowers the residual norm is taken at once.
          const double potential0 = e.potential;
          const double slope      = -(residual * update); // dPi/dalpha < 0
          double       alpha      = 1;
          for (unsigned int ls = 0;; ++ls)
            {
              trial = u;
              trial.add(alpha, update);
              if (!line_search)
                {
                  u = trial;
                  break;
                }
              const NonlinearProblem::Evaluation te =
                problem.evaluate(trial, false, trial_residual);
              const double trial_norm =
                te.valid ? trial_residual.l2_norm() :
                           std::numeric_limits<double>::infinity();
              const double tolerance =
                1e-12 * (std::abs(potential0) + std::abs(slope));
              if (te.valid && (trial_norm < norm ||
                               te.potential <=
                                 potential0 + 1e-4 * alpha * slope + tolerance))
                {
                  u = trial;
                  residual.swap(trial_residual);
                  e             = te;
                  have_residual = true;
                  break;
                }
              if (ls == 12)
                fail(
                  "the line search found no decrease of the potential energy "
                  "(residual " +
                  sci(norm) + ")");
              alpha *= 0.5;
            }
          last_update = alpha * update.linfty_norm();
        }
      return iterations;
    }
  } // namespace Solid
} // namespace fdas

#ifndef fdas_solid_newton_solver_h
#define fdas_solid_newton_solver_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>

#include <deal.II/lac/trilinos_vector.h>

#include <string>

namespace fdas
{
  namespace Solid
  {
    /**
     * A nonlinear problem R(u) = 0 that is the gradient of a potential Pi(u)
     * (elastic energy, inertia and fixed loads), as Newton's method sees it.
     */
    class NonlinearProblem
    {
    public:
      virtual ~NonlinearProblem() = default;

      /// What one evaluation gives besides the residual.
      struct Evaluation
      {
        /// False if the iterate inverts an element (det F <= 0).
        bool valid = true;
        /// Pi(u), for the line search.
        double potential = 0;
        /// Size of the largest term of R: R cannot be resolved below
        /// round-off of it.
        double scale = 0;
      };

      /**
       * Residual at @p u; with @p with_tangent also the tangent, handed to
       * the linear solver (the next solve_linearized() calls use it).
       */
      virtual Evaluation
      evaluate(const dealii::TrilinosWrappers::MPI::Vector &u,
               const bool                                   with_tangent,
               dealii::TrilinosWrappers::MPI::Vector       &residual) = 0;

      /// du = K^-1 rhs with the last tangent; respects the constraints.
      virtual void
      solve_linearized(dealii::TrilinosWrappers::MPI::Vector       &du,
                       const dealii::TrilinosWrappers::MPI::Vector &rhs) = 0;
    };

    /**
     * Newton's method with a backtracking line search on the potential
     * (a step that lowers the residual norm is taken at once: a line search
     * on the residual norm alone stalls in bending, whose first Newton step
     * raises it). Stops when the residual falls below the relative or
     * absolute tolerance, below round-off of its largest term, or when the
     * update falls below 1e-12 of the body size; otherwise throws a
     * NumericalError saying what failed and what to change. The tangent is
     * rebuilt every iteration (Newton), at the first iteration of each step,
     * or only when convergence slows ('Tangent update').
     */
    class NewtonSolver
    {
    public:
      /// Declares the Newton parameters in the current subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads them.
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /**
       * Solves problem(u) = 0 from the given @p u. @p step and @p time label
       * errors, @p length the body size (the update tolerance). Returns the
       * number of iterations (residual evaluations with a Newton update).
       */
      unsigned int
      solve(NonlinearProblem                      &problem,
            dealii::TrilinosWrappers::MPI::Vector &u,
            const unsigned int                     step,
            const double                           time,
            const double                           length,
            const dealii::ConditionalOStream      &report);

      /// Resolves 'Tangent update = automatic': 'when slow' if the solid is
      /// coupled to the fluid (@p coupled), 'every iteration' if not.
      void
      resolve_automatic(const bool coupled)
      {
        if (tangent_choice == "automatic")
          tangent_update = coupled ? "when slow" : "every iteration";
      }

      /// The tangent policy in use ('Tangent update', resolved).
      const std::string &
      tangent_policy() const
      {
        return tangent_update;
      }

      /// Whether the last tangent is still in use, and the counters (a
      /// checkpoint; the tangent itself is the problem's).
      template <class Archive>
      void
      serialize(Archive &ar, const unsigned int)
      {
        ar &have_tangent &total_iterations &n_tangents;
      }

      /// True if the next iteration may reuse the last tangent.
      bool
      has_tangent() const
      {
        return have_tangent;
      }

      /// Sum of the iterations of all solve() calls.
      unsigned int total_iterations = 0;
      /// Number of tangents built.
      unsigned int n_tangents = 0;

    private:
      double       relative_tolerance = 1e-10, absolute_tolerance = 1e-12;
      unsigned int max_iterations   = 25;
      bool         line_search      = true;
      bool         print_iterations = false;
      std::string  tangent_choice   = "automatic";
      std::string  tangent_update   = "every iteration";
      bool         have_tangent     = false;
    };
  } // namespace Solid
} // namespace fdas

#endif

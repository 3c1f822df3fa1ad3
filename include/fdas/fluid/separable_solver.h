#ifndef fdas_fluid_separable_solver_h
#define fdas_fluid_separable_solver_h

#include <fftw3.h>

#include <array>
#include <cstddef>
#include <vector>

namespace fdas
{
  namespace Fluid
  {
    /**
     * The 1D second-difference operator along one axis, in the form the fast
     * solver needs: either diagonalized by an FFTW real-to-real transform pair
     * (forward, backward, with backward(forward(x)) = normalization * x and
     * eigenvalue k belonging to output index k of the forward transform), or a
     * tridiagonal matrix that is solved line by line (Thomas algorithm).
     */
    struct AxisOperator
    {
      /// Number of unknowns along the axis.
      unsigned int n = 0;
      /// True: solve this axis with the tridiagonal matrix below.
      bool tridiagonal = false;
      /// FFTW kinds of the forward and backward transforms.
      fftw_r2r_kind forward = FFTW_R2HC, backward = FFTW_HC2R;
      /// backward(forward(x)) = normalization * x.
      double normalization = 1;
      /// Eigenvalues of the 1D operator (units 1/h^2), in forward-output order.
      std::vector<double> eigenvalues;
      /// Tridiagonal 1D operator: row j is lower[j] x_{j-1} + diag[j] x_j + upper[j] x_{j+1}.
      std::vector<double> lower, diag, upper;
    };

    /**
     * Direct solver for (a I - b L) x = r with L = sum of 1D operators along
     * the axes (separable), on a contiguous x-fastest array: FFTW transforms
     * along the diagonalized axes (planned once), a diagonal scaling, and on
     * at most one axis a tridiagonal solve per line. O(N log N).
     */
    template <int dim>
    class SeparableSolver
    {
    public:
      SeparableSolver() = default;
      ~SeparableSolver();
      SeparableSolver(const SeparableSolver &) = delete;
      SeparableSolver &
      operator=(const SeparableSolver &) = delete;

      /// Plans the transforms (FFTW_MEASURE or FFTW_ESTIMATE in @p fftw_flags).
      void
      reinit(const std::array<AxisOperator, dim> &axes, const unsigned int fftw_flags);

      /// The right-hand side on entry to solve(), the solution after it.
      double *
      data()
      {
        return buffer;
      }

      /// Number of unknowns along axis @p a.
      unsigned int
      n(const unsigned int a) const
      {
        return ops[a].n;
      }

      /// Total number of unknowns.
      std::size_t
      size() const
      {
        return n_total;
      }

      /**
       * Solves (a I - b L) x = data() in place. A zero eigenvalue of
       * (a I - b L) (pure Neumann / periodic Poisson) gets a zero coefficient:
       * the solution then has zero mean in the transformed sense.
       */
      void
      solve(const double a, const double b);

    private:
      void
      free();

      std::array<AxisOperator, dim> ops;
      int                           tridiagonal_axis = -1;
      std::size_t                   n_total          = 0;
      double                        scale            = 1;
      double                       *buffer           = nullptr;
      fftw_plan                     forward_plan     = nullptr;
      fftw_plan                     backward_plan    = nullptr;
      std::vector<double>           thomas_c, thomas_d;
    };
  } // namespace Fluid
} // namespace fdas

#endif

#ifndef fdas_fluid_separable_solver_h
#define fdas_fluid_separable_solver_h

#include <deal.II/base/thread_local_storage.h>

#include <array>
#include <cstddef>
#include <fftw3.h>
#include <mpi.h>
#include <utility>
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
      /// Tridiagonal 1D operator: row j is lower[j] x_{j-1} + diag[j] x_j +
      /// upper[j] x_{j+1}.
      std::vector<double> lower, diag, upper;
    };

    /// What closes a 1D second difference at one end of an axis.
    enum class AxisEnd
    {
      /// Paired with the other end.
      periodic,
      /// Value given (zero in the operator; its contribution goes to the
      /// right-hand side).
      dirichlet,
      /// Zero normal derivative.
      neumann
    };

    /// A 1D second difference and the logical range [begin, end) of its
    /// unknowns.
    struct AxisDiscretization
    {
      /// The operator in the form the fast solver takes.
      AxisOperator op;
      /// Logical index range of the unknowns along the axis.
      int begin = 0, end = 0;
    };

    /**
     * The second difference (1/h^2)(x_{j-1} - 2 x_j + x_{j+1}) on @p n_cells
     * cells with closures @p low and @p high, for values at the cell faces
     * (@p on_faces: the normal velocity component, logical 0..n_cells, a
     * Dirichlet face is not an unknown, a Neumann face has the even mirror
     * ghost) or at the cell centres (Dirichlet: odd mirror about the face,
     * linear; Neumann: even mirror). Transform pairs: periodic R2HC/HC2R;
     * faces D-D RODFT00, D-N RODFT01/10, N-D REDFT01/10, N-N REDFT00; cells
     * D-D RODFT10/01, D-N RODFT11, N-D REDFT11, N-N REDFT10/01. With
     * @p tridiagonal (cells, non-periodic) the operator is returned as a
     * matrix instead, and @p quadratic selects the wall closure through the
     * wall value and the two nearest values, x_{-1} = -2 x_0 + x_1/3 (+ 8g/3),
     * exact for quadratic profiles.
     */
    AxisDiscretization
    second_difference(const unsigned int n_cells,
                      const AxisEnd      low,
                      const AxisEnd      high,
                      const bool         on_faces,
                      const bool         tridiagonal,
                      const bool         quadratic,
                      const double       h);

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
      reinit(const std::array<AxisOperator, dim> &axes,
             const unsigned int                   fftw_flags);

      /**
       * The same for a last axis distributed over the ranks of @p comm: this
       * rank holds the unknowns [local_begin, local_begin + local_size) of it
       * (all of the other axes). The last axis is made local by an MPI
       * transpose (all-to-all) for its transform or tridiagonal solve.
       */
      void
      reinit(const std::array<AxisOperator, dim> &axes,
             const unsigned int                   fftw_flags,
             const MPI_Comm                       comm,
             const unsigned int                   local_begin,
             const unsigned int                   local_size);

      /// Threads for the tridiagonal solves and the scaling of solve() (the
      /// FFTW plans take theirs from fftw_plan_with_nthreads() at reinit()).
      void
      set_threads(const unsigned int n);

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

      /// Number of unknowns stored on this rank (the size of data()).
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

      /**
       * The transforms (and, in parallel, the transposes) of one solve()
       * without its diagonal scaling or tridiagonal solves: the bare FFTW cost
       * of a solve, for benchmarks. Leaves data() scaled, not solved.
       */
      void
      transforms_only();

      /// Bytes held by the buffers of this solver (not counting FFTW's plans).
      std::size_t
      memory_consumption() const;

    private:
      void
      free();
      void
      solve_distributed(const double a, const double b);
      void
      transpose_to_columns();
      void
      transpose_to_slabs();

      // Distributed last axis: slab rows of every rank, column chunks of every
      // rank.
      MPI_Comm            mpi_comm = MPI_COMM_SELF;
      int                 n_ranks = 1, rank = 0;
      std::vector<int>    row_begin, row_size, col_begin, col_size;
      std::size_t         n_columns = 1; // product of all but the last axis
      double             *columns   = nullptr;
      fftw_plan           column_forward = nullptr, column_backward = nullptr;
      std::vector<double> pack;
      std::vector<int>    counts_a, displs_a, counts_b, displs_b;

      std::array<AxisOperator, dim> ops;
      int                           tridiagonal_axis = -1;
      std::size_t                   n_total          = 0;
      double                        scale            = 1;
      double                       *buffer           = nullptr;
      fftw_plan                     forward_plan     = nullptr;
      fftw_plan                     backward_plan    = nullptr;
      unsigned int                  n_threads        = 1;
      // Per thread: the Thomas algorithm's two scratch vectors.
      dealii::Threads::ThreadLocalStorage<
        std::pair<std::vector<double>, std::vector<double>>>
        thomas_scratch;
    };
  } // namespace Fluid
} // namespace fdas

#endif

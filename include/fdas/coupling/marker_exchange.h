#ifndef fdas_coupling_marker_exchange_h
#define fdas_coupling_marker_exchange_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>

#include <fdas/coupling/kernel_interpolation.h>
#include <fdas/fluid/navier_stokes_solver.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace fdas
{
  namespace Coupling
  {
    /**
     * Interpolation and spreading between the fluid's slabs and markers that
     * each rank owns itself (a solid's locally owned vertices or Gauss points,
     * a rigid body's share of markers): the lists differ between ranks and may
     * be empty. reinit() sends each marker's position only to the ranks whose
     * slab (last axis, with the periodic wrap and the ghost layers beyond a
     * wall) its kernel support touches; they compute the KernelInterpolation
     * weights of the points they own. interpolate() returns their partial sums
     * to the marker's owner, spread() sends values * JxW the other way, so that
     * spreading stays the exact discrete adjoint of interpolation:
     *   sum_i f_i u_i h^dim = sum_m F_m JxW_m U(X_m).
     * After reinit() the calls exchange only with the ranks that share
     * markers (point-to-point); on one rank nothing is communicated.
     */
    template <int dim>
    class MarkerExchange
    {
    public:
      /// Wall seconds (exchange included) and call counts, summed since
      /// construction.
      struct Timing
      {
        /// reinit(): search, position exchange, weights.
        double reinit = 0;
        /// All interpolate*() calls.
        double interpolation = 0;
        /// All spread*() calls.
        double spreading = 0;
        /// Number of calls of each kind.
        unsigned int n_reinit = 0, n_interpolation = 0, n_spreading = 0;
      };

      /// Selects the kernel by its registered name (InputError naming @p path
      /// if unknown).
      void
      select_kernel(const std::string &name,
                    const std::string &path = "Coupling/Delta kernel");

      /// The kernel in use.
      const DeltaKernel<dim> &
      kernel() const;

      /**
       * Collective over fluid.communicator(): exchanges this rank's marker
       * @p positions (lab coordinates) with the slab owners and computes the
       * weights on the lattices of the velocity components. With
       * @p with_derivatives also what the fluid stress needs: the pressure
       * lattice (interpolate() with c == dim) and the midpoint lattices of the
       * differences d u_c / d x_d (interpolate_derivative()). Throws on every
       * rank (ExcMessage naming the marker, "enlarge the fluid box") if the
       * kernel support of some marker leaves the grid plus ghost layers along a
       * non-periodic axis. Call again whenever the markers or the grid origin
       * move.
       */
      void
      reinit(const Fluid::NavierStokesSolver<dim>  &fluid,
             const std::vector<dealii::Point<dim>> &positions,
             const bool                             with_derivatives = false);

      /// values[m] = @p field (on fluid.lattice(c), with ghosts) at this
      /// rank's marker m (collective).
      void
      interpolate(const unsigned int         c,
                  const std::vector<double> &field,
                  std::vector<double>       &values) const;

      /**
       * values[m] = d u_c / d x_d at marker m: the kernel interpolation of
       * the difference quotient (u[l + e_d] - u[l]) / h on the midpoints of
       * velocity component @p c's lattice (exact for linear fields, second
       * order for smooth ones). @p field is u_c with up-to-date ghosts; needs
       * reinit() with_derivatives (collective).
       */
      void
      interpolate_derivative(const unsigned int         c,
                             const unsigned int         d,
                             const std::vector<double> &field,
                             std::vector<double>       &values) const;

      /// interpolate() of all dim velocity components in one exchange:
      /// values[c][m] from *fields[c] (collective).
      void
      interpolate_vector(
        const std::array<const std::vector<double> *, dim> &fields,
        std::array<std::vector<double>, dim>               &values) const;

      /// All interpolate_derivative() in one exchange: gradient[c][d][m] =
      /// d u_c / d x_d at marker m from *fields[c] (collective).
      void
      interpolate_gradient(
        const std::array<const std::vector<double> *, dim>    &fields,
        std::array<std::array<std::vector<double>, dim>, dim> &gradient) const;

      /**
       * field += sum over this rank's markers m of values[m] JxW[m] h^-dim
       * prod_a phi((X_m - x_i)_a / h) on the points of fluid.lattice(c) that
       * this rank owns: the exact adjoint of interpolate() (collective).
       */
      void
      spread(const unsigned int         c,
             const std::vector<double> &values,
             const std::vector<double> &JxW,
             std::vector<double>       &field) const;

      /// spread() of all dim velocity components in one exchange: *fields[c]
      /// += spread of values[c] JxW (collective).
      void
      spread_vector(const std::array<const std::vector<double> *, dim> &values,
                    const std::vector<double>                          &JxW,
                    const std::array<std::vector<double> *, dim> &fields) const;

      /// Number of markers whose weights this rank holds (its own ones that
      /// touch its slab included).
      std::size_t
      n_received_markers() const
      {
        return n_recv;
      }

      /// Marker copies this rank sent to other ranks in the last reinit().
      std::size_t
      n_sent_copies() const
      {
        return n_sent;
      }

      /// The accumulated wall times.
      const Timing &
      timing() const
      {
        return times;
      }

    private:
      /// One contiguous block of markers exchanged with one rank.
      struct Link
      {
        int         rank;
        std::size_t begin, end;
      };

      /**
       * Sends the blocks of @p source described by @p from (K values per
       * marker) to the partner ranks and receives the blocks of
       * @p destination described by @p to (MPI_Isend / MPI_Irecv, one wait).
       */
      void
      transfer(const std::vector<Link> &from,
               const double            *source,
               const std::vector<Link> &to,
               double                  *destination,
               const unsigned int       K,
               const int                tag) const;

      /// Slot of the plain lattice of component c (c == dim: pressure).
      static unsigned int
      slot(const unsigned int c)
      {
        return c;
      }
      /// Slot of the midpoint lattice of d u_c / d x_d.
      static unsigned int
      slot(const unsigned int c, const unsigned int d)
      {
        return dim + 1 + c * dim + d;
      }

      /// Interpolates the fields[j] at slots[j] (difference quotients on the
      /// derivative slots) and returns the sums in values[j] (one exchange).
      void
      interpolate_slots(const std::vector<unsigned int>                &slots,
                        const std::vector<const std::vector<double> *> &fields,
                        const std::vector<std::vector<double> *> &values) const;

      /// Spreads values[j] * JxW into fields[j] on slots[j] (one exchange).
      void
      spread_slots(const std::vector<unsigned int>                &slots,
                   const std::vector<const std::vector<double> *> &values,
                   const std::vector<double>                      &JxW,
                   const std::vector<std::vector<double> *> &fields) const;

      /// Throws unless slot @p s was prepared by the last reinit() and
      /// @p field fits its lattice.
      void
      check_slot(const unsigned int s, const std::vector<double> &field) const;

      // Weights of the received markers per slot, on MPI_COMM_SELF.
      std::vector<KernelInterpolation<dim>> interp;
      std::vector<Fluid::Lattice<dim>>      lattices;
      unsigned int                          n_slots  = 0;
      MPI_Comm                              mpi_comm = MPI_COMM_SELF;
      int                                   n_ranks = 1, this_rank = 0;
      std::size_t                           n_local = 0, n_recv = 0, n_sent = 0;
      // Local marker indices in blocks per destination rank (ascending), and
      // the blocks of the received list per source rank (ascending).
      std::vector<std::size_t> send_index;
      std::vector<Link>        send_links, recv_links;
      // Buffers reused by every call: values in send_index order (the owner's
      // side) and in received order (the slab's side).
      mutable std::vector<double>      owner_side, slab_side;
      mutable std::vector<MPI_Request> requests;
      mutable Timing                   times;
    };
  } // namespace Coupling
} // namespace fdas

#endif

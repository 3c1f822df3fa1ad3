#ifndef fdas_coupling_kernel_interpolation_h
#define fdas_coupling_kernel_interpolation_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <fdas/coupling/delta_kernel.h>
#include <fdas/fluid/grid.h>

#include <memory>
#include <string>
#include <vector>

namespace fdas
{
  namespace Coupling
  {
    /**
     * Interpolation of one staggered grid field to markers and spreading of
     * marker values back to the grid with a tensor-product delta kernel:
     *   U(X_m) = sum_i u_i prod_a phi((X_m - x_i)_a / h),
     *   f_i   += sum_m F_m JxW_m h^-dim prod_a phi((X_m - x_i)_a / h),
     * so that sum_i f_i u_i h^dim = sum_m F_m U(X_m) JxW_m exactly (spreading
     * is the discrete adjoint of interpolation). reinit() computes the
     * weights once per marker (per step); periodic axes wrap, so no force is
     * lost across a periodic face.
     */
    template <int dim>
    class KernelInterpolation
    {
    public:
      /// Declares "Delta kernel" (names from the registry) and each kernel's
      /// subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads "Delta kernel" in the current subsection; @p path names it in
      /// errors.
      void
      parse_parameters(dealii::ParameterHandler &prm,
                       const std::string &path = "Coupling/Delta kernel");

      /// Selects the kernel by its registered name (InputError if unknown).
      void
      select_kernel(const std::string &name,
                    const std::string &path = "Coupling/Delta kernel");

      /// The kernel in use.
      const DeltaKernel<dim> &
      kernel() const
      {
        return *the_kernel;
      }

      /**
       * Computes the weights of @p markers (lab coordinates) on @p lattice.
       * In parallel (slabs), pass the same markers on every rank of @p comm:
       * each rank keeps the support points it owns, spread() adds only to
       * them and interpolate() sums the parts over @p comm. With
       * @p n_threads > 1 the markers go in chunks to deal.II's task scheduler
       * (each marker's weights are its own: the result is the same).
       */
      void
      reinit(const Fluid::Lattice<dim>             &lattice,
             const std::vector<dealii::Point<dim>> &markers,
             const MPI_Comm                         comm      = MPI_COMM_SELF,
             const unsigned int                     n_threads = 1);

      /// values[m] = interpolated @p field at marker m (collective over the
      /// reinit() communicator).
      void
      interpolate(const std::vector<double> &field,
                  std::vector<double>       &values) const;

      /// field += spread of values[m] * JxW[m] (a force density on the grid).
      void
      spread(const std::vector<double> &values,
             const std::vector<double> &JxW,
             std::vector<double>       &field) const;

      /// Number of markers of the last reinit().
      std::size_t
      n_markers() const
      {
        return n_mark;
      }

      /// First logical index (before the periodic wrap) of the kernel support
      /// of coordinate @p x along axis @p a of @p lattice.
      int
      support_begin(const Fluid::Lattice<dim> &lattice,
                    const double               x,
                    const unsigned int         a) const;

      /// True if the kernel support of @p marker stays inside @p lattice plus
      /// its ghost layers on the non-periodic axes (no allocation: hot path).
      bool
      support_inside(const Fluid::Lattice<dim> &lattice,
                     const dealii::Point<dim>  &marker) const;

      /// The message reinit() throws if the kernel support of @p marker
      /// (number @p m) leaves @p lattice plus its ghost layers along a
      /// non-periodic axis; empty if it does not.
      std::string
      outside_message(const Fluid::Lattice<dim> &lattice,
                      const dealii::Point<dim>  &marker,
                      const std::size_t          m) const;

      /**
       * This rank's part of the interpolation (no sum over the communicator):
       * values[m * stride] = scale * sum_i w_mi g_i with g_i = field[i] if
       * @p shift is 0, else the forward difference field[i + shift] -
       * field[i]. On a lattice shifted by h/2 along axis d, with shift =
       * stride[d] and scale = 1/h, this interpolates the difference quotient
       * on the midpoints without building it on the grid.
       */
      void
      interpolate_local(const std::vector<double> &field,
                        double                    *values,
                        const unsigned int         stride = 1,
                        const std::size_t          shift  = 0,
                        const double               scale  = 1) const;

      /// field += spread of F[m * stride] (values already multiplied by
      /// their JxW) into the points this rank owns.
      void
      spread_local(const double        *F,
                   const unsigned int   stride,
                   std::vector<double> &field) const;

    private:
      /// Sum over marker m's support of its weights times value_at(storage
      /// index).
      template <typename ValueAt>
      double
      interpolate_marker(const std::size_t m, const ValueAt &value_at) const;

      /// field += spread of force_of(m) (times h^-dim) for every marker.
      template <typename ForceOf>
      void
      spread_markers(const ForceOf &force_of, std::vector<double> &field) const;

      std::unique_ptr<DeltaKernel<dim>> the_kernel;
      unsigned int                      width    = 0;
      std::size_t                       n_mark   = 0;
      double                            inv_hd   = 1;
      MPI_Comm                          mpi_comm = MPI_COMM_SELF;
      // Per marker and axis: width storage offsets (index * stride) and
      // weights.
      std::vector<std::size_t> offsets;
      std::vector<double>      weights;
    };
  } // namespace Coupling
} // namespace fdas

#endif

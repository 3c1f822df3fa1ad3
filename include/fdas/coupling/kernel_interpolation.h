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
       * them and interpolate() sums the parts over @p comm.
       */
      void
      reinit(const Fluid::Lattice<dim>             &lattice,
             const std::vector<dealii::Point<dim>> &markers,
             const MPI_Comm                         comm = MPI_COMM_SELF);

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

    private:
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

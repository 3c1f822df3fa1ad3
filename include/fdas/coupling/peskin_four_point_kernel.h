#ifndef fdas_coupling_peskin_four_point_kernel_h
#define fdas_coupling_peskin_four_point_kernel_h

#include <fdas/coupling/delta_kernel.h>

namespace fdas
{
  namespace Coupling
  {
    /// Peskin 4-point cosine-free kernel (sum phi^2 = 3/8, even and odd sums
    /// 1/2).
    template <int dim>
    class PeskinFourPointKernel : public DeltaKernel<dim>
    {
    public:
      /// No parameters.
      static void
      declare_parameters(dealii::ParameterHandler &)
      {}

      /// The 1D kernel.
      double
      phi(const double r) const override;

      /// 4 points per axis.
      unsigned int
      support() const override
      {
        return 4;
      }
    };
  } // namespace Coupling
} // namespace fdas

#endif

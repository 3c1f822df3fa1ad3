#ifndef fdas_coupling_linear_hat_kernel_h
#define fdas_coupling_linear_hat_kernel_h

#include <fdas/coupling/delta_kernel.h>

namespace fdas
{
  namespace Coupling
  {
    /// Linear hat phi(r) = 1 - |r| (paper Eq. 11, bi/tri-linear interpolation).
    template <int dim>
    class LinearHatKernel : public DeltaKernel<dim>
    {
    public:
      /// No parameters.
      static void
      declare_parameters(dealii::ParameterHandler &)
      {}

      /// The 1D kernel.
      double
      phi(const double r) const override;

      /// 2 points per axis.
      unsigned int
      support() const override
      {
        return 2;
      }
    };
  } // namespace Coupling
} // namespace fdas

#endif

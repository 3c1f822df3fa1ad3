#ifndef fdas_coupling_smoothed_two_point_kernel_h
#define fdas_coupling_smoothed_two_point_kernel_h

#include <fdas/coupling/delta_kernel.h>

namespace fdas
{
  namespace Coupling
  {
    /// Smoothed 2-point kernel (paper Eq. 17), the quadratic B-spline: 3/4 -
    /// r^2 for |r| <= 1/2, (3/2 - |r|)^2 / 2 for 1/2 <= |r| <= 3/2.
    template <int dim>
    class SmoothedTwoPointKernel : public DeltaKernel<dim>
    {
    public:
      /// No parameters.
      static void
      declare_parameters(dealii::ParameterHandler &)
      {}

      /// The 1D kernel.
      double
      phi(const double r) const override;

      /// 3 points per axis.
      unsigned int
      support() const override
      {
        return 3;
      }
    };
  } // namespace Coupling
} // namespace fdas

#endif

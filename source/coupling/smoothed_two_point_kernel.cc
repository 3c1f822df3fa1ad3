#include <fdas/coupling/smoothed_two_point_kernel.h>

#include <cmath>

namespace fdas
{
  namespace Coupling
  {
    template <int dim>
    double
    SmoothedTwoPointKernel<dim>::phi(const double r) const
    {
      const double a = std::abs(r);
      if (a <= 0.5)
        return 0.75 - a * a;
      if (a <= 1.5)
        return 1.125 - 1.5 * a + 0.5 * a * a;
      return 0.0;
    }

    template class SmoothedTwoPointKernel<2>;
    template class SmoothedTwoPointKernel<3>;
  } // namespace Coupling
} // namespace fdas

FDAS_REGISTER_DELTA_KERNEL(
  fdas::Coupling::SmoothedTwoPointKernel,
  "smoothed 2-point",
  "Smoothed 2-point kernel (paper Eq. 17), the quadratic B-spline: 3/4 - r^2 for |r| <= 1/2, (3/2 - |r|)^2 / 2 for 1/2 <= |r| <= 3/2.")

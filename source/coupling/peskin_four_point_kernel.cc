#include <fdas/coupling/peskin_four_point_kernel.h>

#include <algorithm>
#include <cmath>

namespace fdas
{
  namespace Coupling
  {
    template <int dim>
    double
    PeskinFourPointKernel<dim>::phi(const double r) const
    {
      const double a = std::abs(r);
      if (a <= 1)
        return (3 - 2 * a + std::sqrt(1 + 4 * a - 4 * a * a)) / 8;
      if (a <= 2)
        return (5 - 2 * a - std::sqrt(std::max(0.0, -7 + 12 * a - 4 * a * a))) /
               8;
      return 0.0;
    }

    template class PeskinFourPointKernel<2>;
    template class PeskinFourPointKernel<3>;
  } // namespace Coupling
} // namespace fdas

FDAS_REGISTER_DELTA_KERNEL(
  fdas::Coupling::PeskinFourPointKernel,
  "Peskin 4-point",
  "Peskin 4-point cosine-free kernel (sum phi^2 = 3/8, even and odd sums 1/2).")

#include <fdas/coupling/linear_hat_kernel.h>

#include <cmath>

namespace fdas
{
  namespace Coupling
  {
    template <int dim>
    double
    LinearHatKernel<dim>::phi(const double r) const
    {
      const double a = std::abs(r);
      return a < 1 ? 1 - a : 0.0;
    }

    template class LinearHatKernel<2>;
    template class LinearHatKernel<3>;
  } // namespace Coupling
} // namespace fdas

FDAS_REGISTER_DELTA_KERNEL(
  fdas::Coupling::LinearHatKernel,
  "linear hat",
  "Linear hat phi(r) = 1 - |r| (paper Eq. 11, bi/tri-linear interpolation).")

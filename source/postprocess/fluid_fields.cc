#include <fdas/postprocess/fluid_fields.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fdas
{
  namespace Postprocess
  {
    template <int dim>
    dealii::Tensor<2, dim>
    cell_velocity_gradient(const Fluid::NavierStokesSolver<dim> &fluid,
                           const std::array<int, dim>           &l)
    {
      const double           ih = 1.0 / fluid.grid().h();
      dealii::Tensor<2, dim> G;
      for (unsigned int i = 0; i < dim; ++i)
        {
          const auto &L  = fluid.lattice(i);
          const auto &ui = fluid.velocity(i);
          auto        u  = [&](const std::array<int, dim> &m) {
            return ui[L.index(m)];
          };
          std::array<int, dim> r = l;
          r[i] += 1;
          G[i][i] = (u(r) - u(l)) * ih;
          for (unsigned int j = 0; j < dim; ++j)
            if (j != i)
              {
                // The two faces normal to i, each a central difference
                // along j.
                double s = 0;
                for (int f = 0; f < 2; ++f)
                  {
                    std::array<int, dim> a = l, b = l;
                    a[i] += f;
                    b[i] += f;
                    a[j] += 1;
                    b[j] -= 1;
                    s += u(a) - u(b);
                  }
                G[i][j] = 0.25 * s * ih;
              }
        }
      return G;
    }


    template <int dim>
    double
    swirling_strength(const dealii::Tensor<2, dim> &G)
    {
      double scale = 0, sum = 0;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          {
            scale = std::max(scale, std::abs(G[i][j]));
            sum += G[i][j];
          }
      if (!std::isfinite(sum))
        return std::numeric_limits<double>::quiet_NaN();
      if (scale == 0)
        return 0;
      const dealii::Tensor<2, dim> A = G / scale;
      if constexpr (dim == 2)
        {
          // det A - tr(A)^2/4 without the cancellation of the two.
          const double half_difference = 0.5 * (A[0][0] - A[1][1]);
          const double d =
            -half_difference * half_difference - A[0][1] * A[1][0];
          return scale * std::sqrt(std::max(0.0, d));
        }
      else
        {
          dealii::Tensor<2, dim> B = A;
          const double           m = dealii::trace(A) / 3;
          for (unsigned int i = 0; i < dim; ++i)
            B[i][i] -= m;
          // mu^3 + p mu + q = 0 for the eigenvalues mu of B.
          double trace_B2 = 0;
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = 0; j < dim; ++j)
              trace_B2 += B[i][j] * B[j][i];
          const double p    = -0.5 * trace_B2;
          const double q    = -dealii::determinant(B);
          const double disc = 0.25 * q * q + p * p * p / 27;
          if (!(disc > 0))
            return 0;
          const double a =
            -std::copysign(std::cbrt(0.5 * std::abs(q) + std::sqrt(disc)), q);
          const double b = -p / (3 * a);
          return scale * 0.5 * std::sqrt(3.0) * std::abs(a - b);
        }
    }


    template dealii::Tensor<2, 2>
    cell_velocity_gradient<2>(const Fluid::NavierStokesSolver<2> &,
                              const std::array<int, 2> &);
    template dealii::Tensor<2, 3>
    cell_velocity_gradient<3>(const Fluid::NavierStokesSolver<3> &,
                              const std::array<int, 3> &);
    template double
    swirling_strength<2>(const dealii::Tensor<2, 2> &);
    template double
    swirling_strength<3>(const dealii::Tensor<2, 3> &);
  } // namespace Postprocess
} // namespace fdas

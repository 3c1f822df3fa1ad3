#include <deal.II/base/exceptions.h>

#include <fdas/fluid/separable_solver.h>

#include <cmath>
#include <cstring>

namespace fdas
{
  namespace Fluid
  {
    template <int dim>
    SeparableSolver<dim>::~SeparableSolver()
    {
      free();
    }


    template <int dim>
    void
    SeparableSolver<dim>::free()
    {
      if (forward_plan)
        fftw_destroy_plan(forward_plan);
      if (backward_plan)
        fftw_destroy_plan(backward_plan);
      if (buffer)
        fftw_free(buffer);
      forward_plan = backward_plan = nullptr;
      buffer                       = nullptr;
    }


    template <int dim>
    void
    SeparableSolver<dim>::reinit(const std::array<AxisOperator, dim> &axes,
                                 const unsigned int                   fftw_flags)
    {
      free();
      ops              = axes;
      tridiagonal_axis = -1;
      n_total          = 1;
      scale            = 1;
      for (unsigned int a = 0; a < dim; ++a)
        {
          AssertThrow(ops[a].n > 0, dealii::ExcMessage("empty axis in SeparableSolver"));
          n_total *= ops[a].n;
          if (ops[a].tridiagonal)
            {
              AssertThrow(tridiagonal_axis < 0,
                          dealii::ExcMessage("SeparableSolver: at most one tridiagonal axis"));
              tridiagonal_axis = a;
              AssertThrow(ops[a].diag.size() == ops[a].n, dealii::ExcInternalError());
            }
          else
            {
              AssertThrow(ops[a].eigenvalues.size() == ops[a].n, dealii::ExcInternalError());
              scale /= ops[a].normalization;
            }
        }
      buffer = fftw_alloc_real(n_total);
      std::memset(buffer, 0, n_total * sizeof(double));

      // Guru interface: transform the diagonalized axes, loop over the tridiagonal one.
      std::vector<fftw_iodim>    dims, loops;
      std::vector<fftw_r2r_kind> fwd, bwd;
      std::size_t                stride = 1;
      std::array<std::size_t, dim> strides;
      for (unsigned int a = 0; a < dim; ++a)
        {
          strides[a] = stride;
          stride *= ops[a].n;
        }
      // FFTW wants the slowest axis first; our last axis is the slowest.
      for (int a = dim - 1; a >= 0; --a)
        {
          fftw_iodim d;
          d.n  = ops[a].n;
          d.is = d.os = strides[a];
          if (ops[a].tridiagonal)
            loops.push_back(d);
          else
            {
              dims.push_back(d);
              fwd.push_back(ops[a].forward);
              bwd.push_back(ops[a].backward);
            }
        }
      if (!dims.empty())
        {
          forward_plan  = fftw_plan_guru_r2r(dims.size(), dims.data(), loops.size(), loops.data(),
                                            buffer, buffer, fwd.data(), fftw_flags);
          backward_plan = fftw_plan_guru_r2r(dims.size(), dims.data(), loops.size(), loops.data(),
                                             buffer, buffer, bwd.data(), fftw_flags);
          AssertThrow(forward_plan && backward_plan,
                      dealii::ExcMessage("FFTW could not plan the separable solver"));
        }
      std::memset(buffer, 0, n_total * sizeof(double));
      if (tridiagonal_axis >= 0)
        {
          thomas_c.resize(ops[tridiagonal_axis].n);
          thomas_d.resize(ops[tridiagonal_axis].n);
        }
    }


    template <int dim>
    void
    SeparableSolver<dim>::solve(const double a, const double b)
    {
      if (forward_plan)
        fftw_execute(forward_plan);

      // Pad to three axes so one loop nest serves 2D and 3D.
      std::array<unsigned int, 3>        n{{1, 1, 1}};
      std::array<const double *, 3>      lam;
      static const double                zero = 0;
      for (unsigned int d = 0; d < 3; ++d)
        lam[d] = &zero;
      for (unsigned int d = 0; d < dim; ++d)
        {
          n[d]   = ops[d].n;
          lam[d] = (ops[d].tridiagonal ? nullptr : ops[d].eigenvalues.data());
        }

      if (tridiagonal_axis < 0)
        {
          std::size_t idx = 0;
          for (unsigned int k = 0; k < n[2]; ++k)
            {
              const double lk = (dim == 3 ? lam[2][k] : 0.0);
              for (unsigned int j = 0; j < n[1]; ++j)
                {
                  const double ljk = lk + lam[1][j];
                  for (unsigned int i = 0; i < n[0]; ++i, ++idx)
                    {
                      const double den = a - b * (ljk + lam[0][i]);
                      buffer[idx]      = (den != 0.0 ? buffer[idx] * scale / den : 0.0);
                    }
                }
            }
        }
      else
        {
          // Thomas algorithm along the tridiagonal axis t for every line.
          const unsigned int  t  = tridiagonal_axis;
          const AxisOperator &op = ops[t];
          std::array<std::size_t, 3> stride{{1, 1, 1}};
          stride[0] = 1;
          stride[1] = n[0];
          stride[2] = std::size_t(n[0]) * n[1];
          std::array<unsigned int, 3> m = n;
          m[t]                          = 1;
          for (unsigned int k = 0; k < m[2]; ++k)
            for (unsigned int j = 0; j < m[1]; ++j)
              for (unsigned int i = 0; i < m[0]; ++i)
                {
                  const std::array<unsigned int, 3> l{{i, j, k}};
                  double                            shift = 0;
                  for (unsigned int d = 0; d < dim; ++d)
                    if (d != t)
                      shift += lam[d][l[d]];
                  const std::size_t base = i * stride[0] + j * stride[1] + k * stride[2];
                  const std::size_t s    = stride[t];
                  const unsigned int nt  = op.n;
                  // Forward sweep.
                  double diag0 = a - b * (shift + op.diag[0]);
                  thomas_c[0]  = (nt > 1 ? -b * op.upper[0] / diag0 : 0.0);
                  thomas_d[0]  = buffer[base] * scale / diag0;
                  for (unsigned int q = 1; q < nt; ++q)
                    {
                      const double lo  = -b * op.lower[q];
                      const double den = a - b * (shift + op.diag[q]) - lo * thomas_c[q - 1];
                      thomas_c[q]      = (q + 1 < nt ? -b * op.upper[q] / den : 0.0);
                      thomas_d[q]      = (buffer[base + q * s] * scale - lo * thomas_d[q - 1]) / den;
                    }
                  // Back substitution.
                  buffer[base + (nt - 1) * s] = thomas_d[nt - 1];
                  for (int q = int(nt) - 2; q >= 0; --q)
                    buffer[base + q * s] = thomas_d[q] - thomas_c[q] * buffer[base + (q + 1) * s];
                }
        }

      if (backward_plan)
        fftw_execute(backward_plan);
    }

    AxisDiscretization
    second_difference(const unsigned int n, const AxisEnd low, const AxisEnd high, const bool face,
                    const bool tridiagonal, const bool quadratic, const double h)
    {
      AxisDiscretization s;
      AxisOperator     &op  = s.op;
      const double      ih2 = 1.0 / (h * h);
      const double      pi  = M_PI;
      auto eig = [&](const unsigned int m, const auto &theta) {
        op.n = m;
        op.eigenvalues.resize(m);
        for (unsigned int k = 0; k < m; ++k)
          op.eigenvalues[k] = -(2.0 - 2.0 * std::cos(theta(k))) * ih2;
      };
      if (low == AxisEnd::periodic)
        {
          eig(n, [&](unsigned int k) { return 2 * pi * k / n; });
          op.forward       = FFTW_R2HC;
          op.backward      = FFTW_HC2R;
          op.normalization = n;
          s.begin          = 0;
          s.end            = n;
          return s;
        }
      const bool lD = (low == AxisEnd::dirichlet), hD = (high == AxisEnd::dirichlet);
      op.normalization = 2.0 * n;
      if (face)
        {
          // Vertex-centred along the axis: Dirichlet faces are not unknowns.
          if (lD && hD)
            {
              eig(n - 1, [&](unsigned int k) { return pi * (k + 1.0) / n; });
              op.forward = op.backward = FFTW_RODFT00;
              s.begin = 1, s.end = n;
            }
          else if (lD && !hD)
            {
              eig(n, [&](unsigned int k) { return pi * (k + 0.5) / n; });
              op.forward = FFTW_RODFT01, op.backward = FFTW_RODFT10;
              s.begin = 1, s.end = n + 1;
            }
          else if (!lD && hD)
            {
              eig(n, [&](unsigned int k) { return pi * (k + 0.5) / n; });
              op.forward = FFTW_REDFT01, op.backward = FFTW_REDFT10;
              s.begin = 0, s.end = n;
            }
          else
            {
              eig(n + 1, [&](unsigned int k) { return pi * double(k) / n; });
              op.forward = op.backward = FFTW_REDFT00;
              s.begin = 0, s.end = n + 1;
            }
          return s;
        }
      s.begin = 0;
      s.end   = n;
      if (tridiagonal)
        {
          // Cell-centred, quadratic (or linear) wall closure: not a trig
          // eigenbasis, so this axis is solved by the Thomas algorithm.
          op.tridiagonal = true;
          op.n           = n;
          op.lower.assign(n, ih2);
          op.upper.assign(n, ih2);
          op.diag.assign(n, -2 * ih2);
          const double dq = quadratic ? -4.0 : -3.0, oq = quadratic ? 4.0 / 3.0 : 1.0;
          op.diag[0]     = (lD ? dq : -1.0) * ih2;
          op.upper[0]    = (lD ? oq : 1.0) * ih2;
          op.diag[n - 1] = (hD ? dq : -1.0) * ih2;
          op.lower[n - 1] = (hD ? oq : 1.0) * ih2;
          op.lower[0]     = 0;
          op.upper[n - 1] = 0;
          return s;
        }
      if (lD && hD)
        {
          eig(n, [&](unsigned int k) { return pi * (k + 1.0) / n; });
          op.forward = FFTW_RODFT10, op.backward = FFTW_RODFT01;
        }
      else if (lD && !hD)
        {
          eig(n, [&](unsigned int k) { return pi * (k + 0.5) / n; });
          op.forward = op.backward = FFTW_RODFT11;
        }
      else if (!lD && hD)
        {
          eig(n, [&](unsigned int k) { return pi * (k + 0.5) / n; });
          op.forward = op.backward = FFTW_REDFT11;
        }
      else
        {
          eig(n, [&](unsigned int k) { return pi * double(k) / n; });
          op.forward = FFTW_REDFT10, op.backward = FFTW_REDFT01;
        }
      return s;
    }


    template class SeparableSolver<2>;
    template class SeparableSolver<3>;
  } // namespace Fluid
} // namespace fdas

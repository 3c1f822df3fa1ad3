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

    template class SeparableSolver<2>;
    template class SeparableSolver<3>;
  } // namespace Fluid
} // namespace fdas

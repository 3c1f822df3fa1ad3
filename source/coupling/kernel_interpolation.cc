#include <deal.II/base/exceptions.h>

#include <fdas/coupling/kernel_interpolation.h>

#include <cmath>
#include <sstream>

namespace fdas
{
  namespace Coupling
  {
    template <int dim>
    void
    KernelInterpolation<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "Delta kernel",
        "smoothed 2-point",
        PluginRegistry<DeltaKernel<dim>>::selection(),
        PluginRegistry<DeltaKernel<dim>>::documentation(
          "regularized delta function for interpolation and spreading"));
      PluginRegistry<DeltaKernel<dim>>::declare_parameters(prm);
    }


    template <int dim>
    void
    KernelInterpolation<dim>::parse_parameters(dealii::ParameterHandler &prm,
                                               const std::string        &path)
    {
      const std::string name = prm.get("Delta kernel");
      select_kernel(name, path);
      prm.enter_subsection(name);
      the_kernel->parse_parameters(prm);
      prm.leave_subsection();
    }


    template <int dim>
    void
    KernelInterpolation<dim>::select_kernel(const std::string &name,
                                            const std::string &path)
    {
      the_kernel = PluginRegistry<DeltaKernel<dim>>::create(name, path);
      width      = the_kernel->support();
    }


    template <int dim>
    void
    KernelInterpolation<dim>::reinit(
      const Fluid::Lattice<dim>             &L,
      const std::vector<dealii::Point<dim>> &markers,
      const MPI_Comm                         comm)
    {
      AssertThrow(the_kernel,
                  dealii::ExcMessage(
                    "KernelInterpolation: no kernel selected"));
      mpi_comm = comm;
      n_mark   = markers.size();
      inv_hd   = std::pow(L.h, -double(dim));
      offsets.resize(n_mark * dim * width);
      weights.resize(n_mark * dim * width);
      const double half = 0.5 * width - 1.0;
      for (std::size_t m = 0; m < n_mark; ++m)
        for (unsigned int a = 0; a < dim; ++a)
          {
            // s: marker position in grid units of this lattice (logical index
            // space).
            const double s    = (markers[m][a] - L.first_point[a]) / L.h;
            const int    base = int(std::floor(s - half));
            for (unsigned int j = 0; j < width; ++j)
              {
                int l = base + int(j);
                if (L.period[a] > 0)
                  l = ((l % int(L.period[a])) + int(L.period[a])) %
                      int(L.period[a]);
                const int         st = l - L.first_index[a] + int(L.n_ghost);
                const std::size_t k  = (m * dim + a) * width + j;
                // The grid ends (plus ghost layers) bound the support on a
                // non-periodic axis.
                const bool outside_domain =
                  L.period[a] == 0 &&
                  (l < -int(L.n_ghost) || l >= int(L.n_global[a] + L.n_ghost));
                if (outside_domain)
                  {
                    std::ostringstream msg;
                    msg
                      << "marker " << m << " at " << markers[m]
                      << " is outside the fluid grid (its kernel support leaves the ghost layer along axis "
                      << a << "); enlarge the fluid box.";
                    AssertThrow(false, dealii::ExcMessage(msg.str()));
                  }
                // Points of another rank's slab get zero weight here (owner
                // computes).
                const bool owned =
                  (l >= L.owned_begin[a] && l < L.owned_end[a]);
                offsets[k] = owned ? std::size_t(st) * L.stride[a] : 0;
                weights[k] = owned ? the_kernel->phi(s - (base + int(j))) : 0.0;
              }
          }
    }


    template <int dim>
    void
    KernelInterpolation<dim>::interpolate(const std::vector<double> &field,
                                          std::vector<double> &values) const
    {
      values.resize(n_mark);
      const unsigned int w = width;
      for (std::size_t m = 0; m < n_mark; ++m)
        {
          const std::size_t *o  = &offsets[m * dim * w];
          const double      *wt = &weights[m * dim * w];
          double             v  = 0;
          if constexpr (dim == 2)
            {
              for (unsigned int j = 0; j < w; ++j)
                {
                  double r = 0;
                  for (unsigned int i = 0; i < w; ++i)
                    r += wt[i] * field[o[i] + o[w + j]];
                  v += wt[w + j] * r;
                }
            }
          else
            {
              for (unsigned int k = 0; k < w; ++k)
                for (unsigned int j = 0; j < w; ++j)
                  {
                    double r = 0;
                    for (unsigned int i = 0; i < w; ++i)
                      r += wt[i] * field[o[i] + o[w + j] + o[2 * w + k]];
                    v += wt[2 * w + k] * wt[w + j] * r;
                  }
            }
          values[m] = v;
        }
      int n_ranks = 1;
      MPI_Comm_size(mpi_comm, &n_ranks);
      if (n_ranks > 1)
        MPI_Allreduce(
          MPI_IN_PLACE, values.data(), n_mark, MPI_DOUBLE, MPI_SUM, mpi_comm);
    }


    template <int dim>
    void
    KernelInterpolation<dim>::spread(const std::vector<double> &values,
                                     const std::vector<double> &JxW,
                                     std::vector<double>       &field) const
    {
      AssertThrow(values.size() == n_mark && JxW.size() == n_mark,
                  dealii::ExcMessage(
                    "spread: values and JxW need one entry per marker"));
      const unsigned int w = width;
      for (std::size_t m = 0; m < n_mark; ++m)
        {
          const std::size_t *o  = &offsets[m * dim * w];
          const double      *wt = &weights[m * dim * w];
          const double       F  = values[m] * JxW[m] * inv_hd;
          if constexpr (dim == 2)
            {
              for (unsigned int j = 0; j < w; ++j)
                {
                  const double fj = F * wt[w + j];
                  for (unsigned int i = 0; i < w; ++i)
                    field[o[i] + o[w + j]] += fj * wt[i];
                }
            }
          else
            {
              for (unsigned int k = 0; k < w; ++k)
                for (unsigned int j = 0; j < w; ++j)
                  {
                    const double fjk = F * wt[2 * w + k] * wt[w + j];
                    for (unsigned int i = 0; i < w; ++i)
                      field[o[i] + o[w + j] + o[2 * w + k]] += fjk * wt[i];
                  }
            }
        }
    }

    template class KernelInterpolation<2>;
    template class KernelInterpolation<3>;
  } // namespace Coupling
} // namespace fdas

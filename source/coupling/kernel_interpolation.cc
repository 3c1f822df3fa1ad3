#include <deal.II/base/exceptions.h>
#include <deal.II/base/parallel.h>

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
    int
    KernelInterpolation<dim>::support_begin(const Fluid::Lattice<dim> &L,
                                            const double               x,
                                            const unsigned int         a) const
    {
      // s: the coordinate in grid units of this lattice (logical index space).
      const double s = (x - L.first_point[a]) / L.h;
      return int(std::floor(s - (0.5 * width - 1.0)));
    }


    template <int dim>
    bool
    KernelInterpolation<dim>::support_inside(const Fluid::Lattice<dim> &L,
                                             const dealii::Point<dim>  &X) const
    {
      for (unsigned int a = 0; a < dim; ++a)
        {
          // The grid ends (plus ghost layers) bound the support on a
          // non-periodic axis.
          const int base = support_begin(L, X[a], a);
          if (L.period[a] == 0 &&
              (base < -int(L.n_ghost) ||
               base + int(width) > int(L.n_global[a] + L.n_ghost)))
            return false;
        }
      return true;
    }


    template <int dim>
    std::string
    KernelInterpolation<dim>::outside_message(const Fluid::Lattice<dim> &L,
                                              const dealii::Point<dim>  &X,
                                              const std::size_t m) const
    {
      if (support_inside(L, X))
        return "";
      for (unsigned int a = 0; a < dim; ++a)
        {
          const int base = support_begin(L, X[a], a);
          if (L.period[a] == 0 &&
              (base < -int(L.n_ghost) ||
               base + int(width) > int(L.n_global[a] + L.n_ghost)))
            {
              std::ostringstream msg;
              msg
                << "marker " << m << " at " << X
                << " is outside the fluid grid (its kernel support leaves the ghost layer along axis "
                << a << "); enlarge the fluid box.";
              return msg.str();
            }
        }
      return "";
    }


    template <int dim>
    void
    KernelInterpolation<dim>::reinit(
      const Fluid::Lattice<dim>             &L,
      const std::vector<dealii::Point<dim>> &markers,
      const MPI_Comm                         comm,
      const unsigned int                     n_threads)
    {
      AssertThrow(the_kernel,
                  dealii::ExcMessage(
                    "KernelInterpolation: no kernel selected"));
      mpi_comm = comm;
      n_mark   = markers.size();
      inv_hd   = std::pow(L.h, -double(dim));
      offsets.resize(n_mark * dim * width);
      weights.resize(n_mark * dim * width);
      auto markers_in = [&](const std::size_t begin, const std::size_t end) {
        for (std::size_t m = begin; m < end; ++m)
          {
            AssertThrow(support_inside(L, markers[m]),
                        dealii::ExcMessage(outside_message(L, markers[m], m)));
            for (unsigned int a = 0; a < dim; ++a)
              {
                const double s    = (markers[m][a] - L.first_point[a]) / L.h;
                const int    base = support_begin(L, markers[m][a], a);
                for (unsigned int j = 0; j < width; ++j)
                  {
                    int l = base + int(j);
                    if (L.period[a] > 0)
                      l = ((l % int(L.period[a])) + int(L.period[a])) %
                          int(L.period[a]);
                    const int st        = l - L.first_index[a] + int(L.n_ghost);
                    const std::size_t k = (m * dim + a) * width + j;
                    // Points of another rank's slab get zero weight here (owner
                    // computes).
                    const bool owned =
                      (l >= L.owned_begin[a] && l < L.owned_end[a]);
                    offsets[k] = owned ? std::size_t(st) * L.stride[a] : 0;
                    weights[k] =
                      owned ? the_kernel->phi(s - (base + int(j))) : 0.0;
                  }
              }
          }
      };
      if (n_threads > 1 && n_mark > 512)
        dealii::parallel::apply_to_subranges(std::size_t(0),
                                             n_mark,
                                             markers_in,
                                             256);
      else
        markers_in(0, n_mark);
    }


    template <int dim>
    template <typename ValueAt>
    inline double
    KernelInterpolation<dim>::interpolate_marker(const std::size_t m,
                                                 const ValueAt &value_at) const
    {
      const unsigned int w  = width;
      const std::size_t *o  = &offsets[m * dim * w];
      const double      *wt = &weights[m * dim * w];
      double             v  = 0;
      if constexpr (dim == 2)
        {
          for (unsigned int j = 0; j < w; ++j)
            {
              double r = 0;
              for (unsigned int i = 0; i < w; ++i)
                r += wt[i] * value_at(o[i] + o[w + j]);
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
                  r += wt[i] * value_at(o[i] + o[w + j] + o[2 * w + k]);
                v += wt[2 * w + k] * wt[w + j] * r;
              }
        }
      return v;
    }


    template <int dim>
    void
    KernelInterpolation<dim>::interpolate(const std::vector<double> &field,
                                          std::vector<double> &values) const
    {
      values.resize(n_mark);
      interpolate_local(field, values.data());
      int n_ranks = 1;
      MPI_Comm_size(mpi_comm, &n_ranks);
      if (n_ranks > 1)
        MPI_Allreduce(
          MPI_IN_PLACE, values.data(), n_mark, MPI_DOUBLE, MPI_SUM, mpi_comm);
    }


    template <int dim>
    void
    KernelInterpolation<dim>::interpolate_local(
      const std::vector<double> &field,
      double                    *values,
      const unsigned int         stride,
      const std::size_t          shift,
      const double               scale) const
    {
      const double *f = field.data();
      if (shift == 0)
        {
          const auto at = [f](const std::size_t i) { return f[i]; };
          for (std::size_t m = 0; m < n_mark; ++m)
            values[m * stride] = scale * interpolate_marker(m, at);
        }
      else
        {
          // Zero-weight entries point at storage 0, so i + shift stays stored.
          const auto difference = [f, shift](const std::size_t i) {
            return f[i + shift] - f[i];
          };
          for (std::size_t m = 0; m < n_mark; ++m)
            values[m * stride] = scale * interpolate_marker(m, difference);
        }
    }


    template <int dim>
    template <typename ForceOf>
    inline void
    KernelInterpolation<dim>::spread_markers(const ForceOf       &force_of,
                                             std::vector<double> &field) const
    {
      const unsigned int w = width;
      for (std::size_t m = 0; m < n_mark; ++m)
        {
          const std::size_t *o  = &offsets[m * dim * w];
          const double      *wt = &weights[m * dim * w];
          const double       F  = force_of(m) * inv_hd;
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


    template <int dim>
    void
    KernelInterpolation<dim>::spread(const std::vector<double> &values,
                                     const std::vector<double> &JxW,
                                     std::vector<double>       &field) const
    {
      AssertThrow(values.size() == n_mark && JxW.size() == n_mark,
                  dealii::ExcMessage(
                    "spread: values and JxW need one entry per marker"));
      spread_markers([&](const std::size_t m) { return values[m] * JxW[m]; },
                     field);
    }


    template <int dim>
    void
    KernelInterpolation<dim>::spread_local(const double        *F,
                                           const unsigned int   stride,
                                           std::vector<double> &field) const
    {
      spread_markers([F, stride](const std::size_t m) { return F[m * stride]; },
                     field);
    }

    template class KernelInterpolation<2>;
    template class KernelInterpolation<3>;
  } // namespace Coupling
} // namespace fdas

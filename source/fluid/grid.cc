#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <fdas/core/input_error.h>
#include <fdas/fluid/grid.h>

#include <cmath>
#include <fftw3-mpi.h>
#include <sstream>

namespace fdas
{
  namespace Fluid
  {
    template <int dim>
    void
    Grid<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry(
        "Lower corner",
        dim == 2 ? "0, 0" : "0, 0, 0",
        Patterns::List(Patterns::Double(), dim, dim),
        "Lab-frame position of the lower corner of the fluid box "
        "at time 0 (it moves with the frame velocity).");
      prm.declare_entry(
        "Box size",
        dim == 2 ? "1, 1" : "1, 1, 1",
        Patterns::List(Patterns::Double(0, Patterns::Double::max_double_value),
                       dim,
                       dim),
        "Side lengths of the fluid box. Every side must be a whole "
        "multiple of the grid spacing h = (side along x) / (Cells along x).");
      prm.declare_entry(
        "Cells along x",
        "64",
        Patterns::Integer(2),
        "Number of cells along x; fixes the uniform spacing h used "
        "along every axis. Powers of two (times small primes) make "
        "the FFTs fastest.");
    }


    template <int dim>
    void
    Grid<dim>::parse_parameters(dealii::ParameterHandler &prm,
                                const std::string        &path,
                                const MPI_Comm            comm)
    {
      const auto lower = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(prm.get("Lower corner")));
      const auto size = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(prm.get("Box size")));
      dealii::Point<dim>     p;
      dealii::Tensor<1, dim> s;
      for (unsigned int a = 0; a < dim; ++a)
        {
          p[a] = lower[a];
          s[a] = size[a];
        }
      initialize(p, s, prm.get_integer("Cells along x"), comm, path);
    }


    template <int dim>
    void
    Grid<dim>::initialize(const dealii::Point<dim>     &lower,
                          const dealii::Tensor<1, dim> &size,
                          const unsigned int            n_cells_x,
                          const MPI_Comm                comm,
                          const std::string            &path)
    {
      if (n_cells_x < 2)
        throw InputError(path + "/Cells along x",
                         "need at least 2 cells along x.");
      for (unsigned int a = 0; a < dim; ++a)
        if (!(size[a] > 0))
          throw InputError(path + "/Box size",
                           "every side length must be positive.");
      spacing  = size[0] / n_cells_x;
      cells[0] = n_cells_x;
      for (unsigned int a = 1; a < dim; ++a)
        {
          const double ratio = size[a] / spacing;
          const double n     = std::round(ratio);
          // The fast solvers need one h along every axis: reject, do not round.
          if (n < 2 || std::abs(ratio - n) > 1e-10 * ratio)
            {
              std::ostringstream s;
              s.precision(12);
              s << "side " << a << " has length " << size[a]
                << ", which is not a whole multiple of the grid spacing h = "
                << spacing << " (ratio " << ratio
                << "); the grid must have equal spacing in every direction. Change "
                   "'Box size' or 'Cells along x' so that every side is an integer "
                   "number (>= 2) of cells of size h.";
              throw InputError(path + "/Box size", s.str());
            }
          cells[a] = static_cast<unsigned int>(n);
        }
      lower_corner = lower;

      // Slab decomposition along the last axis as FFTW-MPI would choose it.
      int mpi_initialized = 0;
      MPI_Initialized(&mpi_initialized);
      n_mpi_ranks =
        mpi_initialized ? dealii::Utilities::MPI::n_mpi_processes(comm) : 1;
      local_begin = 0;
      local_end   = cells[dim - 1];
      if (n_mpi_ranks > 1)
        {
          static bool fftw_mpi_ready = false;
          if (!fftw_mpi_ready)
            {
              fftw_mpi_init();
              fftw_mpi_ready = true;
            }
          ptrdiff_t n[dim];
          for (unsigned int a = 0; a < dim; ++a)
            n[a] = cells[dim - 1 - a];
          ptrdiff_t local_n0 = 0, local_0_start = 0;
          fftw_mpi_local_size_many(
            dim, n, 1, FFTW_MPI_DEFAULT_BLOCK, comm, &local_n0, &local_0_start);
          local_begin = local_0_start;
          local_end   = local_0_start + local_n0;
        }
    }


    template <int dim>
    Lattice<dim>
    Grid<dim>::lattice(const unsigned int           c,
                       const std::array<bool, dim> &periodic) const
    {
      Lattice<dim> L;
      L.h                = spacing;
      L.n_ghost          = n_ghost;
      std::size_t stride = 1;
      for (unsigned int a = 0; a < dim; ++a)
        {
          const bool         face = (a == c);
          const bool         slab = (a == dim - 1);
          const unsigned int n_local =
            slab ? local_end - local_begin : cells[a];
          L.n_stored[a]      = n_local + (face ? 1 : 0) + 2 * n_ghost;
          L.first_index[a]   = slab ? int(local_begin) : 0;
          const int n_points = cells[a] + (face ? 1 : 0);
          L.n_global[a]      = n_points;
          L.owned_begin[a] =
            (slab && local_begin > 0) ? int(local_begin) : -int(n_ghost);
          L.owned_end[a] = (slab && local_end < cells[a]) ?
                             int(local_end) :
                             n_points + int(n_ghost);
          L.stride[a]    = stride;
          stride *= L.n_stored[a];
          L.period[a]      = periodic[a] ? cells[a] : 0;
          L.first_point[a] = lower_corner[a] + (face ? 0.0 : 0.5 * spacing);
        }
      return L;
    }


    template <int dim>
    std::size_t
    Grid<dim>::n_total_cells() const
    {
      std::size_t n = 1;
      for (unsigned int a = 0; a < dim; ++a)
        n *= cells[a];
      return n;
    }

    template class Grid<2>;
    template class Grid<3>;
    template struct Lattice<2>;
    template struct Lattice<3>;
  } // namespace Fluid
} // namespace fdas

#ifndef fdas_fluid_grid_h
#define fdas_fluid_grid_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <cstddef>
#include <string>

namespace fdas
{
  namespace Fluid
  {
    /**
     * One staggered family of grid points (a velocity component on its faces,
     * or the pressure at cell centres), stored x-fastest with ghost layers.
     * Storage index of the logical multi-index l (l may be negative in the
     * ghost layer): sum_a (l[a] - first_index[a] + n_ghost) * stride[a]; in
     * parallel a rank stores its slab of the last axis (first_index = the
     * slab's first cell) plus the ghost layers.
     */
    template <int dim>
    struct Lattice
    {
      /// Points stored per axis, ghost layers included.
      std::array<unsigned int, dim> n_stored;
      /// Storage stride per axis (stride[0] = 1).
      std::array<std::size_t, dim> stride;
      /// Number of distinct points on a periodic axis, 0 on a non-periodic one.
      std::array<unsigned int, dim> period;
      /// Lab-frame position of logical index 0 (ghosts excluded).
      dealii::Point<dim> first_point;
      /// Grid spacing.
      double h = 0;
      /// Width of the ghost layer on each side.
      unsigned int n_ghost = 0;
      /// Logical index of the first stored non-ghost point per axis (slab start
      /// on the last axis).
      std::array<int, dim> first_index{};
      /// Logical range [owned_begin, owned_end) of the points this rank owns
      /// (ghosts beyond a physical boundary included; on the slab axis the slab
      /// only).
      std::array<int, dim> owned_begin{}, owned_end{};
      /// Number of logical points per axis of the whole grid (cells, or cells +
      /// 1 for faces).
      std::array<unsigned int, dim> n_global{};

      /// Total number of stored values.
      std::size_t
      size() const
      {
        std::size_t s = 1;
        for (unsigned int a = 0; a < dim; ++a)
          s *= n_stored[a];
        return s;
      }

      /// Storage index of a logical multi-index (ghost indices allowed).
      std::size_t
      index(const std::array<int, dim> &l) const
      {
        std::size_t s = 0;
        for (unsigned int a = 0; a < dim; ++a)
          s += static_cast<std::size_t>(l[a] - first_index[a] +
                                        static_cast<int>(n_ghost)) *
               stride[a];
        return s;
      }

      /// Lab-frame position of a logical multi-index.
      dealii::Point<dim>
      position(const std::array<int, dim> &l) const
      {
        dealii::Point<dim> p = first_point;
        for (unsigned int a = 0; a < dim; ++a)
          p[a] += l[a] * h;
        return p;
      }
    };

    /**
     * A uniform Cartesian grid of n_0 x ... x n_{dim-1} cells of spacing h
     * (equal in every direction) over a box whose origin moves with the frame
     * velocity. Parallel layout: slabs along the last axis, as FFTW-MPI
     * decomposes it (the storage is x-fastest, so FFTW sees the axes reversed
     * and splits its first = our last axis); serial runs have one slab.
     */
    template <int dim>
    class Grid
    {
    public:
      /// Ghost layers on every side: the 4-point kernel needs 2, the
      /// stencils 1.
      static constexpr unsigned int n_ghost = 2;

      /// Declares "Lower corner", "Box size", "Cells along x" in the current
      /// subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads the current subsection and calls initialize(); @p path names it
      /// in errors.
      void
      parse_parameters(dealii::ParameterHandler &prm,
                       const std::string        &path = "Fluid/Grid",
                       const MPI_Comm            comm = MPI_COMM_WORLD);

      /**
       * Sets up a box with lower corner @p lower and side lengths @p size,
       * n_cells_x cells along x. Throws InputError if another side is not a
       * whole multiple of h = size[0]/n_cells_x (1e-10 relative).
       */
      void
      initialize(const dealii::Point<dim>     &lower,
                 const dealii::Tensor<1, dim> &size,
                 const unsigned int            n_cells_x,
                 const MPI_Comm                comm = MPI_COMM_WORLD,
                 const std::string            &path = "Fluid/Grid");

      /// Grid spacing.
      double
      h() const
      {
        return spacing;
      }

      /// Cells along axis @p a.
      unsigned int
      n_cells(const unsigned int a) const
      {
        return cells[a];
      }

      /// Side length along axis @p a.
      double
      length(const unsigned int a) const
      {
        return cells[a] * spacing;
      }

      /// Current lab-frame position of the lower corner.
      const dealii::Point<dim> &
      origin() const
      {
        return lower_corner;
      }

      /// Moves the frame: origin += U dt.
      void
      move_origin(const dealii::Tensor<1, dim> &U, const double dt)
      {
        lower_corner += U * dt;
      }

      /// Puts the frame at @p origin (a resumed run).
      void
      set_origin(const dealii::Point<dim> &origin)
      {
        lower_corner = origin;
      }

      /// First cell (along the last axis) of this rank's slab.
      unsigned int
      slab_begin() const
      {
        return local_begin;
      }

      /// One past the last cell of this rank's slab.
      unsigned int
      slab_end() const
      {
        return local_end;
      }

      /// Number of MPI ranks sharing the grid.
      unsigned int
      n_ranks() const
      {
        return n_mpi_ranks;
      }

      /**
       * The lattice of velocity component @p c (faces normal to axis c:
       * n_c + 1 points along c, n_a cell centres along the other axes), or
       * of the pressure (cell centres) if @p c == dim. @p periodic marks the
       * periodic axes (their duplicate end point is not counted in period).
       * Along the last axis only this rank's slab is stored (for a face
       * lattice, faces slab_begin..slab_end, the last one shared).
       */
      Lattice<dim>
      lattice(const unsigned int           c,
              const std::array<bool, dim> &periodic) const;

      /// Number of cells of the whole grid.
      std::size_t
      n_total_cells() const;

    private:
      double                        spacing = 0;
      std::array<unsigned int, dim> cells{};
      dealii::Point<dim>            lower_corner;
      unsigned int                  local_begin = 0, local_end = 0;
      unsigned int                  n_mpi_ranks = 1;
    };
  } // namespace Fluid
} // namespace fdas

#endif

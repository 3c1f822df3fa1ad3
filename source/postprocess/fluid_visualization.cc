#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fdas/core/input_error.h>
#include <fdas/core/simulator.h>
#include <fdas/postprocess/fluid_fields.h>
#include <fdas/postprocess/interface.h>

#include <fstream>
#include <iomanip>
#include <sstream>

namespace fdas
{
  namespace Postprocess
  {
    /**
     * ParaView output of the fluid grid: one VTK RectilinearGrid piece
     * (fluid-NNNNN.R.vtr) per rank and time, assembled by fluid-NNNNN.pvtr and
     * the series fluid.pvd; fields as cell data at the cell centres:
     * velocity (face values averaged to the centre), pressure, vorticity
     * (edge values averaged; a scalar in 2D). Only the fields listed are
     * written. The rigid-body markers go to markers-NNNNN.vtu (points with
     * their weight JxW), series markers.pvd.
     */
    template <int dim>
    class FluidVisualization : public Interface<dim>
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Fields",
                          "velocity, pressure, vorticity",
                          dealii::Patterns::MultipleSelection(
                            "velocity|pressure|vorticity"),
                          "Grid fields to write; only these are written.");
        prm.declare_entry(
          "Output interval",
          "0",
          dealii::Patterns::Double(0),
          "Write at the first statistics step at or after every multiple of this "
          "time (0: at every statistics step).");
        prm.declare_entry(
          "Write markers",
          "true",
          dealii::Patterns::Bool(),
          "Also write the rigid-body markers as points (markers.pvd).");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        for (const auto &f :
             dealii::Utilities::split_string_list(prm.get("Fields")))
          {
            write_velocity |= (f == "velocity");
            write_pressure |= (f == "pressure");
            write_vorticity |= (f == "vorticity");
          }
        interval      = prm.get_double("Output interval");
        write_markers = prm.get_bool("Write markers");
      }

      void
      initialize(const Simulator<dim> &sim) override
      {
        if (sim.fluid() == nullptr)
          throw InputError(
            "Postprocess/List of postprocessors",
            "'fluid visualization' needs the fluid; set 'Enable fluid = true'");
      }

      void
      execute(const Simulator<dim> &sim, Statistics &) override
      {
        if (interval > 0 && sim.time() < next_time - 1e-12 * interval &&
            !sim.is_last_step())
          return;
        if (interval > 0)
          while (next_time <= sim.time() + 1e-12 * interval)
            next_time += interval;
        const auto        &fluid = *sim.fluid();
        const unsigned int rank =
          dealii::Utilities::MPI::this_mpi_process(sim.communicator());
        const unsigned int nproc =
          dealii::Utilities::MPI::n_mpi_processes(sim.communicator());
        const std::string stem =
          "fluid-" + dealii::Utilities::int_to_string(count, 5);
        const auto          &g = fluid.grid();
        std::array<int, dim> lo, hi;
        cells<dim>(fluid, lo, hi);

        auto extent = [&](const std::array<int, dim> &a,
                          const std::array<int, dim> &b) {
          std::ostringstream e;
          for (unsigned int d = 0; d < 3; ++d)
            e << (d ? " " : "") << (d < dim ? a[d] : 0) << ' '
              << (d < dim ? b[d] : 0);
          return e.str();
        };
        std::array<int, dim> glo{}, ghi;
        for (unsigned int d = 0; d < dim; ++d)
          ghi[d] = g.n_cells(d);
        std::array<int, dim> plo = lo, phi = hi; // point extents
        std::ostringstream   pieces;
        {
          std::ofstream out(sim.output_directory() + "/" + stem + "." +
                            std::to_string(rank) + ".vtr");
          out << std::setprecision(8);
          out
            << "<?xml version=\"1.0\"?>\n<VTKFile type=\"RectilinearGrid\" version=\"0.1\">\n"
            << "<RectilinearGrid WholeExtent=\"" << extent(plo, phi)
            << "\">\n<Piece Extent=\"" << extent(plo, phi)
            << "\">\n<Coordinates>\n";
          for (unsigned int d = 0; d < 3; ++d)
            {
              out << "<DataArray type=\"Float64\" format=\"ascii\">\n";
              if (d < dim)
                for (int i = plo[d]; i <= phi[d]; ++i)
                  out << g.origin()[d] + i * g.h() << ' ';
              else
                out << 0;
              out << "\n</DataArray>\n";
            }
          out << "</Coordinates>\n<CellData>\n";
          if (write_velocity)
            {
              out
                << "<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
              for_each_index<dim>(lo, hi, [&](const std::array<int, dim> &l) {
                for (unsigned int c = 0; c < 3; ++c)
                  {
                    double v = 0;
                    if (c < dim)
                      {
                        const auto          &L = fluid.lattice(c);
                        std::array<int, dim> r = l;
                        r[c] += 1;
                        v = 0.5 * (fluid.velocity(c)[L.index(l)] +
                                   fluid.velocity(c)[L.index(r)]);
                      }
                    out << v << ' ';
                  }
              });
              out << "\n</DataArray>\n";
            }
          if (write_pressure)
            {
              out
                << "<DataArray type=\"Float64\" Name=\"pressure\" format=\"ascii\">\n";
              const auto &L = fluid.lattice(dim);
              for_each_index<dim>(lo, hi, [&](const std::array<int, dim> &l) {
                out << fluid.pressure()[L.index(l)] << ' ';
              });
              out << "\n</DataArray>\n";
            }
          if (write_vorticity)
            {
              const unsigned int nc = (dim == 2 ? 1 : 3);
              out
                << "<DataArray type=\"Float64\" Name=\"vorticity\" NumberOfComponents=\""
                << nc << "\" format=\"ascii\">\n";
              for_each_index<dim>(lo, hi, [&](const std::array<int, dim> &l) {
                for (unsigned int k = 0; k < nc; ++k)
                  {
                    // Average over the edges of the cell parallel to axis k
                    // (2D: the 4 corners).
                    const unsigned int i = (dim == 2 ? 0 : (k + 1) % 3),
                                       j = (dim == 2 ? 1 : (k + 2) % 3);
                    double w             = 0;
                    for (unsigned int s = 0; s < 4; ++s)
                      {
                        std::array<int, dim> m = l;
                        m[i] += s % 2;
                        m[j] += s / 2;
                        w += 0.25 * vorticity<dim>(fluid, m, k);
                      }
                    out << w << ' ';
                  }
              });
              out << "\n</DataArray>\n";
            }
          out << "</CellData>\n</Piece>\n</RectilinearGrid>\n</VTKFile>\n";
        }
        // Piece extents of all ranks for the .pvtr.
        std::vector<int> mine(2 * dim);
        for (unsigned int d = 0; d < dim; ++d)
          {
            mine[2 * d]     = plo[d];
            mine[2 * d + 1] = phi[d];
          }
        std::vector<int> all(2 * dim * nproc);
        MPI_Gather(mine.data(),
                   2 * dim,
                   MPI_INT,
                   all.data(),
                   2 * dim,
                   MPI_INT,
                   0,
                   sim.communicator());
        if (rank == 0)
          {
            std::ofstream out(sim.output_directory() + "/" + stem + ".pvtr");
            out
              << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PRectilinearGrid\" version=\"0.1\">\n"
              << "<PRectilinearGrid WholeExtent=\"" << extent(glo, ghi)
              << "\" GhostLevel=\"0\">\n"
              << "<PCoordinates>\n";
            for (unsigned int d = 0; d < 3; ++d)
              out << "<PDataArray type=\"Float64\"/>\n";
            out << "</PCoordinates>\n<PCellData>\n";
            if (write_velocity)
              out
                << "<PDataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\"/>\n";
            if (write_pressure)
              out << "<PDataArray type=\"Float64\" Name=\"pressure\"/>\n";
            if (write_vorticity)
              out
                << "<PDataArray type=\"Float64\" Name=\"vorticity\" NumberOfComponents=\""
                << (dim == 2 ? 1 : 3) << "\"/>\n";
            out << "</PCellData>\n";
            for (unsigned int r = 0; r < nproc; ++r)
              {
                std::array<int, dim> a, b;
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    a[d] = all[2 * dim * r + 2 * d];
                    b[d] = all[2 * dim * r + 2 * d + 1];
                  }
                out << "<Piece Extent=\"" << extent(a, b) << "\" Source=\""
                    << stem << '.' << r << ".vtr\"/>\n";
              }
            out << "</PRectilinearGrid>\n</VTKFile>\n";
            series.emplace_back(sim.time(), stem + ".pvtr");
            write_pvd(sim.output_directory() + "/fluid.pvd", series);
          }
        if (write_markers && !sim.immersed_bodies().empty())
          write_marker_pieces(sim, rank, nproc);
        ++count;
      }

    private:
      /**
       * Every rank writes its own markers (of every body) as one piece,
       * markers-N.R.vtu, with their weight, body index and multiplier; rank 0
       * the .pvtu that joins them and markers.pvd.
       */
      void
      write_marker_pieces(const Simulator<dim> &sim,
                          const unsigned int    rank,
                          const unsigned int    nproc)
      {
        const std::string mstem =
          "markers-" + dealii::Utilities::int_to_string(count, 5);
        {
          std::ofstream m(sim.output_directory() + "/" + mstem + "." +
                          std::to_string(rank) + ".vtu");
          std::size_t   n = 0;
          for (const auto &b : sim.immersed_bodies())
            n += b->markers().size();
          m << std::setprecision(10)
            << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
            << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << n
            << "\" NumberOfCells=\"" << n
            << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
          for (const auto &b : sim.immersed_bodies())
            for (const auto &x : b->markers())
              m << x[0] << ' ' << x[1] << ' ' << (dim == 3 ? x[dim - 1] : 0.0)
                << '\n';
          m << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
          for (std::size_t i = 0; i < n; ++i)
            m << i << ' ';
          m << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
          for (std::size_t i = 0; i < n; ++i)
            m << i + 1 << ' ';
          m << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
          for (std::size_t i = 0; i < n; ++i)
            m << "1 ";
          m << "\n</DataArray>\n</Cells>\n<PointData>\n<DataArray type=\"Float64\" Name=\"JxW\" format=\"ascii\">\n";
          for (const auto &b : sim.immersed_bodies())
            for (const double w : b->weights())
              m << w << ' ';
          m << "\n</DataArray>\n<DataArray type=\"Float64\" Name=\"multiplier\" NumberOfComponents=\"3\" format=\"ascii\">\n";
          for (const auto &b : sim.immersed_bodies())
            for (std::size_t i = 0; i < b->markers().size(); ++i)
              m << b->multiplier()[0][i] << ' ' << b->multiplier()[1][i] << ' '
                << (dim == 3 ? b->multiplier()[dim - 1][i] : 0.0) << '\n';
          m << "\n</DataArray>\n<DataArray type=\"Int32\" Name=\"body\" format=\"ascii\">\n";
          int id = 0;
          for (const auto &b : sim.immersed_bodies())
            {
              for (std::size_t i = 0; i < b->markers().size(); ++i)
                m << id << ' ';
              ++id;
            }
          m << "\n</DataArray>\n</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
        }
        if (rank != 0)
          return;
        std::ofstream p(sim.output_directory() + "/" + mstem + ".pvtu");
        p << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\">\n"
          << "<PUnstructuredGrid GhostLevel=\"0\">\n<PPoints>\n"
          << "<PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n"
          << "</PPoints>\n<PPointData>\n"
          << "<PDataArray type=\"Float64\" Name=\"JxW\"/>\n"
          << "<PDataArray type=\"Float64\" Name=\"multiplier\" NumberOfComponents=\"3\"/>\n"
          << "<PDataArray type=\"Int32\" Name=\"body\"/>\n</PPointData>\n";
        for (unsigned int r = 0; r < nproc; ++r)
          p << "<Piece Source=\"" << mstem << '.' << r << ".vtu\"/>\n";
        p << "</PUnstructuredGrid>\n</VTKFile>\n";
        marker_series.emplace_back(sim.time(), mstem + ".pvtu");
        write_pvd(sim.output_directory() + "/markers.pvd", marker_series);
      }

      static void
      write_pvd(const std::string                                 &file,
                const std::vector<std::pair<double, std::string>> &s)
      {
        std::ofstream out(file);
        out
          << std::setprecision(10)
          << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
        for (const auto &[t, f] : s)
          out << "<DataSet timestep=\"" << t << "\" file=\"" << f << "\"/>\n";
        out << "</Collection>\n</VTKFile>\n";
      }

      bool write_velocity = false, write_pressure = false,
           write_vorticity = false, write_markers = true;
      double                                      interval = 0, next_time = 0;
      unsigned int                                count = 0;
      std::vector<std::pair<double, std::string>> series, marker_series;
    };
  } // namespace Postprocess
} // namespace fdas

FDAS_REGISTER_POSTPROCESSOR(
  fdas::Postprocess::FluidVisualization,
  "fluid visualization",
  "ParaView files of the fluid grid (velocity, pressure, vorticity: "
  "fluid.pvd of .pvtr/.vtr pieces) and of the immersed bodies' markers with "
  "their multiplier (markers.pvd)")

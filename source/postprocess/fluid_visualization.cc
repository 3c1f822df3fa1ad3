#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fdas/core/input_error.h>
#include <fdas/core/simulator.h>
#include <fdas/postprocess/fluid_fields.h>
#include <fdas/postprocess/interface.h>
#include <fdas/postprocess/vtk_xml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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
     * the series fluid.pvd; fields as cell data at the cell centres (only the
     * fields listed in 'Fields' are written):
     * - velocity: the face values averaged to the centre (cell_velocity());
     * - pressure;
     * - vorticity: the MAC edge values averaged to the centre
     *   (cell_vorticity(); a scalar, omega_z, in 2D);
     * - vorticity_magnitude: |omega| of that (2D: |omega_z|);
     * - lambda_ci: the swirling strength, the imaginary part of the complex
     *   eigenvalue pair of the velocity gradient at the centre
     *   (swirling_strength() of cell_velocity_gradient()), 0 where all
     *   eigenvalues are real.
     *
     * 'Output format' = binary (default) writes the arrays zlib-compressed
     * and base64-encoded (VtkXml; zlib level 'Compression level'), ascii as
     * text with 8 digits; 'Output precision' = single writes the fields as
     * Float32. Every piece carries the time as its TIME field.
     * With 'Slice normal' (3D) the same fields are also written on one plane
     * of cell centres, the layer of cells that contains 'Slice position'
     * along the normal when the run starts (it moves with the grid in a
     * co-moving frame), as the series fluid-slice.pvd of
     * fluid-slice-NNNNN.pvtr/.vtr (a piece per rank that holds part of the
     * plane); 'Write full grid' = false then writes only the slice. The
     * rigid-body markers go to markers-NNNNN.vtu (points with their weight
     * JxW), series markers.pvd, in the same format.
     */
    template <int dim>
    class FluidVisualization : public Interface<dim>
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry(
          "Fields",
          "velocity, pressure, vorticity",
          dealii::Patterns::MultipleSelection(
            "velocity|pressure|vorticity|vorticity magnitude|lambda ci"),
          "Grid fields to write (cell centres); only these are written. "
          "vorticity: the MAC edge vorticity averaged to the cell centre (2D: "
          "omega_z); vorticity magnitude: |omega|; lambda ci: the swirling "
          "strength, the imaginary part of the complex eigenvalue pair of the "
          "velocity gradient (second-order differences of the face values), 0 "
          "where its eigenvalues are real.");
        prm.declare_entry(
          "Slice fields",
          "",
          dealii::Patterns::Anything(),
          "The fields of the slice ('Slice normal'), from the list of "
          "'Fields' (e.g. 'vorticity' on the slice for sections of omega_z "
          "while the full grid carries only 'vorticity magnitude, lambda ci' "
          "for the vortex cores: a quarter of the size per 3D snapshot). "
          "Empty: those of 'Fields'.");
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
        prm.declare_entry(
          "Output format",
          "binary",
          dealii::Patterns::Selection("ascii|binary"),
          "binary: zlib-compressed, base64-encoded data arrays (VTK's "
          "vtkZLibDataCompressor; full double precision, a fraction of the "
          "size); ascii: text with 8 significant digits (for reading the "
          "files by eye).");
        prm.declare_entry(
          "Output precision",
          "double",
          dealii::Patterns::Selection("double|single"),
          "Precision of the grid fields (the coordinates and markers are "
          "always double): single (Float32, 7 digits, as deal.II's own VTU "
          "output) about halves a snapshot (the 3D plate's: 43 to 21 MB, "
          "write 4.1 to 2.5 s, doc/output_cost.md); double (Float64) keeps "
          "every digit for analysis scripts.");
        prm.declare_entry(
          "Compression level",
          "1",
          dealii::Patterns::Integer(0, 9),
          "zlib level of the binary arrays: 0 (stored, no compression) to 9 "
          "(smallest). 1 (default) took a quarter of the time of zlib's "
          "default 6 on a 2D beam snapshot from rest, for 3 % more bytes; "
          "the Float64 fields of a developed flow hardly compress at any "
          "level (3.5 %), and 0 then saves the zlib time "
          "(doc/output_cost.md).");
        prm.declare_entry(
          "Slice normal",
          "none",
          dealii::Patterns::Selection("none|x|y|z"),
          "3D only: also write the fields on one plane of cell centres normal "
          "to this axis (fluid-slice.pvd, small files for pictures of a "
          "section); none: no slice.");
        prm.declare_entry(
          "Slice position",
          "0",
          dealii::Patterns::Double(),
          "Coordinate of the slice along 'Slice normal' (lab frame at the "
          "start; it must lie in the grid): the plane is the centres of the "
          "layer of cells that contains it (the upper layer on a cell face), "
          "and moves with the grid if the frame moves.");
        prm.declare_entry(
          "Write full grid",
          "true",
          dealii::Patterns::Bool(),
          "Write the whole grid (fluid.pvd); false writes only the slice "
          "(needs a 'Slice normal').");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        grid_fields  = dealii::Utilities::split_string_list(prm.get("Fields"));
        slice_fields = grid_fields;
        if (!dealii::Utilities::trim(prm.get("Slice fields")).empty())
          {
            slice_fields =
              dealii::Utilities::split_string_list(prm.get("Slice fields"));
            for (const auto &f : slice_fields)
              if (f != "velocity" && f != "pressure" && f != "vorticity" &&
                  f != "vorticity magnitude" && f != "lambda ci")
                throw InputError(
                  "Postprocess/fluid visualization/Slice fields",
                  "'" + f +
                    "' is no field; choose from velocity, pressure, "
                    "vorticity, vorticity magnitude, lambda ci");
            if (prm.get("Slice normal") == "none")
              throw InputError(
                "Postprocess/fluid visualization/Slice fields",
                "is given but 'Slice normal' is none: set a slice or leave "
                "'Slice fields' empty");
          }
        interval          = prm.get_double("Output interval");
        write_markers     = prm.get_bool("Write markers");
        format            = VtkXml::parse_format(prm.get("Output format"));
        compression_level = prm.get_integer("Compression level");
        single            = prm.get("Output precision") == "single";
        write_full_grid   = prm.get_bool("Write full grid");
        slice_position    = prm.get_double("Slice position");
        const std::string normal = prm.get("Slice normal");
        slice_axis = (normal == "none" ? -1 : int(normal[0] - 'x'));
        if (slice_axis >= 0 && dim == 2)
          throw InputError("Postprocess/fluid visualization/Slice normal",
                           "a slice is a plane of a 3D grid; a 2D run's "
                           "output is already a plane: set 'none'");
        if (slice_axis < 0 && !write_full_grid)
          throw InputError(
            "Postprocess/fluid visualization/Write full grid",
            "'false' writes only the slice, but 'Slice normal' is none: "
            "choose a slice normal or set 'true'");
      }

      void
      initialize(const Simulator<dim> &sim) override
      {
        if (sim.fluid() == nullptr)
          throw InputError(
            "Postprocess/List of postprocessors",
            "'fluid visualization' needs the fluid; set 'Enable fluid = true'");
        if (slice_axis >= 0)
          {
            const auto        &g  = sim.fluid()->grid();
            const unsigned int a  = slice_axis;
            const double       x0 = g.origin()[a], x1 = x0 + g.length(a);
            if (!(slice_position >= x0 && slice_position <= x1))
              throw InputError("Postprocess/fluid visualization/Slice position",
                               short_string(slice_position) +
                                 " is outside the grid, whose " +
                                 std::string(1, char('x' + a)) + " range is [" +
                                 short_string(x0) + ", " + short_string(x1) +
                                 "]; choose a position inside it");
            slice_cell =
              std::min<int>(std::floor((slice_position - x0) / g.h()),
                            int(g.n_cells(a)) - 1);
          }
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
        const auto          &fluid = *sim.fluid();
        std::array<int, dim> lo, hi;
        cells<dim>(fluid, lo, hi);
        if (write_full_grid)
          write_grid(sim, "fluid", lo, hi, -1, series);
        if (slice_axis >= 0)
          {
            // This rank's part of the layer (empty if the layer is in
            // another rank's slab).
            const unsigned int a = slice_axis;
            lo[a]                = std::max(lo[a], slice_cell);
            hi[a]                = std::min(hi[a], slice_cell + 1);
            write_grid(sim, "fluid-slice", lo, hi, slice_axis, slice_series);
          }
        if (write_markers && !sim.immersed_bodies().empty())
          write_marker_pieces(
            sim,
            dealii::Utilities::MPI::this_mpi_process(sim.communicator()),
            dealii::Utilities::MPI::n_mpi_processes(sim.communicator()));
        ++count;
      }

    private:
      /**
       * Writes the cells [lo, hi) of this rank (none if empty) as the piece
       * NAME-NNNNN.R.vtr, rank 0 the NAME-NNNNN.pvtr of all non-empty pieces
       * and the series NAME.pvd. With @p flat_axis >= 0 the box is one layer
       * of cells along that axis, written as the plane of its cell centres.
       */
      void
      write_grid(const Simulator<dim>                        &sim,
                 const std::string                           &name,
                 const std::array<int, dim>                  &lo,
                 const std::array<int, dim>                  &hi,
                 const int                                    flat_axis,
                 std::vector<std::pair<double, std::string>> &the_series)
      {
        const auto        &fluid = *sim.fluid();
        const auto        &g     = fluid.grid();
        const unsigned int rank =
          dealii::Utilities::MPI::this_mpi_process(sim.communicator());
        const unsigned int nproc =
          dealii::Utilities::MPI::n_mpi_processes(sim.communicator());
        const std::string stem =
          name + "-" + dealii::Utilities::int_to_string(count, 5);
        bool has_cells = true;
        for (unsigned int d = 0; d < dim; ++d)
          has_cells = has_cells && lo[d] < hi[d];

        // Point extents: the cell faces, on the flat axis the layer's index.
        std::array<int, dim> plo = lo, phi = hi;
        if (flat_axis >= 0)
          phi[flat_axis] = plo[flat_axis];
        auto extent = [&](const std::array<int, dim> &a,
                          const std::array<int, dim> &b) {
          std::ostringstream e;
          for (unsigned int d = 0; d < 3; ++d)
            e << (d ? " " : "") << (d < dim ? a[d] : 0) << ' '
              << (d < dim ? b[d] : 0);
          return e.str();
        };
        if (has_cells)
          {
            std::ofstream out(sim.output_directory() + "/" + stem + "." +
                              std::to_string(rank) + ".vtr");
            out << std::setprecision(8);
            out
              << "<?xml version=\"1.0\"?>\n<VTKFile type=\"RectilinearGrid\" version=\"0.1\""
              << VtkXml::file_attributes(format) << ">\n"
              << "<RectilinearGrid WholeExtent=\"" << extent(plo, phi)
              << "\">\n";
            VtkXml::write_time_field(out, sim.time());
            out << "<Piece Extent=\"" << extent(plo, phi)
                << "\">\n<Coordinates>\n";
            for (unsigned int d = 0; d < 3; ++d)
              {
                std::vector<double> x;
                if (d < dim && int(d) == flat_axis)
                  x.push_back(g.origin()[d] + (lo[d] + 0.5) * g.h());
                else if (d < dim)
                  for (int i = plo[d]; i <= phi[d]; ++i)
                    x.push_back(g.origin()[d] + i * g.h());
                else
                  x.push_back(0);
                VtkXml::write_data_array(
                  out, format, "", 0, x, compression_level);
              }
            out << "</Coordinates>\n<CellData>\n";
            write_cell_data(fluid, lo, hi, flat_axis >= 0, out);
            out << "</CellData>\n</Piece>\n</RectilinearGrid>\n</VTKFile>\n";
          }
        // Piece extents of all ranks for the .pvtr (the last entry: whether
        // the rank has a piece).
        std::vector<int> mine(2 * dim + 1);
        for (unsigned int d = 0; d < dim; ++d)
          {
            mine[2 * d]     = plo[d];
            mine[2 * d + 1] = phi[d];
          }
        mine[2 * dim] = has_cells ? 1 : 0;
        std::vector<int> all((2 * dim + 1) * nproc);
        MPI_Gather(mine.data(),
                   2 * dim + 1,
                   MPI_INT,
                   all.data(),
                   2 * dim + 1,
                   MPI_INT,
                   0,
                   sim.communicator());
        if (rank != 0)
          return;
        // The whole grid's (or the whole plane's) extent.
        std::array<int, dim> glo{}, ghi;
        for (unsigned int d = 0; d < dim; ++d)
          ghi[d] = g.n_cells(d);
        if (flat_axis >= 0)
          glo[flat_axis] = ghi[flat_axis] = lo[flat_axis];
        std::ofstream out(sim.output_directory() + "/" + stem + ".pvtr");
        out
          << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PRectilinearGrid\" version=\"0.1\""
          << VtkXml::file_attributes(format) << ">\n"
          << "<PRectilinearGrid WholeExtent=\"" << extent(glo, ghi)
          << "\" GhostLevel=\"0\">\n"
          << "<PCoordinates>\n";
        for (unsigned int d = 0; d < 3; ++d)
          out << "<PDataArray type=\"Float64\"/>\n";
        out << "</PCoordinates>\n<PCellData>\n";
        for (const Field &f : fields(flat_axis >= 0))
          {
            out << "<PDataArray type=\"" << (single ? "Float32" : "Float64")
                << "\" Name=\"" << f.name << '"';
            if (f.n_components > 1)
              out << " NumberOfComponents=\"" << f.n_components << '"';
            out << "/>\n";
          }
        out << "</PCellData>\n";
        for (unsigned int r = 0; r < nproc; ++r)
          {
            const int *e = &all[(2 * dim + 1) * r];
            if (e[2 * dim] == 0)
              continue;
            std::array<int, dim> a, b;
            for (unsigned int d = 0; d < dim; ++d)
              {
                a[d] = e[2 * d];
                b[d] = e[2 * d + 1];
              }
            out << "<Piece Extent=\"" << extent(a, b) << "\" Source=\"" << stem
                << '.' << r << ".vtr\"/>\n";
          }
        out << "</PRectilinearGrid>\n</VTKFile>\n";
        the_series.emplace_back(sim.time(), stem + ".pvtr");
        write_pvd(sim.output_directory() + "/" + name + ".pvd", the_series);
      }

      /// A grid field.
      enum class Kind
      {
        velocity,
        pressure,
        vorticity,
        vorticity_magnitude,
        lambda_ci
      };

      /// A field written: its kind, VTK name and number of components.
      struct Field
      {
        Kind         kind;
        std::string  name;
        unsigned int n_components;
      };

      /// The fields written on the full grid or on the @p slice, in order.
      std::vector<Field>
      fields(const bool slice) const
      {
        const auto &names = slice ? slice_fields : grid_fields;
        const auto  has   = [&names](const char *n) {
          return std::find(names.begin(), names.end(), n) != names.end();
        };
        std::vector<Field> f;
        if (has("velocity"))
          f.push_back({Kind::velocity, "velocity", 3});
        if (has("pressure"))
          f.push_back({Kind::pressure, "pressure", 1});
        if (has("vorticity"))
          f.push_back({Kind::vorticity, "vorticity", dim == 2 ? 1 : 3});
        if (has("vorticity magnitude"))
          f.push_back({Kind::vorticity_magnitude, "vorticity_magnitude", 1});
        if (has("lambda ci"))
          f.push_back({Kind::lambda_ci, "lambda_ci", 1});
        return f;
      }

      /// The <DataArray>s of the fields on the cells [lo, hi).
      void
      write_cell_data(const Fluid::NavierStokesSolver<dim> &fluid,
                      const std::array<int, dim>           &lo,
                      const std::array<int, dim>           &hi,
                      const bool                            slice,
                      std::ostream                         &out) const
      {
        constexpr unsigned int nw   = (dim == 2 ? 1 : 3);
        const auto             list = fields(slice);
        // |omega| and lambda_ci from one velocity gradient per cell (its
        // antisymmetric part is cell_vorticity(), to round-off): one pass of
        // 30 reads per cell instead of 48 for |omega| and 30 more for
        // lambda_ci, the largest part of a 3D snapshot (doc/output_cost.md).
        const bool both =
          std::any_of(list.begin(),
                      list.end(),
                      [](const Field &f) {
                        return f.kind == Kind::vorticity_magnitude;
                      }) &&
          std::any_of(list.begin(), list.end(), [](const Field &f) {
            return f.kind == Kind::lambda_ci;
          });
        std::size_t n_cells = 1;
        for (unsigned int d = 0; d < dim; ++d)
          n_cells *= std::max(hi[d] - lo[d], 0);
        std::vector<double> v, lambda;
        v.reserve(3 * n_cells);
        for (const Field &f : list)
          {
            v.clear();
            if (f.kind == Kind::lambda_ci && both)
              v.swap(lambda);
            else
              for_each_index<dim>(lo, hi, [&](const std::array<int, dim> &l) {
                switch (f.kind)
                  {
                    case Kind::velocity:
                      for (unsigned int c = 0; c < 3; ++c)
                        v.push_back(c < dim ? cell_velocity<dim>(fluid, l, c) :
                                              0.0);
                      break;
                    case Kind::pressure:
                      v.push_back(
                        fluid.pressure()[fluid.lattice(dim).index(l)]);
                      break;
                    case Kind::vorticity:
                      for (unsigned int k = 0; k < nw; ++k)
                        v.push_back(cell_vorticity<dim>(fluid, l, k));
                      break;
                      case Kind::vorticity_magnitude: {
                        const auto G  = cell_velocity_gradient<dim>(fluid, l);
                        double     w2 = 0;
                        for (unsigned int k = 0; k < nw; ++k)
                          {
                            // omega_k = G[j][i] - G[i][j], (i, j, k) cyclic.
                            const unsigned int i = (dim == 2 ? 0 : (k + 1) % 3),
                                               j = (dim == 2 ? 1 : (k + 2) % 3);
                            const double w       = G[j][i] - G[i][j];
                            w2 += w * w;
                          }
                        v.push_back(std::sqrt(w2));
                        if (both)
                          lambda.push_back(swirling_strength<dim>(G));
                        break;
                      }
                    case Kind::lambda_ci:
                      v.push_back(swirling_strength<dim>(
                        cell_velocity_gradient<dim>(fluid, l)));
                      break;
                  }
              });
            const unsigned int nc = f.n_components > 1 ? f.n_components : 0;
            if (single)
              VtkXml::write_data_array(out,
                                       format,
                                       f.name,
                                       nc,
                                       std::vector<float>(v.begin(), v.end()),
                                       compression_level);
            else
              VtkXml::write_data_array(
                out, format, f.name, nc, v, compression_level);
          }
      }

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
          std::ofstream       m(sim.output_directory() + "/" + mstem + "." +
                          std::to_string(rank) + ".vtu");
          std::vector<double> x, jxw, lambda;
          std::vector<std::int32_t> body;
          std::int32_t              id = 0;
          for (const auto &b : sim.immersed_bodies())
            {
              for (std::size_t i = 0; i < b->markers().size(); ++i)
                {
                  const auto &X = b->markers()[i];
                  x.insert(x.end(), {X[0], X[1], dim == 3 ? X[dim - 1] : 0.0});
                  jxw.push_back(b->weights()[i]);
                  const auto &L = b->multiplier();
                  lambda.insert(lambda.end(),
                                {L[0][i],
                                 L[1][i],
                                 dim == 3 ? L[dim - 1][i] : 0.0});
                  body.push_back(id);
                }
              ++id;
            }
          const std::size_t         n = jxw.size();
          std::vector<std::int64_t> connectivity(n), offsets(n);
          for (std::size_t i = 0; i < n; ++i)
            {
              connectivity[i] = i;
              offsets[i]      = i + 1;
            }
          const std::vector<std::uint8_t> types(n, 1); // VTK_VERTEX
          m << std::setprecision(10)
            << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\""
            << VtkXml::file_attributes(format) << ">\n"
            << "<UnstructuredGrid>\n";
          VtkXml::write_time_field(m, sim.time());
          m << "<Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n
            << "\">\n<Points>\n";
          VtkXml::write_data_array(m, format, "", 3, x, compression_level);
          m << "</Points>\n<Cells>\n";
          VtkXml::write_data_array(
            m, format, "connectivity", 0, connectivity, compression_level);
          VtkXml::write_data_array(
            m, format, "offsets", 0, offsets, compression_level);
          VtkXml::write_data_array(
            m, format, "types", 0, types, compression_level);
          m << "</Cells>\n<PointData>\n";
          VtkXml::write_data_array(m, format, "JxW", 0, jxw, compression_level);
          VtkXml::write_data_array(
            m, format, "multiplier", 3, lambda, compression_level);
          VtkXml::write_data_array(
            m, format, "body", 0, body, compression_level);
          m << "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
        }
        if (rank != 0)
          return;
        std::ofstream p(sim.output_directory() + "/" + mstem + ".pvtu");
        p << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\""
          << VtkXml::file_attributes(format) << ">\n"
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

    public:
      void
      save_checkpoint(OutputArchive &ar) const override
      {
        ar &next_time &count &series &slice_series &marker_series;
      }

      void
      load_checkpoint(const Simulator<dim> &sim, InputArchive &ar) override
      {
        ar &next_time &count &series &slice_series &marker_series;
        // Only the snapshots of the checkpoint stay listed: an interrupted
        // run may have written later ones, which the resumed run rewrites.
        if (!sim.is_root())
          return;
        const std::string dir = sim.output_directory() + "/";
        if (!series.empty())
          write_pvd(dir + "fluid.pvd", series);
        if (!slice_series.empty())
          write_pvd(dir + "fluid-slice.pvd", slice_series);
        if (!marker_series.empty())
          write_pvd(dir + "markers.pvd", marker_series);
      }

    private:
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

      std::vector<std::string> grid_fields, slice_fields;
      bool                     write_markers = true, write_full_grid = true;
      VtkXml::Format           format            = VtkXml::Format::binary;
      int                      compression_level = 1;
      bool                     single            = false;
      // Slice: the axis (-1: none), the position and the layer of cells.
      int                                         slice_axis     = -1;
      double                                      slice_position = 0;
      int                                         slice_cell     = 0;
      double                                      interval = 0, next_time = 0;
      unsigned int                                count = 0;
      std::vector<std::pair<double, std::string>> series, slice_series,
        marker_series;
    };
  } // namespace Postprocess
} // namespace fdas

FDAS_REGISTER_POSTPROCESSOR(
  fdas::Postprocess::FluidVisualization,
  "fluid visualization",
  "ParaView files of the fluid grid (velocity, pressure, vorticity, its "
  "magnitude, swirling strength lambda_ci: fluid.pvd of .pvtr/.vtr pieces; "
  "optionally a plane of it in 3D, fluid-slice.pvd) and of the immersed "
  "bodies' markers with their multiplier (markers.pvd); binary compressed or "
  "ascii")

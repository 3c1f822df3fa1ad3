#include <deal.II/base/utilities.h>

#include <fdas/core/checkpoint.h>
#include <fdas/core/input_error.h>

#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <fftw3.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mpi.h>
#include <sstream>
#include <vector>

namespace fdas
{
  namespace
  {
    namespace fs = std::filesystem;

    constexpr char magic[8] = {'F', 'D', 'A', 'S', 'C', 'K', 'P', '1'};

    // MPI-IO counts are int: large parts go in pieces.
    constexpr std::size_t piece = std::size_t(1) << 30;

    void
    check_mpi(const int code, const std::string &what)
    {
      if (code != MPI_SUCCESS)
        {
          char text[MPI_MAX_ERROR_STRING];
          int  length = 0;
          MPI_Error_string(code, text, &length);
          throw std::runtime_error("checkpoint: " + what + ": " +
                                   std::string(text, length));
        }
    }

    std::string
    wisdom_name(const unsigned int rank)
    {
      return "fftw-wisdom." + std::to_string(rank);
    }
  } // namespace


  void
  Checkpoint::write(MPI_Comm                                  comm,
                    const std::string                        &output_dir,
                    const std::string                        &state,
                    const std::map<std::string, std::string> &files,
                    const unsigned int                        count)
  {
    const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const fs::path     dir     = fs::path(output_dir);
    const fs::path     partial = dir / partial_name;
    if (rank == 0)
      {
        fs::remove_all(partial);
        fs::create_directories(partial);
        for (const auto &[name, content] : files)
          std::ofstream(partial / name, std::ios::binary) << content;
      }
    MPI_Barrier(comm);

    // Every rank's wisdom: the plans of a resumed run are then the same.
    if (char *wisdom = fftw_export_wisdom_to_string())
      {
        std::ofstream(partial / wisdom_name(rank)) << wisdom;
        std::free(wisdom);
      }

    // state.bin: magic, rank count, the size of each part, the parts.
    const std::uint64_t        size = state.size();
    std::vector<std::uint64_t> sizes(n_ranks);
    check_mpi(MPI_Allgather(
                &size, 1, MPI_UINT64_T, sizes.data(), 1, MPI_UINT64_T, comm),
              "gathering the part sizes");
    const std::uint64_t header = sizeof(magic) + 8 * (1 + n_ranks);
    std::uint64_t       offset = header;
    for (unsigned int r = 0; r < rank; ++r)
      offset += sizes[r];
    const std::string file = (partial / "state.bin").string();
    MPI_File          fh;
    check_mpi(MPI_File_open(comm,
                            file.c_str(),
                            MPI_MODE_CREATE | MPI_MODE_WRONLY,
                            MPI_INFO_NULL,
                            &fh),
              "opening " + file);
    if (rank == 0)
      {
        std::string         head(magic, sizeof(magic));
        const std::uint64_t n = n_ranks;
        head.append(reinterpret_cast<const char *>(&n), 8);
        head.append(reinterpret_cast<const char *>(sizes.data()), 8 * n_ranks);
        check_mpi(
          MPI_File_write_at(
            fh, 0, head.data(), int(head.size()), MPI_BYTE, MPI_STATUS_IGNORE),
          "writing the header of " + file);
      }
    // Collective writes in pieces; every rank takes part in every round.
    std::uint64_t largest = 0;
    for (const auto s : sizes)
      largest = std::max(largest, s);
    for (std::uint64_t done = 0; done < largest || done == 0; done += piece)
      {
        const std::uint64_t n =
          done < size ? std::min<std::uint64_t>(piece, size - done) : 0;
        check_mpi(MPI_File_write_at_all(fh,
                                        MPI_Offset(offset + done),
                                        state.data() + std::min(done, size),
                                        int(n),
                                        MPI_BYTE,
                                        MPI_STATUS_IGNORE),
                  "writing " + file);
        if (largest == 0)
          break;
      }
    check_mpi(MPI_File_sync(fh), "syncing " + file);
    check_mpi(MPI_File_close(&fh), "closing " + file);
    MPI_Barrier(comm);

    // Fault injection for the tests: die between writing and swapping in.
    if (const char *kill = std::getenv("FDAS_TEST_KILL_IN_CHECKPOINT"))
      if (std::to_string(count) == kill && rank == 0)
        std::raise(SIGKILL);

    if (rank == 0)
      {
        const fs::path current  = dir / current_name,
                       previous = dir / previous_name;
        fs::remove_all(previous);
        if (fs::exists(current))
          fs::rename(current, previous);
        fs::rename(partial, current);
        fs::remove_all(previous);
      }
    MPI_Barrier(comm);
  }


  std::string
  Checkpoint::find(const std::string &output_dir)
  {
    // checkpoint.old exists alone only if a run died between the two
    // renames of write().
    for (const char *name : {current_name, previous_name})
      {
        const fs::path p = fs::path(output_dir) / name;
        if (fs::is_regular_file(p / "state.bin") &&
            fs::is_regular_file(p / "parameters.prm"))
          return p.string();
      }
    return "";
  }


  std::string
  Checkpoint::read_state(MPI_Comm comm, const std::string &checkpoint_dir)
  {
    const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const std::string  file    = checkpoint_dir + "/state.bin";
    MPI_File           fh;
    check_mpi(
      MPI_File_open(comm, file.c_str(), MPI_MODE_RDONLY, MPI_INFO_NULL, &fh),
      "opening " + file);
    char          head[sizeof(magic) + 8];
    std::uint64_t written_ranks = 0;
    check_mpi(MPI_File_read_at(
                fh, 0, head, int(sizeof(head)), MPI_BYTE, MPI_STATUS_IGNORE),
              "reading " + file);
    std::copy(head + sizeof(magic),
              head + sizeof(head),
              reinterpret_cast<char *>(&written_ranks));
    if (!std::equal(magic, magic + sizeof(magic), head))
      {
        MPI_File_close(&fh);
        throw InputError("--resume",
                         "'" + file +
                           "' is not an fdas checkpoint; give the output "
                           "directory of the run to resume");
      }
    if (written_ranks != n_ranks)
      {
        MPI_File_close(&fh);
        throw InputError(
          "--resume",
          "the checkpoint in '" + checkpoint_dir + "' was written by " +
            std::to_string(written_ranks) + " MPI rank(s), this run has " +
            std::to_string(n_ranks) + "; resume with mpirun -np " +
            std::to_string(written_ranks) +
            " (the fluid slabs and the solid's partition depend on it)");
      }
    std::vector<std::uint64_t> sizes(n_ranks);
    check_mpi(MPI_File_read_at(fh,
                               sizeof(head),
                               sizes.data(),
                               int(8 * n_ranks),
                               MPI_BYTE,
                               MPI_STATUS_IGNORE),
              "reading " + file);
    std::uint64_t offset = sizeof(head) + 8 * n_ranks, largest = 0,
                  total = offset;
    for (unsigned int r = 0; r < n_ranks; ++r)
      {
        if (r < rank)
          offset += sizes[r];
        largest = std::max(largest, sizes[r]);
        total += std::min<std::uint64_t>(sizes[r], ~std::uint64_t(0) - total);
      }
    // A truncated or damaged file must not make us allocate what its header
    // claims.
    MPI_Offset file_size = 0;
    check_mpi(MPI_File_get_size(fh, &file_size), "reading " + file);
    if (total != std::uint64_t(file_size))
      {
        MPI_File_close(&fh);
        throw InputError("--resume",
                         "'" + file + "' holds " + std::to_string(file_size) +
                           " bytes but its header describes " +
                           std::to_string(total) +
                           " (a truncated or damaged checkpoint); resume from "
                           "an intact copy or start the run again");
      }
    std::string state(sizes[rank], '\0');
    for (std::uint64_t done = 0; done < largest || done == 0; done += piece)
      {
        const std::uint64_t n =
          done < state.size() ?
            std::min<std::uint64_t>(piece, state.size() - done) :
            0;
        check_mpi(MPI_File_read_at_all(
                    fh,
                    MPI_Offset(offset + done),
                    state.data() + std::min<std::uint64_t>(done, state.size()),
                    int(n),
                    MPI_BYTE,
                    MPI_STATUS_IGNORE),
                  "reading " + file);
        if (largest == 0)
          break;
      }
    check_mpi(MPI_File_close(&fh), "closing " + file);
    return state;
  }


  std::string
  Checkpoint::read_file(const std::string &checkpoint_dir,
                        const std::string &name)
  {
    std::ifstream in(fs::path(checkpoint_dir) / name, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)),
                       std::istreambuf_iterator<char>());
  }


  void
  Checkpoint::import_fftw_wisdom(MPI_Comm           comm,
                                 const std::string &checkpoint_dir)
  {
    const std::string wisdom =
      read_file(checkpoint_dir,
                wisdom_name(dealii::Utilities::MPI::this_mpi_process(comm)));
    if (!wisdom.empty())
      fftw_import_wisdom_from_string(wisdom.c_str());
  }


  namespace
  {
    // "Output/Directory" -> value, from print_parameters(ShortPRM).
    std::map<std::string, std::string>
    flatten(const std::string &text)
    {
      std::map<std::string, std::string> entries;
      std::vector<std::string>           path;
      std::istringstream                 in(text);
      std::string                        line;
      auto                               key = [&](const std::string &name) {
        std::string k;
        for (const auto &p : path)
          k += p + "/";
        return k + name;
      };
      while (std::getline(in, line))
        {
          const std::string l = dealii::Utilities::trim(line);
          if (l.rfind("subsection ", 0) == 0)
            path.push_back(dealii::Utilities::trim(l.substr(11)));
          else if (l == "end" && !path.empty())
            path.pop_back();
          else if (l.rfind("set ", 0) == 0)
            {
              const auto eq = l.find('=');
              if (eq == std::string::npos)
                continue;
              entries[key(dealii::Utilities::trim(l.substr(4, eq - 4)))] =
                dealii::Utilities::trim(l.substr(eq + 1));
            }
        }
      return entries;
    }

    bool
    may_change(const std::string &entry)
    {
      // A solid's assembly threads (in any solid's section) give the same
      // results for every count.
      const std::string threads = "/Solver/Assembly threads";
      const bool        assembly_threads =
        entry.size() > threads.size() &&
        entry.compare(entry.size() - threads.size(), threads.size(), threads) ==
          0;
      return entry == "End time" || entry == "Output/Directory" ||
             entry == "Output/Verbosity" ||
             entry == "Output/Terminal interval" || entry == "Fluid/Threads" ||
             assembly_threads || entry.rfind("Checkpoint/", 0) == 0;
    }
  } // namespace


  void
  Checkpoint::check_scene(const std::string &stored, const std::string &current)
  {
    const auto a = flatten(stored), b = flatten(current);
    for (const auto &[entry, value] : b)
      {
        if (may_change(entry))
          continue;
        const auto old = a.find(entry);
        if (old == a.end())
          throw InputError(entry,
                           "is not an entry of the checkpoint's scene (a "
                           "scene with other solids or bodies, or a "
                           "checkpoint of an older fdas, which this one "
                           "cannot resume); resume with the scene of the "
                           "checkpoint and the fdas that wrote it, or start a "
                           "new run without --resume");
        if (old->second != value)
          throw InputError(entry,
                           "is '" + value + "' here but '" + old->second +
                             "' in the checkpoint; a resumed run continues "
                             "the same computation: restore the value, or "
                             "start a new run without --resume (only End "
                             "time, Output/Verbosity, Output/Terminal "
                             "interval, Fluid/Threads, Solver/Assembly "
                             "threads and Checkpoint/* may change)");
      }
    for (const auto &[entry, value] : a)
      if (!may_change(entry) && b.find(entry) == b.end())
        throw InputError(entry,
                         "is in the checkpoint's scene but not in this one "
                         "(a scene with other solids or bodies); resume with "
                         "the scene of the checkpoint");
  }


  void
  Checkpoint::remove_all(const std::string &output_dir)
  {
    for (const char *name : {current_name, previous_name, partial_name})
      fs::remove_all(fs::path(output_dir) / name);
  }


  void
  save_vector(OutputArchive &ar, const dealii::TrilinosWrappers::MPI::Vector &v)
  {
    // A ghosted vector's Epetra map also holds the ghosts: owned only.
    dealii::TrilinosWrappers::MPI::Vector owned(v.locally_owned_elements(),
                                                v.get_mpi_communicator());
    owned                     = v;
    const auto         &local = owned.trilinos_vector();
    std::vector<double> values(local[0], local[0] + local.MyLength());
    ar                 &values;
  }


  void
  load_vector(InputArchive &ar, dealii::TrilinosWrappers::MPI::Vector &v)
  {
    std::vector<double>                   values;
    ar                                   &values;
    dealii::TrilinosWrappers::MPI::Vector owned(v.locally_owned_elements(),
                                                v.get_mpi_communicator());
    auto                                 &local = owned.trilinos_vector();
    if (values.size() != std::size_t(local.MyLength()))
      throw std::runtime_error("checkpoint: a solid vector has " +
                               std::to_string(values.size()) +
                               " entries on this rank, the rebuilt mesh " +
                               std::to_string(local.MyLength()));
    std::copy(values.begin(), values.end(), local[0]);
    v = owned;
  }
} // namespace fdas

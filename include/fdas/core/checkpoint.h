#ifndef fdas_core_checkpoint_h
#define fdas_core_checkpoint_h

#include <deal.II/base/mpi.h>

#include <deal.II/lac/trilinos_vector.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>
#include <map>
#include <string>

namespace fdas
{
  /// The archive every component writes its state into.
  using OutputArchive = boost::archive::binary_oarchive;
  /// The archive a resumed run reads it back from.
  using InputArchive = boost::archive::binary_iarchive;

  /**
   * A run's checkpoint: the directory OUTPUT/checkpoint with
   *   state.bin       every rank's state, one file written with MPI-IO
   *                   (a header with the rank count and the size of each
   *                   rank's part, then the parts in rank order);
   *   fftw-wisdom.R   rank R's FFTW wisdom, so that a resumed run plans the
   *                   same transforms (FFTW_MEASURE otherwise may pick
   *                   others and round differently);
   *   parameters.prm  every parameter of the run (a complete .prm file);
   *   info.txt        step, time and rank count, for people.
   * Writing goes to OUTPUT/checkpoint.new, which is then renamed to
   * OUTPUT/checkpoint (the previous one, renamed to checkpoint.old meanwhile,
   * is removed only after that): a run killed at any moment leaves a
   * complete checkpoint, the new one or the previous one.
   */
  class Checkpoint
  {
  public:
    /// The three names inside the output directory.
    static constexpr const char *current_name  = "checkpoint";
    static constexpr const char *previous_name = "checkpoint.old";
    static constexpr const char *partial_name  = "checkpoint.new";

    /**
     * Writes @p state (this rank's part) and, from rank 0, @p files (name
     * and content) into OUTPUT/checkpoint.new, then swaps it in. Collective.
     * @p count is the how-many-th checkpoint of this process (a test can
     * kill it in the middle of one, see the environment variable
     * FDAS_TEST_KILL_IN_CHECKPOINT in doc/restart.md).
     */
    static void
    write(MPI_Comm                                  comm,
          const std::string                        &output_dir,
          const std::string                        &state,
          const std::map<std::string, std::string> &files,
          const unsigned int                        count);

    /// The newest complete checkpoint under @p output_dir ("" if none).
    static std::string
    find(const std::string &output_dir);

    /// This rank's part of DIR/state.bin (collective). InputError if the
    /// checkpoint was written by another number of ranks.
    static std::string
    read_state(MPI_Comm comm, const std::string &checkpoint_dir);

    /// The content of DIR/@p name ("" if it does not exist).
    static std::string
    read_file(const std::string &checkpoint_dir, const std::string &name);

    /// Imports this rank's FFTW wisdom from @p checkpoint_dir (if there).
    static void
    import_fftw_wisdom(MPI_Comm comm, const std::string &checkpoint_dir);

    /**
     * InputError naming the first entry in which the scene @p current (as
     * ParameterHandler::print_parameters() writes it, ShortPRM) differs
     * from the checkpoint's @p stored, apart from those a resumed run may
     * change: End time, Output/Directory, Output/Verbosity, Output/Terminal
     * interval, Fluid/Threads and the Checkpoint subsection.
     */
    static void
    check_scene(const std::string &stored, const std::string &current);

    /// Removes every checkpoint directory under @p output_dir (a new run).
    static void
    remove_all(const std::string &output_dir);
  };

  /// Writes the locally owned entries of @p v.
  void
  save_vector(OutputArchive                               &ar,
              const dealii::TrilinosWrappers::MPI::Vector &v);

  /// Reads them back into @p v (same layout; a ghosted vector gets its
  /// ghosts updated).
  void
  load_vector(InputArchive &ar, dealii::TrilinosWrappers::MPI::Vector &v);

} // namespace fdas

#endif

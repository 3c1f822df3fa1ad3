#ifndef fdas_core_output_manifest_h
#define fdas_core_output_manifest_h

#include <filesystem>
#include <map>
#include <set>
#include <string>

namespace fdas
{
  /**
   * The list of the files a run wrote into its output directory,
   * DIRECTORY/fdas-files.txt (one name per line, kept current while the run
   * goes, so a killed run leaves it too). A new run in the same directory
   * first removes the files the earlier run listed, and only those: files of
   * the user's beside them stay. A file counts as the run's when it appears
   * in the directory, or changes, after start(). Used on one rank (the one
   * that created the directory); names are those of the top level.
   */
  class OutputManifest
  {
  public:
    /// The manifest's file name inside the directory.
    static constexpr const char *file_name = "fdas-files.txt";

    /// Removes what the earlier run in @p directory listed, remembers what is
    /// there now and starts an empty list. Returns one line for the run's
    /// header saying what was removed and what was kept.
    std::string
    start(const std::string &directory);

    /// Continues the list of the run a resumed run continues: nothing is
    /// removed, the files listed stay listed. Returns the header line.
    std::string
    resume(const std::string &directory);

    /// Appends the files written or changed since the last call (a stat of
    /// the directory when nothing was added, a scan otherwise).
    void
    update();

    /// Calls update(): the list is complete however the run ends.
    ~OutputManifest();

  private:
    std::string                                            directory;
    std::map<std::string, std::filesystem::file_time_type> before;
    std::set<std::string>                                  listed;
    std::filesystem::file_time_type                        directory_time;
    bool                                                   started = false;
  };
} // namespace fdas

#endif

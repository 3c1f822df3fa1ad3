#include <fdas/core/output_manifest.h>

#include <fstream>
#include <sstream>
#include <vector>

namespace fdas
{
  namespace
  {
    // Only plain names of the top level: a manifest never makes fdas remove
    // anything outside its directory.
    bool
    plain_name(const std::string &name)
    {
      return !name.empty() && name != "." && name != ".." &&
             name.find('/') == std::string::npos;
    }
  } // namespace


  std::string
  OutputManifest::start(const std::string &dir)
  {
    namespace fs         = std::filesystem;
    directory            = dir;
    started              = true;
    const fs::path  list = fs::path(directory) / file_name;
    std::error_code error;
    unsigned int    removed = 0, missing = 0;
    const bool      had_list = fs::exists(list, error);
    if (had_list)
      {
        std::ifstream in(list);
        std::string   name;
        while (std::getline(in, name))
          if (plain_name(name) && name != file_name)
            {
              const fs::path p = fs::path(directory) / name;
              if (fs::is_regular_file(p, error) && fs::remove(p, error))
                ++removed;
              else
                ++missing;
            }
      }
    before.clear();
    listed.clear();
    for (const auto &e : fs::directory_iterator(directory, error))
      if (e.is_regular_file(error) && e.path().filename() != file_name)
        before[e.path().filename().string()] = e.last_write_time(error);
    directory_time = fs::last_write_time(directory, error);
    std::ofstream(list, std::ios::trunc);

    std::ostringstream s;
    if (had_list)
      s << "removed " << removed << " file(s) of the earlier run listed in "
        << file_name
        << (missing > 0 ?
              " (" + std::to_string(missing) + " listed were already gone)" :
              std::string());
    else
      s << "new list " << file_name;
    if (!before.empty())
      s << "; " << before.size()
        << " other file(s) in the directory are kept (not written by fdas)";
    return s.str();
  }


  std::string
  OutputManifest::resume(const std::string &dir)
  {
    namespace fs = std::filesystem;
    directory    = dir;
    started      = true;
    std::error_code error;
    before.clear();
    listed.clear();
    {
      std::ifstream in(fs::path(directory) / file_name);
      std::string   name;
      while (std::getline(in, name))
        if (plain_name(name) && name != file_name)
          listed.insert(name);
    }
    for (const auto &e : fs::directory_iterator(directory, error))
      if (e.is_regular_file(error) && e.path().filename() != file_name &&
          !listed.count(e.path().filename().string()))
        before[e.path().filename().string()] = e.last_write_time(error);
    directory_time = fs::last_write_time(directory, error);
    return "resumed run: continues the list " + std::string(file_name) +
           " of " + std::to_string(listed.size()) + " file(s)";
  }


  void
  OutputManifest::update()
  {
    namespace fs = std::filesystem;
    if (!started)
      return;
    std::error_code error;
    // Rewriting a file in place does not touch the directory, adding one
    // does: scan only then, plus always for the files seen before the run
    // (fdas may rewrite one of those, e.g. statistics.txt of a run that had
    // no list).
    const auto               t    = fs::last_write_time(directory, error);
    const bool               scan = (error || t != directory_time);
    std::vector<std::string> added;
    if (scan)
      {
        directory_time = t;
        for (const auto &e : fs::directory_iterator(directory, error))
          {
            const std::string name = e.path().filename().string();
            if (!e.is_regular_file(error) || name == file_name ||
                listed.count(name))
              continue;
            const auto b = before.find(name);
            if (b == before.end() || e.last_write_time(error) != b->second)
              added.push_back(name);
          }
      }
    else
      for (const auto &[name, time] : before)
        if (!listed.count(name))
          {
            const fs::path p = fs::path(directory) / name;
            if (fs::exists(p, error) && fs::last_write_time(p, error) != time)
              added.push_back(name);
          }
    if (added.empty())
      return;
    std::ofstream out(fs::path(directory) / file_name, std::ios::app);
    for (const auto &name : added)
      {
        out << name << '\n';
        listed.insert(name);
      }
  }


  OutputManifest::~OutputManifest()
  {
    try
      {
        update();
      }
    catch (...)
      {
        // Never throw from a destructor: the list then misses the last
        // files, which a later run leaves in place.
      }
  }
} // namespace fdas

#include <deal.II/base/mpi.h>

#include <fdas/core/memory_estimate.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace fdas
{
  double
  available_memory_per_rank(const MPI_Comm comm)
  {
    double available = 0;
    {
      std::ifstream meminfo("/proc/meminfo");
      std::string   key;
      double        kb;
      std::string   unit;
      while (meminfo >> key >> kb >> unit)
        if (key == "MemAvailable:")
          {
            available = 1024 * kb;
            break;
          }
    }
    MPI_Comm node;
    MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(node);
    // Rank 0 of the machine reads for all of them (they would differ by the
    // memory the others allocated meanwhile).
    available = dealii::Utilities::MPI::broadcast(node, available, 0);
    MPI_Comm_free(&node);
    return available / ranks;
  }

  std::string
  memory_string(const double bytes)
  {
    // Three significant digits from 1 GB on (a 1.2 GB estimate against a
    // 1.25 GB peak says too little), one decimal of MB below.
    char         buffer[32];
    const double gb = bytes / 1e9;
    if (gb >= 100)
      std::snprintf(buffer, sizeof(buffer), "%.0f GB", gb);
    else if (gb >= 10)
      std::snprintf(buffer, sizeof(buffer), "%.1f GB", gb);
    else if (gb >= 1)
      std::snprintf(buffer, sizeof(buffer), "%.2f GB", gb);
    else
      std::snprintf(buffer, sizeof(buffer), "%.1f MB", bytes / 1e6);
    return buffer;
  }
} // namespace fdas

#ifndef fdas_core_memory_estimate_h
#define fdas_core_memory_estimate_h

#include <mpi.h>
#include <string>

namespace fdas
{
  /**
   * The memory this rank may use: the machine's MemAvailable (Linux
   * /proc/meminfo) shared equally by the ranks of @p comm on the same
   * machine; 0 if unknown. The same on every rank of a machine.
   */
  double
  available_memory_per_rank(const MPI_Comm comm);

  /// @p bytes as "12.3 MB" / "4.5 GB".
  std::string
  memory_string(const double bytes);
} // namespace fdas

#endif

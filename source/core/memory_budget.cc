#include <deal.II/base/mpi.h>

#include <fdas/core/input_error.h>
#include <fdas/core/memory_budget.h>
#include <fdas/core/memory_estimate.h>

#include <algorithm>

namespace fdas
{
  void
  MemoryBudget::add(const Item &item)
  {
    for (auto &i : the_items)
      if (i.component == item.component)
        {
          i = item;
          return;
        }
    the_items.push_back(item);
  }


  void
  MemoryBudget::check(const MPI_Comm comm) const
  {
    double total = 0;
    for (const auto &i : the_items)
      total += i.bytes;
    const double available = available_memory_per_rank(comm);
    // The rank that needs most speaks for all (every rank throws the same).
    const auto         stats = dealii::Utilities::MPI::min_max_avg(total, comm);
    const unsigned int largest_rank = stats.max_index;
    const double       most         = stats.max;
    if (!(available > 0) || most <= available || the_items.empty())
      return;
    std::size_t big = 0;
    for (std::size_t i = 1; i < the_items.size(); ++i)
      if (the_items[i].bytes > the_items[big].bytes)
        big = i;
    big = dealii::Utilities::MPI::broadcast(comm, big, largest_rank);
    std::vector<double> bytes(the_items.size());
    for (std::size_t i = 0; i < the_items.size(); ++i)
      bytes[i] = dealii::Utilities::MPI::broadcast(comm,
                                                   the_items[i].bytes,
                                                   largest_rank);
    const Item        &item  = the_items[big];
    const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    std::string        rest;
    for (std::size_t i = 0; i < the_items.size(); ++i)
      if (i != big)
        rest += (rest.empty() ? "" : ", ") + the_items[i].component + " " +
                memory_string(bytes[i]);
    throw InputError(item.parameter,
                     item.what + " needs about " + memory_string(bytes[big]) +
                       " on each of the " + std::to_string(ranks) +
                       " MPI rank(s)" +
                       (rest.empty() ? std::string() :
                                       " (with the rest of the scene, " + rest +
                                         ": " + memory_string(most) + ")") +
                       ", but only " + memory_string(available) +
                       " per rank is available on this machine; " +
                       item.remedy);
  }


  std::string
  MemoryBudget::summary(const MPI_Comm comm) const
  {
    std::string text;
    double      total = 0;
    for (const auto &i : the_items)
      {
        total += i.bytes;
        text += (text.empty() ? "" : ", ") + i.component + " " +
                memory_string(dealii::Utilities::MPI::max(i.bytes, comm));
      }
    return text + "; total " +
           memory_string(dealii::Utilities::MPI::max(total, comm));
  }
} // namespace fdas

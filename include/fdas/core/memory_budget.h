#ifndef fdas_core_memory_budget_h
#define fdas_core_memory_budget_h

#include <mpi.h>
#include <string>
#include <vector>

namespace fdas
{
  /**
   * The memory a scene will need on each MPI rank, one item per component
   * (the fluid, each solid, each solid's coupling), estimated from the
   * parameters before anything large is allocated (doc/memory_estimate.md).
   * check() compares the sum with the machine's available memory per rank
   * and stops with an InputError that names the parameters of the largest
   * item, so that a grid or mesh too large for the machine never ends in a
   * bare std::bad_alloc half a minute into the setup.
   */
  class MemoryBudget
  {
  public:
    /// One component's estimate on this rank.
    struct Item
    {
      /// For the header: "fluid", "solid 'beam'", "coupling 'beam'".
      std::string component;
      /// The parameter (path) the message names if this item is the largest.
      std::string parameter;
      /// What is too large, for the message: "the grid of 256 x 256 x 64
      /// cells".
      std::string what;
      /// What to change, for the message.
      std::string remedy;
      /// Bytes on this rank.
      double bytes = 0;
    };

    /// Adds @p item (replacing an earlier item of the same component).
    void
    add(const Item &item);

    /**
     * Collective: throws an InputError naming the parameter of the item that
     * is largest on the rank that needs most, if that rank's total exceeds
     * available_memory_per_rank(@p comm) (no check if that is unknown).
     */
    void
    check(const MPI_Comm comm) const;

    /// Collective: "fluid 1.2 GB, solid 'plate' 300.5 MB; total 1.5 GB"
    /// (each the largest over the ranks of @p comm).
    std::string
    summary(const MPI_Comm comm) const;

    /// The items added so far.
    const std::vector<Item> &
    items() const
    {
      return the_items;
    }

  private:
    std::vector<Item> the_items;
  };
} // namespace fdas

#endif

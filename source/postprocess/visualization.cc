#include <deal.II/base/data_out_base.h>
#include <deal.II/base/utilities.h>

#include <fdas/core/simulator.h>
#include <fdas/postprocess/visualization.h>

#include <fstream>

namespace fdas
{
  namespace Postprocess
  {
    template <int dim>
    void
    Visualization<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "Interval",
        "0.1",
        dealii::Patterns::Double(0),
        "Write ParaView files every this much time (0: every "
        "statistics step). The first and the last state are always written.");
    }

    template <int dim>
    void
    Visualization<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      interval = prm.get_double("Interval");
    }

    template <int dim>
    void
    Visualization<dim>::execute(const Simulator<dim> &sim, Statistics &)
    {
      const double eps = 1e-9 * sim.time_step();
      if (sim.time() + eps < next_time && !sim.is_last_step())
        return;
      next_time = sim.time() + interval;
      // One solid writes solid.pvd; several write solid_NAME.pvd each.
      const auto &solids = sim.solids();
      records.resize(solids.size());
      for (unsigned int i = 0; i < solids.size(); ++i)
        {
          const std::string base =
            solids.size() > 1 ? "solid_" + solids[i]->name() : "solid";
          solids[i]->write_output(sim.output_directory(),
                                  base,
                                  index,
                                  sim.time());
          records[i].emplace_back(sim.time(),
                                  base + "_" +
                                    dealii::Utilities::int_to_string(index, 5) +
                                    ".pvtu");
          write_pvd(sim, i);
        }
      ++index;
    }

    template <int dim>
    void
    Visualization<dim>::write_pvd(const Simulator<dim> &sim,
                                  const unsigned int    i) const
    {
      if (!sim.is_root())
        return;
      const auto       &solids = sim.solids();
      const std::string base =
        solids.size() > 1 ? "solid_" + solids[i]->name() : "solid";
      std::ofstream pvd(sim.output_directory() + "/" + base + ".pvd");
      dealii::DataOutBase::write_pvd_record(pvd, records[i]);
    }

    template <int dim>
    void
    Visualization<dim>::save_checkpoint(OutputArchive &ar) const
    {
      ar &next_time &index &records;
    }

    template <int dim>
    void
    Visualization<dim>::load_checkpoint(const Simulator<dim> &sim,
                                        InputArchive         &ar)
    {
      ar &next_time &index &records;
      // Snapshots an interrupted run wrote after its checkpoint leave the
      // series; the resumed run writes them again.
      for (unsigned int i = 0; i < records.size(); ++i)
        write_pvd(sim, i);
    }

    template class Visualization<2>;
    template class Visualization<3>;
  } // namespace Postprocess
} // namespace fdas

FDAS_REGISTER_POSTPROCESSOR(
  fdas::Postprocess::Visualization,
  "visualization",
  "ParaView files (solid.pvd; solid_NAME.pvd for each of "
  "several solids) of the deformed solids")

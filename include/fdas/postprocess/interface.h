#ifndef fdas_postprocess_interface_h
#define fdas_postprocess_interface_h

#include <deal.II/base/parameter_handler.h>

#include <fdas/core/checkpoint.h>
#include <fdas/core/plugin_registry.h>
#include <fdas/postprocess/statistics.h>

#include <ostream>

namespace fdas
{
  template <int dim>
  class Simulator;

  namespace Postprocess
  {
    /**
     * A postprocessor: runs at each statistics step (adding columns to the
     * statistics) and once at the end (e.g. printing benchmark result lines).
     * Only the postprocessors listed in the .prm are created.
     */
    template <int dim>
    class Interface
    {
    public:
      virtual ~Interface() = default;

      /// Reads the plugin's subsection (the handler is already inside it).
      virtual void
      parse_parameters(dealii::ParameterHandler &prm)
      {
        (void)prm;
      }

      /// Checks what needs the built simulator (points inside the body, ...).
      virtual void
      initialize(const Simulator<dim> &simulator)
      {
        (void)simulator;
      }

      /// Called at every statistics step; adds columns to @p statistics.
      virtual void
      execute(const Simulator<dim> &simulator, Statistics &statistics) = 0;

      /// Writes what the postprocessor carries from step to step (a series
      /// of files, a running average) for a checkpoint; nothing by default.
      virtual void
      save_checkpoint(OutputArchive &ar) const
      {
        (void)ar;
      }

      /// Reads it back in a resumed run (after initialize()); a series
      /// rewrites its index file to the checkpoint's entries.
      virtual void
      load_checkpoint(const Simulator<dim> &simulator, InputArchive &ar)
      {
        (void)simulator;
        (void)ar;
      }

      /// Called once at the end of the run with the full statistics.
      virtual void
      finalize(const Simulator<dim> &simulator,
               const Statistics     &statistics,
               std::ostream         &out)
      {
        (void)simulator;
        (void)statistics;
        (void)out;
      }
    };
  } // namespace Postprocess
} // namespace fdas

/// Registers a postprocessor class template for dim = 2 and 3.
#define FDAS_REGISTER_POSTPROCESSOR(classname, name, description) \
  FDAS_REGISTER_PLUGIN(::fdas::Postprocess::Interface,            \
                       classname,                                 \
                       name,                                      \
                       description)

#endif

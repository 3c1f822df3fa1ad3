#ifndef fdas_postprocess_visualization_h
#define fdas_postprocess_visualization_h

#include <fdas/postprocess/interface.h>

#include <string>
#include <utility>
#include <vector>

namespace fdas
{
  namespace Postprocess
  {
    /**
     * ParaView time series of the solid in its current configuration
     * (displacement, strain-energy density, active stretch, trace of the
     * Cauchy stress): solid_NNNNN.pvtu files and solid.pvd.
     */
    template <int dim>
    class Visualization : public Interface<dim>
    {
    public:
      /// Declares "Interval".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      execute(const Simulator<dim> &simulator, Statistics &statistics) override;

      /// The series so far and the time of the next snapshot.
      void
      save_checkpoint(OutputArchive &ar) const override;

      /// Reads them back and rewrites the .pvd files to the checkpoint's.
      void
      load_checkpoint(const Simulator<dim> &simulator,
                      InputArchive         &ar) override;

    private:
      /// Writes solid @p i's .pvd (rank 0).
      void
      write_pvd(const Simulator<dim> &simulator, const unsigned int i) const;

      double       interval  = 0.1;
      double       next_time = 0;
      unsigned int index     = 0;
      /// The .pvd records of each solid.
      std::vector<std::vector<std::pair<double, std::string>>> records;
    };
  } // namespace Postprocess
} // namespace fdas

#endif

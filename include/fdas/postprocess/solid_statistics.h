#ifndef fdas_postprocess_solid_statistics_h
#define fdas_postprocess_solid_statistics_h

#include <fdas/postprocess/interface.h>

namespace fdas
{
  namespace Postprocess
  {
    /**
     * Energies (the paper's strain energy E, the stored elastic energy,
     * kinetic energy), centre of mass and its velocity, smallest det F,
     * Newton iterations (the energy bound that stops a diverging run is
     * the solid's own 'Maximum energy').
     */
    template <int dim>
    class SolidStatistics : public Interface<dim>
    {
    public:
      /// Declares "Stress statistics".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      execute(const Simulator<dim> &simulator, Statistics &statistics) override;

    private:
      bool stress_statistics = false;
    };
  } // namespace Postprocess
} // namespace fdas

#endif

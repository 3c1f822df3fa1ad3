#ifndef fdas_postprocess_swimming_h
#define fdas_postprocess_swimming_h

#include <deal.II/base/tensor.h>

#include <fdas/postprocess/interface.h>

#include <vector>

namespace fdas
{
  namespace Postprocess
  {
    /**
     * Swimming diagnostics of one solid (the seed paper's Sect. 3): its
     * centre-of-mass velocity U(t) in the lab frame, |U|, the projection on
     * the swimming direction and the distance swum along it; the paper's
     * strain energy E(t); with the fluid, the power delivered to the fluid P
     * (Eq. 20). Per actuation period: <U> (displacement over the period / T),
     * <E>, the energy delivered E_f = int P dt and the efficiency eta = E_k /
     * (E_f + E_k), E_k = M <U>^2 / 2 (Eq. 21); the first period from which
     * <U> changes by less than a tolerance marks the periodic state.
     */
    template <int dim>
    class Swimming : public Interface<dim>
    {
    public:
      /// Declares Body, Period, Periodic tolerance, Swimming direction.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// Finds the swimmer; records its starting position.
      void
      initialize(const Simulator<dim> &simulator) override;

      void
      execute(const Simulator<dim> &simulator, Statistics &statistics) override;

      /// The period table and 'result:' lines of the last complete period.
      void
      finalize(const Simulator<dim> &simulator,
               const Statistics     &statistics,
               std::ostream         &out) override;

    private:
      /// Averages of one complete period.
      struct PeriodValues
      {
        double mean_U = 0, mean_E = 0, E_f = 0, eta = 0;
      };

      std::string            body_name;
      double                 period = 1, tolerance = 0.02;
      bool                   fixed_direction = false;
      dealii::Tensor<1, dim> direction;
      unsigned int           swimmer = 0;
      double                 mass    = 0;

      // State of the running period (trapezoidal sums between rows).
      bool                      have_row = false;
      double                    t_last = 0, E_last = 0, P_last = 0;
      double                    fluid_energy_last = 0;
      double                    E_integral = 0, P_integral = 0;
      dealii::Tensor<1, dim>    x_start, x_period, x_last;
      unsigned int              periods_done = 0;
      std::vector<PeriodValues> periods;
      int                       periodic_from = -1;
    };
  } // namespace Postprocess
} // namespace fdas

#endif

#ifndef fdas_postprocess_swimming_h
#define fdas_postprocess_swimming_h

#include <deal.II/base/tensor.h>

#include <fdas/postprocess/interface.h>

#include <array>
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
     * (E_f + E_k), E_k = M <U>^2 / 2 (Eq. 21), the drag and wake
     * coefficients C_d = <F> / (<U>^2 A / 2) and C_w = -<F_L> / (<U>^2 A / 2)
     * (Fig. 11d; F the net force on the body, F_L = int omega x u over the
     * grid, both along the swimming direction); the first period from which
     * <U> changes by less than a tolerance marks the periodic state.
     */
    template <int dim>
    class Swimming : public Interface<dim>
    {
    public:
      /// Declares Body, Period, Periodic tolerance, Swimming direction,
      /// Reference area, Reference speed.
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

      /// The running period's sums, the start and the completed periods.
      void
      save_checkpoint(OutputArchive &ar) const override;

      /// Reads them back.
      void
      load_checkpoint(const Simulator<dim> &simulator,
                      InputArchive         &ar) override;

    private:
      /// Averages of one complete period.
      struct PeriodValues
      {
        double mean_U = 0, mean_E = 0, E_f = 0, eta = 0, C_d = 0, C_w = 0;

        template <class Archive>
        void
        serialize(Archive &ar, const unsigned int)
        {
          ar &mean_U &mean_E &E_f &eta &C_d &C_w;
        }
      };

      std::string body_name;
      double      period = 1, tolerance = 0.02, area = 1, reference_speed = 0;
      bool        fixed_direction = false;
      dealii::Tensor<1, dim> direction;
      unsigned int           swimmer = 0;
      double                 mass    = 0;

      // State of the running period (trapezoidal sums between rows).
      /// What is integrated over a period: strain energy E, power P, net
      /// force F on the body and the Lamb-vector force F_L.
      struct Integrands
      {
        double                 E = 0, P = 0;
        dealii::Tensor<1, dim> F, FL;

        /// (1 - s) this + s @p b.
        Integrands
        interpolate(const Integrands &b, const double s) const
        {
          Integrands r;
          r.E  = E + s * (b.E - E);
          r.P  = P + s * (b.P - P);
          r.F  = F + s * (b.F - F);
          r.FL = FL + s * (b.FL - FL);
          return r;
        }

        /// Adds the trapezoid of @p a and @p b over a length @p dt.
        void
        add_trapezoid(const Integrands &a, const Integrands &b, const double dt)
        {
          E += 0.5 * (a.E + b.E) * dt;
          P += 0.5 * (a.P + b.P) * dt;
          F += 0.5 * (a.F + b.F) * dt;
          FL += 0.5 * (a.FL + b.FL) * dt;
        }

        template <class Archive>
        void
        serialize(Archive &ar, const unsigned int)
        {
          ar &E &P &F &FL;
        }
      };

      bool                      have_row = false;
      double                    t_last = 0, fluid_energy_last = 0;
      Integrands                q_last, q_integral;
      dealii::Tensor<1, dim>    x_start, x_period, x_last;
      unsigned int              periods_done = 0;
      std::vector<PeriodValues> periods;
    };
  } // namespace Postprocess
} // namespace fdas

#endif

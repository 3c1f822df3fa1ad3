#ifndef fdas_actuation_alternating_surface_stretch_h
#define fdas_actuation_alternating_surface_stretch_h

#include <fdas/actuation/stretch_field.h>

namespace fdas
{
  namespace Actuation
  {
    /**
     * The paper's surface contraction (Eqs. 18, 19):
     *   lambda_a = 1 - alpha g(t) exp(-distance / d0)
     * on the active segment  f L <= s <= f L + delta  (f = passive head
     * fraction, L = body length), lambda_a = 1 elsewhere. distance is
     * thickness - zeta from the top surface or zeta from the bottom surface.
     * With "Surfaces = alternating" the top contracts in the first half
     * [0, T/2) and the bottom in the second half [T/2, T) of each period
     * (time measured from the switch-on time). g = 1 (constant) or
     * g = |sin(2 pi t / T)| (sinusoidal): Eq. 19 as printed, alpha sin(2 pi
     * t/T), would turn into an expansion in the second half period, while Fig.
     * 3b has each surface contract in its own half period, so the contraction
     * reading |sin| is used.
     * With a single surface (top or bottom) the timing is a parameter:
     * "always" (constant contraction, or alpha |sin|, every half period: the
     * vacuum studies of Figs. 7-9) or "first half period" (contract in
     * [0, T/2), relax to 1 in [T/2, T): the bell's power and recovery strokes,
     * Fig. 12).
     */
    template <int dim>
    class AlternatingSurfaceStretch : public StretchField<dim>
    {
    public:
      /// Declares profile, amplitude, period, segment, decay, surfaces, timing.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads and checks the parameters (alpha < 1, T > 0, ...).
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// lambda_a(X, t) as in the class documentation.
      double
      stretch(const dealii::Point<dim>             &X,
              const Geometry::BodyCoordinates<dim> &body,
              const double                          t) const override;

    private:
      enum class Surfaces
      {
        alternating,
        alternating_bottom_first,
        both,
        top,
        bottom
      };
      bool     sinusoidal      = false;
      double   alpha           = 0.15;
      double   period          = 2;
      double   head_fraction   = 0.1;
      double   active_length   = 0.4;
      double   decay_length    = -1;
      Surfaces surfaces        = Surfaces::alternating;
      bool     first_half_only = false;
      double   switch_on_time  = 0;
    };
  } // namespace Actuation
} // namespace fdas

#endif

#include <fdas/actuation/alternating_surface_stretch.h>
#include <fdas/core/input_error.h>

#include <algorithm>
#include <cmath>

namespace fdas
{
  namespace Actuation
  {
    namespace
    {
      const std::string alternating_path =
        "Solid/Actuation/Stretch fields/alternating surfaces/";
    }

    template <int dim>
    void
    AlternatingSurfaceStretch<dim>::declare_parameters(
      dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry(
        "Profile",
        "sinusoidal",
        Patterns::Selection("constant|sinusoidal"),
        "Time profile g(t) of lambda_a = 1 - alpha g(t) "
        "exp(-distance/d0): constant (Eq. 18, g = 1) or "
        "sinusoidal (Eq. 19, g = |sin(2 pi t/T)|; the paper's "
        "alpha sin(2 pi t/T) would be an expansion in the second "
        "half period, whereas Fig. 3b has each surface contract "
        "in its own half period, hence |sin|).");
      prm.declare_entry("Amplitude",
                        "0.15",
                        Patterns::Double(0, 1),
                        "Contraction amplitude alpha, 0 <= alpha < 1 (so that "
                        "lambda_a > 0).");
      prm.declare_entry("Period",
                        "2",
                        Patterns::Double(0),
                        "Actuation period T (> 0).");
      prm.declare_entry("Passive head fraction",
                        "0.1",
                        Patterns::Double(0, 1),
                        "Fraction f of the body length (from s = 0, the head) "
                        "that stays passive; the active segment starts at "
                        "s = f * length.");
      prm.declare_entry(
        "Active length",
        "0.4",
        Patterns::Double(0),
        "Length delta (absolute, along s) of the active segment "
        "f * length <= s <= f * length + delta.");
      prm.declare_entry("Decay length",
                        "-1",
                        Patterns::Double(-1),
                        "Decay length d0 of the contraction away from the "
                        "contracting surface (> 0), or -1 for thickness/3 (the "
                        "paper's choice, with the local body thickness).");
      prm.declare_entry("Surfaces",
                        "alternating",
                        Patterns::Selection("alternating|alternating bottom "
                                            "first|both|top|bottom"),
                        "Which surface contracts: alternating = top (zeta = "
                        "thickness) in [0, T/2), bottom (zeta = 0) in [T/2, T) "
                        "of each period; alternating bottom first = the mirror "
                        "image (bottom, then top); both = both surfaces at "
                        "once (each point by its nearer surface: symmetric "
                        "about the mid-surface, a control that must not "
                        "swim); top or bottom = that surface only, "
                        "timed by 'Single surface timing'. For a bell, bottom "
                        "is the inner (subumbrellar) surface.");
      prm.declare_entry(
        "Single surface timing",
        "always",
        Patterns::Selection("always|first half period"),
        "For Surfaces = top or bottom: always = contract at all "
        "times (g = 1, or |sin(2 pi t/T)|: the vacuum studies, "
        "Figs. 7-9); first half period = contract in [0, T/2) "
        "and relax (lambda_a = 1) in [T/2, T) of each period "
        "(the bell's power and recovery strokes, Fig. 12). "
        "Ignored for alternating.");
      prm.declare_entry("Switch-on time",
                        "0",
                        Patterns::Double(0),
                        "lambda_a = 1 before this time; periods are counted "
                        "from it.");
    }

    template <int dim>
    void
    AlternatingSurfaceStretch<dim>::parse_parameters(
      dealii::ParameterHandler &prm)
    {
      sinusoidal = prm.get("Profile") == "sinusoidal";
      alpha      = prm.get_double("Amplitude");
      if (!(alpha < 1))
        throw InputError(alternating_path + "Amplitude",
                         "must be smaller than 1 (alpha = 1 would collapse the "
                         "material to zero length); use 0 <= alpha < 1.");
      period = prm.get_double("Period");
      if (!(period > 0))
        throw InputError(alternating_path + "Period",
                         "must be positive; set T > 0.");
      head_fraction = prm.get_double("Passive head fraction");
      active_length = prm.get_double("Active length");
      decay_length  = prm.get_double("Decay length");
      if (!(decay_length > 0) && decay_length != -1)
        throw InputError(alternating_path + "Decay length",
                         "must be positive, or -1 for thickness/3.");
      const std::string s = prm.get("Surfaces");
      surfaces            = s == "top"    ? Surfaces::top :
                            s == "bottom" ? Surfaces::bottom :
                            s == "both"   ? Surfaces::both :
                            s == "alternating bottom first" ?
                                          Surfaces::alternating_bottom_first :
                                          Surfaces::alternating;
      first_half_only = prm.get("Single surface timing") == "first half period";
      switch_on_time  = prm.get_double("Switch-on time");
    }

    template <int dim>
    double
    AlternatingSurfaceStretch<dim>::stretch(
      const dealii::Point<dim> &,
      const Geometry::BodyCoordinates<dim> &body,
      const double                          t) const
    {
      if (t < switch_on_time)
        return 1;
      const double s0 = head_fraction * body.length;
      if (body.s < s0 || body.s > s0 + active_length)
        return 1;

      const double tau   = t - switch_on_time;
      const double phase = tau / period - std::floor(tau / period); // in [0, 1)
      const bool   first_half = phase < 0.5;

      bool top = true;
      switch (surfaces)
        {
          case Surfaces::alternating:
            top = first_half;
            break;
          case Surfaces::alternating_bottom_first:
            top = !first_half;
            break;
          case Surfaces::both:
            // The nearer surface: the same profile from both sides.
            top = 2 * body.zeta > body.thickness;
            break;
          case Surfaces::top:
          case Surfaces::bottom:
            if (first_half_only && !first_half)
              return 1;
            top = surfaces == Surfaces::top;
            break;
        }

      const double g  = sinusoidal ? std::abs(std::sin(2 * M_PI * phase)) : 1.;
      const double d0 = decay_length > 0 ? decay_length : body.thickness / 3.;
      // Clamped: round-off may put a surface point slightly outside [0, h].
      const double distance =
        std::max(0., top ? body.thickness - body.zeta : body.zeta);
      return 1. - alpha * g * std::exp(-distance / d0);
    }

    template class AlternatingSurfaceStretch<2>;
    template class AlternatingSurfaceStretch<3>;
  } // namespace Actuation
} // namespace fdas

FDAS_REGISTER_STRETCH_FIELD(fdas::Actuation::AlternatingSurfaceStretch,
                            "alternating surfaces",
                            "The paper's surface contraction (Eqs. 18, 19): "
                            "1 - alpha g(t) exp(-distance/d0) on an active "
                            "segment, on the top and bottom surfaces in turn "
                            "or on one of them.")

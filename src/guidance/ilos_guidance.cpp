#include "auvsim/guidance/ilos_guidance.hpp"

#include <array>
#include <cmath>

#include "auvsim/guidance/path_following.hpp"

namespace auvsim {

namespace {

using P = IlosParameters;
constexpr std::array kIlos{
    lookahead_parameter<P>(),
    real_parameter<&P::kappa>("kappa", "-", Range::positive(),
                              "κ, the weight of the cross-track integral"),
};

/// The state: y_int.
struct IlosLaw {
  using Parameters = IlosParameters;
  double steer(const IlosParameters& p, const LegGeometry& g, const Measurement&, double dt_s,
               std::span<double> log) {
    const double psi_d = los_heading_rad(g, p.lookahead_m, p.kappa * integral_m);
    // ẏ_int = Δ y_e / (Δ² + (y_e + κ y_int)²), the denominator bounding the windup.
    log[0] = integral_m;
    const double delta = p.lookahead_m;
    const double shifted = g.cross_track_m + p.kappa * integral_m;
    integral_m += dt_s * delta * g.cross_track_m / (delta * delta + shifted * shifted);
    return psi_d;
  }

  double integral_m = 0;
};

}  // namespace

std::span<const Parameter<IlosParameters>> IlosParameters::parameters() { return kIlos; }

GuidanceLaw ilos_guidance_law() {
  return path_following_law<IlosLaw>(
      "ilos", "integral line of sight: ψ_d = π_k − atan((y_e + κ y_int)/Δ)",
      {{"cross_track_integral_m", "m", "y_int, the integral state of ILOS (κ y_int enters)"}});
}

}  // namespace auvsim

#include "auvsim/guidance/alos_guidance.hpp"

#include <array>
#include <cmath>

#include "auvsim/core/numeric.hpp"
#include "auvsim/guidance/path_following.hpp"

namespace auvsim {

namespace {

using P = AlosParameters;
constexpr std::array kAlos{
    lookahead_parameter<P>(),
    real_parameter<&P::adaptation_gain>("adaptation_gain", "rad/(m·s)", Range::positive(),
                                        "γ, the crab-angle estimate's adaptation gain"),
};

/// The state: β̂.
struct AlosLaw {
  using Parameters = AlosParameters;
  double steer(const AlosParameters& p, const LegGeometry& g, const Measurement&, double dt_s,
               std::span<double> log) {
    const double psi_d = los_heading_rad(g, p.lookahead_m) - crab_estimate_rad;
    log[0] = rad_to_deg(crab_estimate_rad);
    // β̂̇ = γ Δ y_e / √(Δ² + y_e²)
    crab_estimate_rad += dt_s * p.adaptation_gain * p.lookahead_m * g.cross_track_m /
                         std::hypot(p.lookahead_m, g.cross_track_m);
    return psi_d;
  }

  double crab_estimate_rad = 0;
};

}  // namespace

std::span<const Parameter<AlosParameters>> AlosParameters::parameters() { return kAlos; }

GuidanceLaw alos_guidance_law() {
  return path_following_law<AlosLaw>(
      "alos", "adaptive line of sight: ψ_d = π_k − β̂ − atan(y_e/Δ), β̂ the crab angle",
      {{"crab_estimate_deg", "deg", "β̂, ALOS's estimate of the crab angle χ − ψ"}});
}

}  // namespace auvsim

#include "auvsim/guidance/alos3d_guidance.hpp"

#include <array>
#include <cmath>

#include "auvsim/core/numeric.hpp"
#include "auvsim/core/sincos.hpp"
#include "auvsim/guidance/path_following.hpp"

namespace auvsim {

namespace {

using P = Alos3dParameters;
constexpr std::array kAlos3d{
    lookahead_parameter<P>(),
    real_parameter<&P::vertical_lookahead_m>("vertical_lookahead_m", "m", Range::positive(),
                                             "Δ_v, the lookahead distance in the leg's vertical "
                                             "plane"),
    real_parameter<&P::adaptation_gain>("adaptation_gain", "rad/(m·s)", Range::positive(),
                                        "γ_h, the horizontal crab-angle estimate's gain"),
    real_parameter<&P::vertical_adaptation_gain>("vertical_adaptation_gain", "rad/(m·s)",
                                                 Range::positive(),
                                                 "γ_v, the vertical crab-angle estimate's gain"),
    real_parameter<&P::estimate_limit_rad>("estimate_limit_deg", "deg", Range::open(0, 90),
                                           "M_θ: neither estimate grows beyond ±M_θ",
                                           Conversion::degrees),
};

/// One estimate's step: γ Δ e / √(Δ² + e²) over dt, not growing beyond ±limit.
double adapt(double estimate, double gain, double lookahead, double error, double limit,
             double dt_s) {
  const double rate = gain * lookahead * error / std::hypot(lookahead, error);
  if (std::abs(estimate) > limit && estimate * rate > 0) return estimate;
  return estimate + dt_s * rate;
}

/// The state: β̂ and α̂.
struct Alos3dLaw {
  using Parameters = Alos3dParameters;
  Steering steer(const Alos3dParameters& p, const LegGeometry& g, const Measurement&, double dt_s,
                 std::span<double> log) {
    const SinCos elevation = trig::sincos_of(g.elevation_rad);
    const double z_e = g.along_track_m * elevation.sin + g.depth_from_start_m * elevation.cos;
    const Steering out{
        los_heading_rad(g, p.lookahead_m) - crab_rad,
        g.elevation_rad + vertical_crab_rad + std::atan(z_e / p.vertical_lookahead_m)};
    log[0] = rad_to_deg(crab_rad);
    log[1] = rad_to_deg(vertical_crab_rad);
    crab_rad = adapt(crab_rad, p.adaptation_gain, p.lookahead_m, g.cross_track_m,
                     p.estimate_limit_rad, dt_s);
    vertical_crab_rad = adapt(vertical_crab_rad, p.vertical_adaptation_gain, p.vertical_lookahead_m,
                              z_e, p.estimate_limit_rad, dt_s);
    return out;
  }
  double crab_rad = 0;           ///< β̂
  double vertical_crab_rad = 0;  ///< α̂
};

}  // namespace

std::span<const Parameter<Alos3dParameters>> Alos3dParameters::parameters() { return kAlos3d; }

GuidanceLaw alos3d_guidance_law() {
  return path_following_law<Alos3dLaw>(
      "alos3d", "3-D adaptive line of sight: ψ_d and θ_d with crab-angle estimates β̂, α̂",
      {{"crab_estimate_deg", "deg", "β̂, the horizontal crab-angle estimate"},
       {"vertical_crab_estimate_deg", "deg", "α̂, the vertical crab-angle estimate"}});
}

}  // namespace auvsim

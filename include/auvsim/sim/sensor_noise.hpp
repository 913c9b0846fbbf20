// Sensor errors of the autopilot's measurement: a constant bias and white noise per channel,
// added to what the autopilot sees (the plant, the log and the metrics keep the true values).
//   ψ_m = ψ + b_ψ + σ_ψ n,  θ_m = θ + b_θ + σ_θ n,  z_m = z + b_z + σ_z n,
//   (u, v, w)_m = (u, v, w) + σ_v n,  (q, r)_m = (q, r) + σ_ω n,   n ~ N(0, 1) per channel,
// with n drawn from counter-based random numbers keyed by (scenario seed, tick, channel), so a
// tick's noise depends on nothing drawn before it and the run stays bit-reproducible. All zero
// (the default) leaves the measurement untouched, bit for bit.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "auvsim/core/counter_random.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/parameters.hpp"
#include "auvsim/model/vehicle_model.hpp"

namespace auvsim {

/// Scenario table [sensors]; keys as its fields (angles in degrees in files).
struct SensorNoise {
  double heading_bias_rad = 0;
  double heading_white_rad = 0;  ///< standard deviation per tick
  double pitch_bias_rad = 0;
  double pitch_white_rad = 0;
  double depth_bias_m = 0;
  double depth_white_m = 0;
  double velocity_white_mps = 0;  ///< on u, v, w (over ground, as a DVL measures)
  double rate_white_radps = 0;    ///< on q, r

  bool any() const {
    return heading_bias_rad != 0 || heading_white_rad != 0 || pitch_bias_rad != 0 ||
           pitch_white_rad != 0 || depth_bias_m != 0 || depth_white_m != 0 ||
           velocity_white_mps != 0 || rate_white_radps != 0;
  }
  /// The fields as the [sensors] table writes them (degrees where the name says so): the file
  /// reader, validation and the parameters by name all read this one table.
  static std::span<const Parameter<SensorNoise>> parameters();
  /// White-noise deviations ≥ 0 and every value finite (keys as in the file: "heading_white_deg").
  std::optional<ParameterError> validate() const;

  /// The measurement the autopilot sees at `tick` of a run seeded `seed`.
  Measurement apply(const Measurement& truth, std::uint64_t seed, std::uint64_t tick) const {
    Measurement m = truth;
    // One stream per channel, apart from the current's (std::mt19937_64 on the seed).
    const auto white = [&](double sigma, std::uint64_t channel) {
      return sigma == 0 ? 0.0 : sigma * CounterRandom(seed, tick, kStream + channel).normal();
    };
    m.psi_rad = wrap_angle(m.psi_rad + heading_bias_rad + white(heading_white_rad, 0));
    m.theta_rad += pitch_bias_rad + white(pitch_white_rad, 1);
    m.z_m += depth_bias_m + white(depth_white_m, 2);
    m.u_mps += white(velocity_white_mps, 3);
    m.v_mps += white(velocity_white_mps, 4);
    m.w_mps += white(velocity_white_mps, 5);
    m.q_radps += white(rate_white_radps, 6);
    m.r_radps += white(rate_white_radps, 7);
    return m;
  }
  static constexpr std::uint64_t kStream = 0x5e45045000ULL;
};

}  // namespace auvsim

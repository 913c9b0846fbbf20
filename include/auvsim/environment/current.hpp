// Ocean current models (paper eq. 4 and Section 4.3). A current is a velocity field in {I},
// uniform in space, that depends on time only:
//   u_c = U_C cos θ_c cos ψ_c,  v_c = U_C cos θ_c sin ψ_c,  w_c = U_C sin θ_c.
// Before start_s the current is zero (the paper switches it on "after the first expected
// value"); from start_s on it is the model's. The switch-on is a discontinuity in time, so the
// simulator ends an RK4 step there and the step that ends at start_s sees the left limit
// (velocity_I_in_step). The controllers never see the current.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "auvsim/core/frames.hpp"
#include "auvsim/core/parameters.hpp"
#include "auvsim/environment/current_kernel.hpp"

namespace auvsim {

enum class CurrentModel {
  none,               ///< Case 1
  constant,           ///< Case 2: fixed U_C, ψ_c, θ_c
  varying_direction,  ///< Case 3: ψ_c, θ_c = mean + amplitude·sin(ω t)
  random_speed,       ///< Case 4: Case 3 directions, U_C a Gauss–Markov process
  /// Speed and direction that change during a mission, each by a first-order approach to a
  /// new value from its own time (MSS SIMremus100.m's current):
  ///   U_C(t) = U_0 for t < t_U, else U_1 + (U_0 − U_1) exp(−(t − t_U)/τ_U)  (τ_U = 0: a step)
  ///   ψ_c(t) likewise from ψ_0 to ψ_1 from t_ψ with τ_ψ; θ_c constant.
  changing,
};

const char* to_string(CurrentModel model);

/// The model names as files write them, in enum order.
const std::vector<std::string>& current_model_names();

struct CurrentConfig {
  CurrentModel model = CurrentModel::none;
  double start_s = 0;                ///< the current is zero before this time
  double speed_mps = 0;              ///< U_C (constant, varying_direction)
  double heading_rad = 0;            ///< ψ_c mean, from north towards east
  double elevation_rad = 0;          ///< θ_c mean, positive with a downward (NED +z) component
  double heading_amplitude_rad = 0;  ///< varying_direction, random_speed
  double elevation_amplitude_rad = 0;
  double angular_frequency_radps = 0;  ///< ω of the direction oscillation
  /// random_speed: first-order Gauss–Markov (Ornstein–Uhlenbeck) process
  ///   dU = −(U − mean)/T_c dt + σ √(2/T_c) dW,
  /// sampled exactly on its own grid of sample_period_s (independent of the plant step) and
  /// interpolated linearly, then clamped at 0. Stationary mean `speed_mps`, std `speed_std_mps`.
  double speed_std_mps = 0;
  double correlation_time_s = 1;
  double sample_period_s = 0.05;
  /// changing: U_1, t_U, τ_U and ψ_1, t_ψ, τ_ψ (speed_mps and heading_rad are U_0 and ψ_0).
  double final_speed_mps = 0;
  double speed_change_s = 0;
  double speed_time_constant_s = 0;
  double final_heading_rad = 0;
  double heading_change_s = 0;
  double heading_time_constant_s = 0;

  /// The upper bound of speed_mps: a current faster than this is outside any ocean [m/s].
  static constexpr double kMaxSpeed_mps = 5;

  /// The keys (as under [current] in a scenario file) that `model` reads, "model" first.
  static std::vector<std::string> keys_of(CurrentModel model);
  /// Every key any model reads.
  static std::vector<std::string> all_keys();
  /// Ranges and relations of the fields the model reads (keys as in keys_of).
  std::optional<ParameterError> validate() const;
};

/// A current ready to be evaluated. Random models draw their whole path at construction from
/// the seed (a portable generator: the same seed gives the same path on every platform).
/// The constructor throws InvalidParameterError for a config that validate() refuses.
class CurrentField {
 public:
  CurrentField(const CurrentConfig& config, std::uint64_t seed, double duration_s);

  /// Current velocity in {I} at time t [m/s] (the right limit at the switch-on: on from start_s):
  /// current_velocity(parts(t_s)) (environment/current_kernel.hpp).
  Vector3 velocity_I(double t_s) const;
  /// The parts of the velocity at time t: speed, direction before its oscillation, and the
  /// oscillation's terms.
  CurrentPartsOf<double> parts(double t_s) const;
  /// For a model whose direction changes only by its oscillation (every model but `changing`:
  /// steady_direction()), what parts(t) holds at every t where the speed is not zero, but t_s
  /// and speed_mps (left zero here): a driver that evaluates the current every tick sets these
  /// once and takes speed_mps(t) each tick (sim/lockstep_lanes.hpp). Where the speed is zero,
  /// current_velocity gives zero whatever the other parts.
  CurrentPartsOf<double> steady_parts() const;
  bool steady_direction() const { return config_.model != CurrentModel::changing; }
  /// The current as seen by an integration step that starts at step_start_s ≤ t_s: zero for a
  /// step that starts before the switch-on (the caller ends such a step at switch_on_s(), so
  /// its last stage sees the left limit), velocity_I(t_s) otherwise.
  Vector3 velocity_I_in_step(double t_s, double step_start_s) const {
    return step_start_s < switch_on_s() ? Vector3{} : velocity_I(t_s);
  }
  /// When the current switches on [s]: start_s, or +∞ for the model `none`.
  double switch_on_s() const;
  /// U_C at time t [m/s] (0 before start).
  double speed_mps(double t_s) const;
  /// ψ_c and θ_c at time t [rad].
  double heading_rad(double t_s) const;
  double elevation_rad(double t_s) const;

  const CurrentConfig& config() const { return config_; }

 private:
  CurrentConfig config_;
  std::vector<double> speed_samples_;  ///< random_speed only, at k·sample_period_s after start
};

}  // namespace auvsim

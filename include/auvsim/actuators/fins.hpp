// Fin lift (paper eq. 2) and its inverse, the fin servo (eq. 3) and the thruster. Inline: the
// plant derivative calls them four times per RK4 step.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "auvsim/core/numeric.hpp"
#include "auvsim/core/value_type.hpp"
#include "auvsim/model/vehicle.hpp"

namespace auvsim {

/// Fin moment τ = ½ ρ A V² C_L x δ [N·m] for fin angle δ [rad] at speed V through the water.
inline double fin_moment(const FinParams& fin, double rho, double speed_mps, double angle_rad) {
  return fin.moment_coefficient(rho) * speed_mps * speed_mps * angle_rad;
}

/// Inverse of fin_moment over the value type (core/value_type.hpp), from the fin's moment
/// coefficient ½ ρ A C_L x: the fin angle [rad] that gives the demanded moment at speed V, with
/// |V| floored at kSpeedFloor_mps (core/numeric.hpp). Not saturated.
template <class V>
inline AUVSIM_VALUE_INLINE V fin_angle_for_moment_value(const V& moment_coefficient,
                                                        const V& speed_mps, const V& moment_Nm) {
  const V speed = max_value(abs_value(speed_mps), V{} + kSpeedFloor_mps);
  return moment_Nm / (moment_coefficient * speed * speed);
}
/// fin_angle_for_moment_value of a fin in water of density rho [kg/m³].
inline double fin_angle_for_moment(const FinParams& fin, double rho, double speed_mps,
                                   double moment_Nm) {
  return fin_angle_for_moment_value(fin.moment_coefficient(rho), speed_mps, moment_Nm);
}

/// A commanded fin angle clamped to ±command_limit_rad (the fin's angle limit over the servo
/// gain K), over the value type.
template <class V>
inline AUVSIM_VALUE_INLINE V saturate_fin_value(const V& command_limit_rad, const V& command_rad) {
  return clamp_value(command_rad, -command_limit_rad, command_limit_rad);
}
/// Saturates a commanded fin angle so that the servo's steady state K·δ_d stays in ±limit_rad,
/// the fin's angle limit (ServoParams::rudder_limit_rad, elevator_limit_rad).
inline double saturate_fin_command(const ServoParams& servo, double limit_rad, double command_rad) {
  return saturate_fin_value(limit_rad / servo.gain, command_rad);
}

/// Servo rate δ̇ = clamp((K δ_d − δ)/T, ±rate limit) [rad/s] (eq. 3, with the servo's rate
/// limit where it has one); held at zero where δ is at the fin's limit `limit_rad` and the
/// command pushes it further out. Without branches, so that lanes of plants vectorise
/// (model/sprite200_lanes.hpp); with no rate limit the clamp is by ±∞, which leaves every bit.
inline double servo_rate(const ServoParams& servo, double limit_rad, double command_rad,
                         double angle_rad) {
  const double fastest = servo.rate_limit_rad_per_s > 0 ? servo.rate_limit_rad_per_s
                                                        : std::numeric_limits<double>::infinity();
  const double rate = std::min(
      std::max((servo.gain * command_rad - angle_rad) / servo.time_constant_s, -fastest), fastest);
  const bool held = (angle_rad >= limit_rad && rate > 0) || (angle_rad <= -limit_rad && rate < 0);
  return held ? 0.0 : rate;
}

/// Thrust τ_x = c_T n|n| [N] at propeller speed n [rpm], n clamped to ±max_rpm.
inline double thrust_N(const ThrusterParams& thruster, double rpm) {
  const double n = std::clamp(rpm, -thruster.max_rpm, thruster.max_rpm);
  return thruster.thrust_coefficient_N_per_rpm2 * n * std::abs(n);
}

}  // namespace auvsim

// The standard manoeuvres of a 6-DOF vehicle: turning circle, horizontal and vertical zig-zag,
// spiral, depth change. Each is a fixed-step classical RK4 integration of the rigid body
// (model/prestero6dof.hpp) with the fins driven as the manoeuvre says; the figures come from
// analysis/manoeuvre_figures.hpp.
//
// Two sets of conditions (docs/remus100.md):
//   * reference: ideal fins (an angle acts the instant it is commanded, no limit), the pitch
//     hold δs = k_θ (θ − θ_c) + k_q q evaluated continuously (inside every RK4 stage), step
//     0.01 s; the conditions under which published REMUS-100 figures are compared;
//   * realistic: the vehicle's first-order fin servos with their angle limit ([servo]), and
//     the pitch hold sampled once per control period and held (a digital autopilot).
// A zig-zag's switch instant is located exactly: the step that crosses the switch angle is
// shortened by bisection until the angle is reached, and integration continues from there.
#pragma once

#include <vector>

#include "auvsim/analysis/manoeuvre_figures.hpp"
#include "auvsim/model/prestero6dof.hpp"

namespace auvsim {

enum class FinActuation {
  ideal,  ///< the commanded angle acts at once, unlimited
  servo,  ///< δ̇ = (K δ_c − δ)/T, |δ| ≤ δ_max (the vehicle's [servo])
};

struct ManoeuvreSettings {
  double step_s = 0.01;            ///< RK4 step
  double initial_speed_mps = 1.5;  ///< u at t = 0 (v = w = p = q = r = 0, level, ψ = 0)
  double initial_depth_m = 10;
  FinActuation actuation = FinActuation::ideal;
  /// 0: the pitch hold is evaluated in every RK4 stage (continuous); > 0: sampled at this
  /// period and held (must be a multiple of step_s).
  double control_period_s = 0;
  double pitch_hold_kp = 3;  ///< k_θ [rad of stern plane per rad of pitch error]
  double pitch_hold_kd = 2;  ///< k_q [rad per rad/s]
  double commanded_pitch_rad = 0;

  /// The reference conditions of published comparisons (ideal fins, continuous pitch hold).
  static ManoeuvreSettings reference() { return {}; }
  /// auvsim's realistic conditions: servos with their limit, a 100 Hz pitch hold.
  static ManoeuvreSettings realistic() {
    ManoeuvreSettings s;
    s.actuation = FinActuation::servo;
    s.control_period_s = 0.01;
    return s;
  }
  /// Throws InvalidParameterError for a non-positive step, a period that is not a multiple
  /// of the step, and the like.
  void validate() const;
};

struct ManoeuvreRun {
  ManoeuvreTrace trace;                ///< every step (and every switch instant)
  std::vector<double> switch_times_s;  ///< zig-zag switch instants
};

/// Rudder held at `rudder_rad` from t = 0 for `duration_s`, the pitch hold on the stern planes.
ManoeuvreRun run_turning_circle(const SixDofRigidBody& body, double rudder_rad, double duration_s,
                                const ManoeuvreSettings& settings);

/// Zig-zag: at t = 0 the fin goes to the angle that increases the zig-zag angle (horizontal:
/// δr = −fin_rad, a starboard turn, ψ increasing; vertical: δs = −fin_rad, nose up); when the
/// angle reaches +switch_angle_rad the fin reverses, at −switch_angle_rad it reverses back.
/// A negative fin_rad runs the mirror image (angle driven down first, −switch angle first).
/// Horizontal: the stern planes hold pitch; vertical: the rudder is at 0.
ManoeuvreRun run_zigzag(const SixDofRigidBody& body, double fin_rad, double switch_angle_rad,
                        ZigZagPlane plane, double duration_s, const ManoeuvreSettings& settings);

/// Spiral test: the rudder held at each angle of `rudders_rad` in turn for `hold_s`, the state
/// carried from one hold to the next (so a directionally unstable vehicle shows its
/// hysteresis); each point's rates are means over the last `average_s` of its hold.
std::vector<SpiralPoint> run_spiral(const SixDofRigidBody& body,
                                    const std::vector<double>& rudders_rad, double hold_s,
                                    double average_s, const ManoeuvreSettings& settings);

/// Depth change: from the initial depth to `target_depth_m`, by a commanded pitch
/// θ_c = clamp(−k_z (z_target − z), ±max_pitch_rad) given to the pitch hold; rudder at 0.
struct DepthChangeSettings {
  double target_depth_m = 15;
  double depth_gain_rad_per_m = 0.2;                         ///< k_z
  double max_pitch_rad = 20 * 3.14159265358979323846 / 180;  ///< 20°
  double duration_s = 100;
};
ManoeuvreRun run_depth_change(const SixDofRigidBody& body, const DepthChangeSettings& depth,
                              const ManoeuvreSettings& settings);

/// Figures of a depth change: rise time (10 % to 90 % of the change), overshoot beyond the
/// target [m], settling time (last entry into ±settle_band_m of the target); NaN when not
/// reached.
struct DepthChangeFigures {
  double start_depth_m = 0, target_depth_m = 0;
  double rise_time_s = 0;
  double overshoot_m = 0;
  double settling_time_s = 0;
  double max_pitch_rad = 0;  ///< largest |θ|
};
DepthChangeFigures depth_change_figures(const ManoeuvreTrace& trace, double target_depth_m,
                                        double settle_band_m = 0.05);

}  // namespace auvsim

// The 5-DOF plant of the paper (eqs. 5–7) with the fin servos: the Sprite 200 model. Its
// derivative is a pure function of (vehicle, state, input, current). See docs/model.md for
// the equations as implemented.
//
// Frames: η = [x y z θ ψ] in the North-East-Down inertial frame {I}; ν_r = [u_r v_r w_r q r]
// is the body velocity relative to the water ("velocity synthesis": the dynamics act on
// ν_r and the current is added back in the kinematics).
#pragma once

#include <array>
#include <span>

#include "auvsim/core/frames.hpp"
#include "auvsim/core/trig.hpp"
#include "auvsim/core/value_type.hpp"
#include "auvsim/model/sprite200_kernel.hpp"
#include "auvsim/model/vehicle.hpp"
#include "auvsim/model/vehicle_model.hpp"

namespace auvsim {

/// Indices into PlantState.
enum StateIndex : int {
  kX = 0,     ///< north [m]
  kY,         ///< east [m]
  kZ,         ///< down [m]
  kTheta,     ///< pitch [rad]
  kPsi,       ///< yaw [rad] (not wrapped inside the plant)
  kUr,        ///< surge relative to water [m/s]
  kVr,        ///< sway relative to water [m/s]
  kWr,        ///< heave relative to water [m/s]
  kQ,         ///< pitch rate [rad/s]
  kR,         ///< yaw rate [rad/s]
  kRudder,    ///< vertical fin angle δ_r [rad]
  kElevator,  ///< horizontal fin angle δ_q [rad]
  kStateSize,
};

using PlantState = std::array<double, kStateSize>;

/// Inputs held constant over one integration step.
struct PlantInput {
  double rudder_command_rad = 0;    ///< δ_d for the vertical fins (already saturated)
  double elevator_command_rad = 0;  ///< δ_d for the horizontal fins
  double thrust_N = 0;              ///< τ_x
};

/// The measurement of a state over the value type (core/value_type.hpp: a double for one run,
/// lanes of runs in lockstep): pose, over-ground body velocity ν = ν_r + Rᵀ v_c and rates at
/// time t, with the current v_c in {I} at t and the state's attitude sines and cosines given,
/// ψ wrapped to (−π, π]. Sprite200Model::measure is its double instance.
template <class V>
inline AUVSIM_VALUE_INLINE MeasurementOf<V> sprite200_measure(
    const std::array<V, kStateSize>& s, const V& time_s, const V& current_x_I, const V& current_y_I,
    const V& current_z_I, const V& sin_theta, const V& cos_theta, const V& sin_psi,
    const V& cos_psi) {
  V c_x, c_y, c_z;  // the current in {B}
  inertial_to_body_value(sin_theta, cos_theta, sin_psi, cos_psi, current_x_I, current_y_I,
                         current_z_I, c_x, c_y, c_z);
  MeasurementOf<V> m;
  m.time_s = time_s;
  m.x_m = s[kX];
  m.y_m = s[kY];
  m.z_m = s[kZ];
  m.theta_rad = s[kTheta];
  m.psi_rad = wrap_angle_value(s[kPsi]);
  m.u_mps = s[kUr] + c_x;
  m.v_mps = s[kVr] + c_y;
  m.w_mps = s[kWr] + c_z;
  m.q_radps = s[kQ];
  m.r_radps = s[kR];
  return m;
}

/// The bounds of a Sprite 200 state (Sprite200Model::check), over the value type: where
/// a variable is not finite, |θ| ≥ 85°, the speed through the water exceeds 20 m/s or |z|
/// exceeds 10 km. Each is its own test, so that check() names the one that failed.
struct Sprite200Bounds {
  static constexpr double kMaxPitch_deg = 85;  ///< the 5-DOF kinematics are singular at ±90°
  static constexpr double kMaxSpeedThroughWater_mps = 20;
  static constexpr double kMaxDepthMagnitude_m = 1e4;

  template <class V>
  static AUVSIM_VALUE_INLINE V speed_through_water(const V& u_r, const V& v_r, const V& w_r) {
    return sqrt_value(u_r * u_r + v_r * v_r + w_r * w_r);
  }
  template <class V>
  static AUVSIM_VALUE_INLINE Mask<V> pitch_beyond(const V& theta_rad) {
    return mask_of<V>(abs_value(theta_rad) >= deg_to_rad(kMaxPitch_deg));
  }
  template <class V>
  static AUVSIM_VALUE_INLINE Mask<V> speed_beyond(const V& speed_mps) {
    return mask_of<V>(speed_mps > kMaxSpeedThroughWater_mps);
  }
  template <class V>
  static AUVSIM_VALUE_INLINE Mask<V> depth_beyond(const V& z_m) {
    return mask_of<V>(abs_value(z_m) > kMaxDepthMagnitude_m);
  }
  /// Where any bound is broken.
  template <class V>
  static AUVSIM_VALUE_INLINE Mask<V> broken(const std::array<V, kStateSize>& s) {
    Mask<V> out{};
    for (int i = 0; i < kStateSize; ++i) out = mask_or(out, mask_not(finite_mask(s[i])));
    out = mask_or(out, pitch_beyond(s[kTheta]));
    out = mask_or(out, speed_beyond(speed_through_water(s[kUr], s[kVr], s[kWr])));
    return mask_or(out, depth_beyond(s[kZ]));
  }
};

/// Absolute (over-ground) body velocity ν = ν_r + Rᵀ v_c (eq. 5 solved for ν).
Vector3 absolute_body_velocity(const PlantState& state, const Vector3& current_I);

/// Speed through the water V = |[u_r v_r w_r]| [m/s].
double speed_through_water(const PlantState& state);

/// The coefficient of sin θ in the pitch restoring moment [N·m]: −Z_B·B for the physical sign,
/// +Z_B·B for the paper's printed one. The plant and the model-based controllers share it.
double pitch_restoring_coefficient(const Vehicle& vehicle);

/// Pitch restoring moment g_θ = pitch_restoring_coefficient · sin θ [N·m].
double pitch_restoring_moment(const Vehicle& vehicle, double theta_rad);
/// The same from θ's sine and cosine (the plant derivative has them).
double pitch_restoring_moment(const Vehicle& vehicle, const SinCos& theta);

/// The state derivative (eqs. 2, 3, 6, 7). current_I is the current velocity in {I}.
PlantState plant_derivative(const Vehicle& vehicle, const PlantState& state,
                            const PlantInput& input, const Vector3& current_I);

/// Pitch and yaw of a state with their sines and cosines: the trigonometry of the derivative.
struct AttitudeTrig {
  double theta_rad = 0;
  double psi_rad = 0;
  SinCos theta;
  SinCos psi;
};
AttitudeTrig attitude_trig(const PlantState& state);
/// The same for a state near `base`'s angles (an RK4 stage near its step's start), from base's
/// sines and cosines (core/trig.hpp: equal to attitude_trig(state) to round-off, and to base
/// bit for bit when the angles are base's).
AttitudeTrig attitude_trig_near(const PlantState& state, const AttitudeTrig& base);

/// plant_derivative with the trigonometry of `state` given.
PlantState plant_derivative(const Vehicle& vehicle, const PlantState& state,
                            const PlantInput& input, const Vector3& current_I,
                            const AttitudeTrig& trig);
/// The same with the vehicle's constants taken once (model/sprite200_kernel.hpp).
inline PlantState plant_derivative(const Sprite200Constants& constants, const PlantState& state,
                                   const PlantInput& input, const Vector3& current_I,
                                   const AttitudeTrig& trig) {
  PlantState d;
  sprite200_derivative<1>(constants, state.data(), input.rudder_command_rad,
                          input.elevator_command_rad, input.thrust_N, current_I.x, current_I.y,
                          current_I.z, trig.theta.sin, trig.theta.cos, trig.psi.sin, trig.psi.cos,
                          d.data());
  return d;
}

/// The Sprite 200 plant as a VehicleModel (model/vehicle_model.hpp).
class Sprite200Model {
 public:
  using Params = Vehicle;
  using State = PlantState;
  using Input = PlantInput;

  /// Physical bounds of a run: beyond them the state is reported as diverged.
  static constexpr bool kHasRoll = false;  ///< 5-DOF: φ = p = 0 (RunStart::roll)
  static constexpr double kMaxPitch_deg = Sprite200Bounds::kMaxPitch_deg;
  static constexpr double kMaxSpeedThroughWater_mps = Sprite200Bounds::kMaxSpeedThroughWater_mps;
  static constexpr double kMaxDepthMagnitude_m = Sprite200Bounds::kMaxDepthMagnitude_m;

  explicit Sprite200Model(Vehicle vehicle) : vehicle_(std::move(vehicle)), constants_(vehicle_) {}

  static std::span<const StateVariable> state_layout();
  const Vehicle& params() const { return vehicle_; }
  /// The derivative's constants of params() (model/sprite200_kernel.hpp).
  const Sprite200Constants& constants() const { return constants_; }

  State initial_state(const InitialCondition& initial) const;
  /// Thrust from the propeller speed; the fin commands pass through.
  Input input(const ActuatorCommand& command) const;
  State derivative(const State& state, const Input& input, const Vector3& current_I) const {
    return plant_derivative(constants_, state, input, current_I, attitude_trig(state));
  }
  /// The RK4 stage hook (StagedVehicleModel, model/vehicle_model.hpp): the attitude's sines
  /// and cosines at a step's start, and the derivative at each stage from them.
  using StageBase = AttitudeTrig;
  StageBase stage_base(const State& step_start) const { return attitude_trig(step_start); }
  State derivative(const State& stage, const Input& input, const Vector3& current_I,
                   const StageBase& base) const {
    return plant_derivative(constants_, stage, input, current_I, attitude_trig_near(stage, base));
  }
  /// The servo rate is cut at the limits; integration stages can still overshoot by a hair.
  void project(State& state) const;
  /// Throws SimulationError for a non-finite state, |θ| ≥ 85°, a runaway speed or depth.
  void check(const State& state, double t_s) const;
  Measurement measure(const State& state, const Vector3& current_I, double t_s) const;
  /// measure() with the state's stage_base (the tick's one trigonometry, shared with RK4).
  Measurement measure(const State& state, const Vector3& current_I, double t_s,
                      const StageBase& base) const;
  /// The log of a state; the absolute velocities come from `truth`, its measure() (so the
  /// frame rotation is computed once per tick).
  VehicleLog log(const State& state, const Measurement& truth) const;

 private:
  Vehicle vehicle_;
  Sprite200Constants constants_;
};

static_assert(VehicleModel<Sprite200Model>);

}  // namespace auvsim

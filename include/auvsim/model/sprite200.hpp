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

/// Absolute (over-ground) body velocity ν = ν_r + Rᵀ v_c (eq. 5 solved for ν).
Vector3 absolute_body_velocity(const PlantState& state, const Vector3& current_I);

/// Speed through the water V = |[u_r v_r w_r]| [m/s].
double speed_through_water(const PlantState& state);

/// The coefficient of sin θ in the pitch restoring moment [N·m]: −Z_B·B for the physical sign,
/// +Z_B·B for the paper's printed one. The plant and the model-based controllers share it.
double pitch_restoring_coefficient(const Vehicle& vehicle);

/// Pitch restoring moment g_θ = pitch_restoring_coefficient · sin θ [N·m].
double pitch_restoring_moment(const Vehicle& vehicle, double theta_rad);

/// The state derivative (eqs. 2, 3, 6, 7). current_I is the current velocity in {I}.
PlantState plant_derivative(const Vehicle& vehicle, const PlantState& state,
                            const PlantInput& input, const Vector3& current_I);

/// The Sprite 200 plant as a VehicleModel (model/vehicle_model.hpp).
class Sprite200Model {
 public:
  using Params = Vehicle;
  using State = PlantState;
  using Input = PlantInput;

  /// Physical bounds of a run: beyond them the state is reported as diverged.
  static constexpr double kMaxPitch_deg = 85;  ///< the 5-DOF kinematics are singular at ±90°
  static constexpr double kMaxSpeedThroughWater_mps = 20;
  static constexpr double kMaxDepthMagnitude_m = 1e4;

  explicit Sprite200Model(Vehicle vehicle) : vehicle_(std::move(vehicle)) {}

  static std::span<const StateVariable> state_layout();
  const Vehicle& params() const { return vehicle_; }

  State initial_state(const InitialCondition& initial) const;
  /// Thrust from the propeller speed; the fin commands pass through.
  Input input(const ActuatorCommand& command) const;
  State derivative(const State& state, const Input& input, const Vector3& current_I) const {
    return plant_derivative(vehicle_, state, input, current_I);
  }
  /// The servo rate is cut at the limits; integration stages can still overshoot by a hair.
  void project(State& state) const;
  /// Throws SimulationError for a non-finite state, |θ| ≥ 85°, a runaway speed or depth.
  void check(const State& state, double t_s) const;
  Measurement measure(const State& state, const Vector3& current_I, double t_s) const;
  /// The log of a state; the absolute velocities come from `truth`, its measure() (so the
  /// frame rotation is computed once per tick).
  VehicleLog log(const State& state, const Measurement& truth) const;

 private:
  Vehicle vehicle_;
};

static_assert(VehicleModel<Sprite200Model>);

}  // namespace auvsim

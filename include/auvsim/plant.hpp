// The 5-DOF plant of the paper (eqs. 5–7) with the fin servos: a pure function of
// (state, inputs, current, vehicle). See docs/model.md for the equations as implemented.
//
// Frames: η = [x y z θ ψ] in the North-East-Down inertial frame {I}; ν_r = [u_r v_r w_r q r]
// is the body velocity relative to the water ("velocity synthesis": the dynamics act on
// ν_r and the current is added back in the kinematics).
#pragma once

#include <array>

#include "auvsim/vehicle.hpp"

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

/// A velocity in {I} [m/s].
struct Vector3 {
  double x = 0, y = 0, z = 0;
};

/// Body velocity [u v w] from the inertial velocity: R(θ, ψ)ᵀ v_I, R = R_z(ψ) R_y(θ) (roll 0).
Vector3 inertial_to_body(double theta_rad, double psi_rad, const Vector3& v_I);
/// Inertial velocity from body velocity: R(θ, ψ) v_B.
Vector3 body_to_inertial(double theta_rad, double psi_rad, const Vector3& v_B);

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

}  // namespace auvsim

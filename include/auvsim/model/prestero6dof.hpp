// The 6-DOF model of a torpedo-shaped AUV in the form of Prestero (2001, Ch. 3 and App. E), as
// used for REMUS-100: rigid body with a constant 6×6 mass matrix (rigid-body and added mass
// with their off-diagonal couplings), rigid-body Coriolis and centripetal terms, quadratic
// cross-flow damping, body lift and Munk moment, fin forces and moments, restoring forces from
// a CG offset from the CB, and a constant thrust. docs/remus100.md writes the equations out.
//
// Frames: η = [x y z φ θ ψ], NED {I} position and ZYX Euler angles; ν_r = [u v w p q r], body
// {B} (x forward, y starboard, z down) velocity relative to the water, origin at the centre of
// buoyancy. The dynamics act on ν_r and the current (constant in {I}) is added in the
// kinematics, as for the Sprite 200 model (velocity synthesis).
//
// Euler angles, not quaternions: every manoeuvre the field runs on such a vehicle keeps |θ| far
// from 90° (the singularity of ψ̇ = (q sin φ + r cos φ) / cos θ), the coefficients and the
// controllers are written in Euler angles, and check() stops a run with a clear error at
// |θ| ≥ 85° before the singularity is near.
//
// Signs (Prestero): a positive rudder δr gives N = N_uuδr u² δr < 0 for N_uuδr < 0, i.e. it turns
// the vehicle to port; a positive stern plane δs gives a nose-down moment and, with
// Z_uuδs < 0, an upward force.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/core/frames.hpp"
#include "auvsim/core/parameters.hpp"
#include "auvsim/model/vehicle.hpp"  // ServoParams
#include "auvsim/model/vehicle_model.hpp"

namespace auvsim {

/// The rigid body ([body] of a 6-DOF vehicle file). Positions of the CG and CB are in {B},
/// relative to the body origin; Prestero puts the origin at the CB.
struct SixDofBody {
  double mass_kg = 0;
  double length_m = 0;    ///< overall length (documentation and checks only)
  double weight_N = 0;    ///< W
  double buoyancy_N = 0;  ///< B
  double Ixx_kg_m2 = 0, Iyy_kg_m2 = 0, Izz_kg_m2 = 0;  ///< about the body origin
  double x_g_m = 0, y_g_m = 0, z_g_m = 0;              ///< centre of gravity
  double x_b_m = 0, y_b_m = 0, z_b_m = 0;              ///< centre of buoyancy

  static std::span<const Parameter<SixDofBody>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

/// Hydrodynamic coefficients in Prestero's combined form ([hydro]). Quadratic damping terms
/// multiply x|x| (X_uu is X_u|u|), except X_qq q², X_rr r² (and the added-mass cross terms,
/// which multiply the products their names say). "dot" names are added masses.
struct SixDofHydro {
  // added mass
  double X_udot = 0, Y_vdot = 0, Z_wdot = 0, K_pdot = 0, M_qdot = 0, N_rdot = 0;
  double Y_rdot = 0, Z_qdot = 0, M_wdot = 0, N_vdot = 0;
  // surge
  double X_uu = 0, X_wq = 0, X_qq = 0, X_vr = 0, X_rr = 0;
  // sway
  double Y_vv = 0, Y_rr = 0, Y_uv = 0, Y_wp = 0, Y_ur = 0, Y_pq = 0;
  // heave
  double Z_ww = 0, Z_qq = 0, Z_uw = 0, Z_uq = 0, Z_vp = 0, Z_rp = 0;
  // roll
  double K_pp = 0;
  // pitch
  double M_ww = 0, M_qq = 0, M_rp = 0, M_uq = 0, M_uw = 0, M_vp = 0;
  // yaw
  double N_vv = 0, N_rr = 0, N_uv = 0, N_pq = 0, N_wp = 0, N_ur = 0;

  static std::span<const Parameter<SixDofHydro>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

/// The speed whose square the fin lift multiplies.
enum class FinLiftSpeed {
  surge,        ///< u² (Prestero 2001)
  water_speed,  ///< V² = u² + v² + w², the speed through the water (the BISMC paper's eq. 2)
};

/// Fin lift as forces and moments proportional to u² δ ([fins]), or V² δ.
struct SixDofFins {
  double Y_uudr = 0;  ///< rudder sway force [kg/(m·rad)]
  double N_uudr = 0;  ///< rudder yaw moment [kg/rad]
  double Z_uuds = 0;  ///< stern-plane heave force [kg/(m·rad)]
  double M_uuds = 0;  ///< stern-plane pitch moment [kg/rad]
  FinLiftSpeed lift_speed = FinLiftSpeed::surge;

  static std::span<const Parameter<SixDofFins>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

/// Propulsion ([propulsion]): a constant thrust along x_B and its roll torque.
struct SixDofPropulsion {
  double thrust_N = 0;        ///< X_T (Prestero's X_prop)
  double roll_torque_Nm = 0;  ///< K_T (Prestero's K_prop)

  static std::span<const Parameter<SixDofPropulsion>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

/// A 6-DOF vehicle: the constant description the model is built from.
struct SixDofVehicle {
  std::string name;
  std::string source_file;  ///< where it was loaded from ("" when built in code)
  SixDofBody body;
  SixDofHydro hydro;
  SixDofFins fins;
  SixDofPropulsion propulsion;
  ServoParams servo;         ///< the fin servos of the realistic runs ([servo])
  bool roll_locked = false;  ///< p = φ = 0 identically (the 5-DOF variant)

  /// Ranges, then physical sense: positive diagonal of the mass matrix, and a mass matrix that
  /// is symmetric positive definite (keys as in the file: "body.mass_kg", "hydro.Y_rdot").
  std::optional<ParameterError> validate() const;
};

/// Every parameter of a 6-DOF vehicle by its dotted file key ("body.mass_kg", "hydro.Y_vv",
/// "fins.Y_uudr", "propulsion.thrust_N", "servo.max_angle_deg"), in file order.
std::vector<std::string> six_dof_parameter_names();
/// Sets one by its dotted key, the value as a file writes it (degrees for a _deg name; a choice
/// by the index of its name). Throws InvalidParameterError for an unknown key, with a "did you
/// mean"; does not validate (call SixDofVehicle::validate()).
void set_six_dof_parameter(SixDofVehicle& vehicle, std::string_view key, double value);
/// Reads one by its dotted key; throws InvalidParameterError for an unknown key.
double get_six_dof_parameter(const SixDofVehicle& vehicle, std::string_view key);

/// Indices into SixDofState: the rigid body's 12 states.
enum SixDofIndex : int {
  k6X = 0,  ///< north [m]
  k6Y,      ///< east [m]
  k6Z,      ///< down [m]
  k6Phi,    ///< roll [rad]
  k6Theta,  ///< pitch [rad]
  k6Psi,    ///< yaw [rad], continuous
  k6U,      ///< surge relative to the water [m/s]
  k6V,      ///< sway relative to the water [m/s]
  k6W,      ///< heave relative to the water [m/s]
  k6P,      ///< roll rate [rad/s]
  k6Q,      ///< pitch rate [rad/s]
  k6R,      ///< yaw rate [rad/s]
  k6StateSize,
};
using SixDofState = std::array<double, k6StateSize>;

/// Copies the first 12 entries of a state laid out as SixDofIndex (a SixDofState, or one that
/// carries more after them) into the fields of the same names of `out`: x_m, y_m, z_m, phi_rad,
/// theta_rad, psi_rad (as stored, unwrapped), u_mps … r_radps (relative to the water).
template <class Out, class State>
void assign_six_dof_fields(Out& out, const State& s) {
  // In SixDofIndex order.
  constexpr std::array<double Out::*, k6StateSize> fields{
      &Out::x_m,   &Out::y_m,   &Out::z_m,   &Out::phi_rad, &Out::theta_rad, &Out::psi_rad,
      &Out::u_mps, &Out::v_mps, &Out::w_mps, &Out::p_radps, &Out::q_radps,   &Out::r_radps};
  for (int i = 0; i < k6StateSize; ++i) out.*fields[i] = s[i];
}

/// Fin angles acting on the body [rad] (positive as in the header comment).
struct FinAngles {
  double rudder_rad = 0;
  double stern_rad = 0;
};

/// Forces and moments on the body [N, N·m], {B}: τ = [X Y Z K M N].
using BodyWrench = std::array<double, 6>;

/// The 6-DOF rigid-body model: the mass matrix factorised once at construction, then the
/// derivative of the 12 rigid-body states for given fin angles.
class SixDofRigidBody {
 public:
  /// Throws InvalidParameterError for a vehicle that fails validate().
  explicit SixDofRigidBody(SixDofVehicle vehicle);

  const SixDofVehicle& vehicle() const { return vehicle_; }
  /// The constant mass matrix M = M_RB + M_A, row-major (roll row and column included even when
  /// roll is locked).
  const std::array<double, 36>& mass_matrix() const { return mass_matrix_; }

  /// Every force and moment but the inertial ones (everything on the right of M ν̇ = τ):
  /// Coriolis and centripetal, damping, lift, restoring, fins, thrust.
  BodyWrench wrench(const SixDofState& state, const FinAngles& fins) const;
  /// The same with the thrust given (it replaces propulsion.thrust_N; for a propeller whose
  /// thrust the autopilot commands).
  BodyWrench wrench(const SixDofState& state, const FinAngles& fins, double thrust_N) const;
  /// η̇ and ν̇ at `state`; current_I is the water's velocity in {I} (constant in space).
  /// With roll locked, ṗ = φ̇ = 0 and the roll row is not solved.
  SixDofState derivative(const SixDofState& state, const FinAngles& fins,
                         const Vector3& current_I) const;
  /// The same with the thrust given (replacing propulsion.thrust_N).
  SixDofState derivative(const SixDofState& state, const FinAngles& fins, const Vector3& current_I,
                         double thrust_N) const;

  /// Kinetic energy ½ νᵀ M ν of the relative motion [J].
  double kinetic_energy(const SixDofState& state) const;
  /// Over-ground body velocity ν_r + R(φ, θ, ψ)ᵀ v_c.
  Vector3 absolute_body_velocity(const SixDofState& state, const Vector3& current_I) const;

 private:
  SixDofVehicle vehicle_;
  std::array<double, 36> mass_matrix_{};
  std::array<double, 36> inverse_mass_matrix_{};  ///< of the full or the roll-locked system
};

/// The Sprite 200 5-DOF plant of the BISMC paper as a 6-DOF vehicle with roll locked: origin
/// at the CG, the CB z_B above it (below it for the paper's literal restoring sign), diagonal
/// added mass, the fins' moments ½ρAC_L x V² δ (lift_speed = water_speed, no fin forces), W = B
/// unless the vehicle adds its net buoyancy, no constant thrust (the propeller is an input).
/// Its derivative equals the 5-DOF plant's to round-off (a test on the paper's cases).
SixDofVehicle roll_locked_sprite200(const Vehicle& vehicle);

/// Throws SimulationError for a non-finite state or |θ| ≥ 85° (the Euler kinematics' limit).
void check_six_dof_state(const SixDofState& state, double t_s);

/// Body-to-NED rotation R(φ, θ, ψ) = R_z(ψ) R_y(θ) R_x(φ) applied to v_B.
Vector3 body_to_ned(double phi_rad, double theta_rad, double psi_rad, const Vector3& v_B);
/// Its transpose: NED to body.
Vector3 ned_to_body(double phi_rad, double theta_rad, double psi_rad, const Vector3& v_I);

}  // namespace auvsim

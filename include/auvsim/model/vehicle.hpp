// The constant description of the Sprite 200 vehicle of the paper: rigid body, hydrodynamic
// coefficients (Table 1), fins, servo and thruster. Loaded once (io/vehicle_file.hpp),
// validated, never changed during a run (like MuJoCo's mjModel).
//
// Units: SI throughout (kg, m, s, N, N·m, rad). Coefficient names follow Prestero (2001): the
// quadratic terms multiply x|x| (except X_qq q², X_rr r²); "dot" names are added masses.
// Each struct declares its fields once, in its parameters() table (core/parameters.hpp).
#pragma once

#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <string>

#include "auvsim/core/parameters.hpp"

namespace auvsim {

/// Hydrodynamic derivatives of the 5-DOF model (paper eq. 7). Body frame {B}: x forward,
/// y starboard, z down, origin at the centre of gravity. Units in the parameters() table.
struct HydroCoefficients {
  // surge
  double X_udot = 0, X_uu = 0, X_wq = 0, X_qq = 0, X_vr = 0, X_rr = 0;
  // sway
  double Y_vdot = 0, Y_vv = 0, Y_rr = 0, Y_uv = 0, Y_ur = 0;
  // heave
  double Z_wdot = 0, Z_ww = 0, Z_qq = 0, Z_uw = 0, Z_uq = 0;
  // pitch
  double M_qdot = 0, M_qq = 0, M_ww = 0, M_uw = 0, M_uq = 0;
  // yaw
  double N_rdot = 0, N_rr = 0, N_vv = 0, N_uv = 0, N_ur = 0;

  static std::span<const Parameter<HydroCoefficients>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

/// One fin pair (paper eq. 2): moment = ½ ρ A V² C_L x δ.
/// Sign convention: a positive fin angle gives a positive body moment (starboard yaw for the
/// rudder, nose-up pitch for the elevator), as in the paper's eq. (2).
struct FinParams {
  double area_m2 = 0;             ///< A, planform area of the pair
  double lift_slope_per_rad = 0;  ///< C_L, lift coefficient slope
  double arm_m = 0;               ///< x, distance from the fin to the centre of gravity
  /// ½ ρ A C_L x: the moment per radian per (m/s)² [N·m/(rad·(m/s)²)].
  double moment_coefficient(double rho) const {
    return 0.5 * rho * area_m2 * lift_slope_per_rad * arm_m;
  }

  static std::span<const Parameter<FinParams>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

/// First-order fin servo with saturation (paper eq. 3): δ̇ = (K δ_d − δ)/T, |δ| ≤ δ_max.
struct ServoParams {
  double gain = 1;                ///< K_rud, dimensionless
  double time_constant_s = 0.1;   ///< T_rud
  double max_angle_rad = 0.5236;  ///< δ_max of both fins (written max_angle_deg)
  /// A fin's own limit [rad] (written rudder_max_angle_deg, elevator_max_angle_deg); NaN, the
  /// default, takes max_angle.
  double rudder_max_angle_rad = std::numeric_limits<double>::quiet_NaN();
  double elevator_max_angle_rad = std::numeric_limits<double>::quiet_NaN();
  /// |δ̇| ≤ this [rad/s] (written rate_limit_degps); 0, the default, is no limit: the paper's
  /// first-order servo (eq. 3).
  double rate_limit_rad_per_s = 0;

  double rudder_limit_rad() const {
    return std::isnan(rudder_max_angle_rad) ? max_angle_rad : rudder_max_angle_rad;
  }
  double elevator_limit_rad() const {
    return std::isnan(elevator_max_angle_rad) ? max_angle_rad : elevator_max_angle_rad;
  }
  /// Holds the fin states within their limits: |δr| ≤ rudder_limit, |δs| ≤ elevator_limit
  /// (what every plant's projection after a step does with its servo states).
  void clamp_to_limits(double& rudder_rad, double& elevator_rad) const;

  static std::span<const Parameter<ServoParams>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

/// One diagonal entry of a mass matrix: a rigid-body mass or inertia less its added mass
/// (m − X_udot, I_zz − N_rdot). Added masses are negative by convention, so only a sign error
/// or a coefficient too large for the body makes it ≤ 0.
struct EffectiveInertia {
  double body;            ///< m [kg] or I [kg·m²]
  double added;           ///< X_udot [kg] or N_rdot [kg·m²]
  const char* body_key;   ///< "body.mass_kg"
  const char* added_key;  ///< "hydro.X_udot"
  const char* symbol;     ///< "m − X_udot"
  const char* unit;       ///< "kg"
};

/// The first entry whose body − added is not > 0, as an error on its added-mass key that
/// gives the value and what would be valid.
std::optional<ParameterError> check_effective_inertias(
    std::initializer_list<EffectiveInertia> entries);

/// The diagonal of a vehicle's mass matrix, each entry > 0: m − X_udot, m − Y_vdot,
/// m − Z_wdot, Ixx − K_pdot (where the model has roll), Iyy − M_qdot, Izz − N_rdot. `body` and
/// `hydro` are a vehicle's [body] and [hydro] tables; the keys are as in its file.
template <class Body, class Hydro>
std::optional<ParameterError> check_mass_matrix_diagonal(const Body& body, const Hydro& hydro) {
  if (auto e = check_effective_inertias(
          {{body.mass_kg, hydro.X_udot, "body.mass_kg", "hydro.X_udot", "m − X_udot", "kg"},
           {body.mass_kg, hydro.Y_vdot, "body.mass_kg", "hydro.Y_vdot", "m − Y_vdot", "kg"},
           {body.mass_kg, hydro.Z_wdot, "body.mass_kg", "hydro.Z_wdot", "m − Z_wdot", "kg"}})) {
    return e;
  }
  if constexpr (requires { hydro.K_pdot; }) {
    if (auto e = check_effective_inertias({{body.Ixx_kg_m2, hydro.K_pdot, "body.Ixx_kg_m2",
                                            "hydro.K_pdot", "Ixx − K_pdot", "kg·m²"}})) {
      return e;
    }
  }
  return check_effective_inertias(
      {{body.Iyy_kg_m2, hydro.M_qdot, "body.Iyy_kg_m2", "hydro.M_qdot", "Iyy − M_qdot", "kg·m²"},
       {body.Izz_kg_m2, hydro.N_rdot, "body.Izz_kg_m2", "hydro.N_rdot", "Izz − N_rdot", "kg·m²"}});
}

/// Propeller: τ_x = c_T n|n| with n in rpm.
struct ThrusterParams {
  /// |n| ≤ max_rpm; the default when a vehicle file does not say [rpm].
  static constexpr double kDefaultMaxRpm = 3000;
  double thrust_coefficient_N_per_rpm2 = 0;  ///< c_T
  double max_rpm = kDefaultMaxRpm;

  static std::span<const Parameter<ThrusterParams>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

/// Sign of the pitch restoring moment g_θ (docs/model.md, ambiguity A1).
enum class PitchRestoringSign {
  physical,       ///< g_θ = −Z_B·B·sin θ: rights the vehicle (default)
  paper_literal,  ///< g_θ = +Z_B·B·sin θ, as printed
};

/// The modelling choices a vehicle file makes under [model] (docs/model.md, A1 and A2).
struct ModelOptions {
  PitchRestoringSign pitch_restoring_sign = PitchRestoringSign::physical;
  /// Add the net weight (W − B) along the body axes: cos θ to heave, −sin θ to surge (A2).
  bool include_net_buoyancy = false;
};

/// The rigid body and the water it moves in ([body] in a vehicle file).
struct RigidBody {
  double water_density_kg_m3 = 1000;
  double mass_kg = 0;
  double length_m = 0;
  double weight_N = 0;    ///< W
  double buoyancy_N = 0;  ///< B
  double Ixx_kg_m2 = 0;
  double Iyy_kg_m2 = 0;
  double Izz_kg_m2 = 0;
  double z_B_m = 0;  ///< distance of the centre of buoyancy above the centre of gravity

  static std::span<const Parameter<RigidBody>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

struct Vehicle {
  std::string name;
  std::string source_file;  ///< where it was loaded from, for messages ("" when built in code)

  RigidBody body;
  HydroCoefficients hydro;
  FinParams rudder;    ///< vertical fins, yaw moment τ_r
  FinParams elevator;  ///< horizontal fins, pitch moment τ_q
  ServoParams servo;
  ThrusterParams thruster;
  ModelOptions model;

  // Derived inertias used by the dynamics and by model-based controllers.
  double surge_mass() const { return body.mass_kg - hydro.X_udot; }
  double sway_mass() const { return body.mass_kg - hydro.Y_vdot; }
  double heave_mass() const { return body.mass_kg - hydro.Z_wdot; }
  double pitch_inertia() const { return body.Iyy_kg_m2 - hydro.M_qdot; }  ///< I_q
  double yaw_inertia() const { return body.Izz_kg_m2 - hydro.N_rdot; }    ///< I_r

  /// Physical sense: every table in range, positive effective masses and inertias (keys as
  /// in the vehicle file: "body.mass_kg", "hydro.X_udot", "fins.rudder.area_m2", ...).
  std::optional<ParameterError> validate() const;
};

/// Propeller speed that balances surge drag at the given forward speed in straight motion:
/// c_T n² = −X_uu u². Used to document and test the thrust calibration [rpm].
double rpm_for_steady_speed(const Vehicle& vehicle, double speed_mps);

}  // namespace auvsim

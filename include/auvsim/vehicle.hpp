// The constant description of a vehicle: rigid body, hydrodynamic coefficients (Table 1 of the
// paper), fins, servo and thruster. Loaded once from a TOML file, validated, never changed
// during a run (like MuJoCo's mjModel).
//
// Units: SI throughout (kg, m, s, N, N·m, rad). Coefficient names follow Prestero (2001): the
// quadratic terms multiply x|x| (except X_qq q², X_rr r²); "dot" names are added masses.
#pragma once

#include <string>

namespace auvsim {

/// Hydrodynamic derivatives of the 5-DOF model (paper eq. 7). Body frame {B}: x forward,
/// y starboard, z down, origin at the centre of gravity.
struct HydroCoefficients {
  // surge
  double X_udot = 0;  ///< kg
  double X_uu = 0;    ///< kg/m
  double X_wq = 0;    ///< kg/rad
  double X_qq = 0;    ///< kg·m/rad²
  double X_vr = 0;    ///< kg/rad
  double X_rr = 0;    ///< kg·m/rad²
  // sway
  double Y_vdot = 0;  ///< kg
  double Y_vv = 0;    ///< kg/m
  double Y_rr = 0;    ///< kg·m/rad²
  double Y_uv = 0;    ///< kg/m
  double Y_ur = 0;    ///< kg/rad
  // heave
  double Z_wdot = 0;  ///< kg
  double Z_ww = 0;    ///< kg/m
  double Z_qq = 0;    ///< kg·m/rad²
  double Z_uw = 0;    ///< kg/m
  double Z_uq = 0;    ///< kg/rad
  // pitch
  double M_qdot = 0;  ///< kg·m²/rad
  double M_qq = 0;    ///< kg·m²/rad²
  double M_ww = 0;    ///< kg
  double M_uw = 0;    ///< kg
  double M_uq = 0;    ///< kg·m/rad
  // yaw
  double N_rdot = 0;  ///< kg·m²/rad
  double N_rr = 0;    ///< kg·m²/rad²
  double N_vv = 0;    ///< kg
  double N_uv = 0;    ///< kg
  double N_ur = 0;    ///< kg·m/rad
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
};

/// First-order fin servo with saturation (paper eq. 3): δ̇ = (K δ_d − δ)/T, |δ| ≤ δ_max.
struct ServoParams {
  double gain = 1;                ///< K_rud, dimensionless
  double time_constant_s = 0.1;   ///< T_rud
  double max_angle_rad = 0.5236;  ///< δ_max
};

/// Propeller: τ_x = c_T n|n| with n in rpm.
struct ThrusterParams {
  double thrust_coefficient_N_per_rpm2 = 0;  ///< c_T
  double max_rpm = 3000;                     ///< |n| ≤ max_rpm
};

/// Sign of the pitch restoring moment g_θ (paper-notes §2, ambiguity 1).
enum class PitchRestoringSign {
  physical,       ///< g_θ = −Z_B·B·sin θ: rights the vehicle (default)
  paper_literal,  ///< g_θ = +Z_B·B·sin θ, as printed
};

struct Vehicle {
  std::string name;
  std::string source_file;  ///< where it was loaded from, for messages

  double water_density_kg_m3 = 1000;
  double mass_kg = 0;
  double length_m = 0;
  double weight_N = 0;    ///< W
  double buoyancy_N = 0;  ///< B
  double Ixx_kg_m2 = 0;
  double Iyy_kg_m2 = 0;
  double Izz_kg_m2 = 0;
  double z_B_m = 0;  ///< distance of the centre of buoyancy above the centre of gravity

  HydroCoefficients hydro;
  FinParams rudder;    ///< vertical fins, yaw moment τ_r
  FinParams elevator;  ///< horizontal fins, pitch moment τ_q
  ServoParams servo;
  ThrusterParams thruster;

  PitchRestoringSign pitch_restoring_sign = PitchRestoringSign::physical;
  /// Add the net weight (W − B) along the body axes: cos θ to heave, −sin θ to surge (ambiguity 2).
  bool include_net_buoyancy = false;

  // Derived inertias used by the dynamics and by model-based controllers.
  double surge_mass() const { return mass_kg - hydro.X_udot; }
  double sway_mass() const { return mass_kg - hydro.Y_vdot; }
  double heave_mass() const { return mass_kg - hydro.Z_wdot; }
  double pitch_inertia() const { return Iyy_kg_m2 - hydro.M_qdot; }  ///< I_q
  double yaw_inertia() const { return Izz_kg_m2 - hydro.N_rdot; }    ///< I_r
};

/// Checks a vehicle for physical sense (positive mass and inertias, positive effective
/// inertias, finite numbers, servo and thruster limits). Throws InputError naming the key.
void validate_vehicle(const Vehicle& vehicle);

/// Reads and validates a vehicle TOML file (see data/vehicles/sprite200.toml for the format).
/// Throws InputError with file, line and key on any problem.
Vehicle load_vehicle(const std::string& path);

/// Propeller speed that balances surge drag at the given forward speed in straight motion:
/// c_T n² = −X_uu u². Used to document and test the thrust calibration.
double rpm_for_steady_speed(const Vehicle& vehicle, double speed_mps);

}  // namespace auvsim

// Fin lift (paper eq. 2) and its inverse, the fin servo (eq. 3) and the thruster.
#pragma once

#include "auvsim/model/vehicle.hpp"

namespace auvsim {

/// Fin moment τ = ½ ρ A V² C_L x δ [N·m] for fin angle δ [rad] at speed V through the water.
double fin_moment(const FinParams& fin, double rho, double speed_mps, double angle_rad);

/// Inverse of fin_moment: the fin angle [rad] that gives the demanded moment at speed V,
/// with |V| floored at kSpeedFloor_mps (core/numeric.hpp). Not saturated.
double fin_angle_for_moment(const FinParams& fin, double rho, double speed_mps, double moment_Nm);

/// Saturates a commanded fin angle so that the servo's steady state K·δ_d stays in ±δ_max.
double saturate_fin_command(const ServoParams& servo, double command_rad);

/// Servo rate δ̇ = (K δ_d − δ)/T [rad/s]; held at zero where δ is at a limit and the command
/// pushes it further out.
double servo_rate(const ServoParams& servo, double command_rad, double angle_rad);

/// Thrust τ_x = c_T n|n| [N] at propeller speed n [rpm], n clamped to ±max_rpm.
double thrust_N(const ThrusterParams& thruster, double rpm);

}  // namespace auvsim

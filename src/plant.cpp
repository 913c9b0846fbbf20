#include "auvsim/plant.hpp"

#include <cmath>

#include "auvsim/actuators.hpp"

namespace auvsim {

Vector3 inertial_to_body(double theta_rad, double psi_rad, const Vector3& v_I) {
  const double ct = std::cos(theta_rad), st = std::sin(theta_rad);
  const double cp = std::cos(psi_rad), sp = std::sin(psi_rad);
  return {v_I.x * cp * ct + v_I.y * sp * ct - v_I.z * st,  //
          -v_I.x * sp + v_I.y * cp,                        //
          v_I.x * cp * st + v_I.y * sp * st + v_I.z * ct};
}

Vector3 body_to_inertial(double theta_rad, double psi_rad, const Vector3& v_B) {
  const double ct = std::cos(theta_rad), st = std::sin(theta_rad);
  const double cp = std::cos(psi_rad), sp = std::sin(psi_rad);
  return {v_B.x * cp * ct - v_B.y * sp + v_B.z * cp * st,  //
          v_B.x * sp * ct + v_B.y * cp + v_B.z * sp * st,  //
          -v_B.x * st + v_B.z * ct};
}

Vector3 absolute_body_velocity(const PlantState& s, const Vector3& current_I) {
  const Vector3 c_B = inertial_to_body(s[kTheta], s[kPsi], current_I);
  return {s[kUr] + c_B.x, s[kVr] + c_B.y, s[kWr] + c_B.z};
}

double speed_through_water(const PlantState& s) {
  return std::sqrt(s[kUr] * s[kUr] + s[kVr] * s[kVr] + s[kWr] * s[kWr]);
}

double pitch_restoring_coefficient(const Vehicle& vehicle) {
  const double magnitude = vehicle.z_B_m * vehicle.buoyancy_N;
  return vehicle.pitch_restoring_sign == PitchRestoringSign::physical ? -magnitude : magnitude;
}

double pitch_restoring_moment(const Vehicle& vehicle, double theta_rad) {
  return pitch_restoring_coefficient(vehicle) * std::sin(theta_rad);
}

PlantState plant_derivative(const Vehicle& vehicle, const PlantState& s, const PlantInput& input,
                            const Vector3& current_I) {
  const HydroCoefficients& h = vehicle.hydro;
  const double m = vehicle.mass_kg;
  const double theta = s[kTheta], psi = s[kPsi];
  const double u = s[kUr], v = s[kVr], w = s[kWr], q = s[kQ], r = s[kR];
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);

  PlantState d{};
  // Kinematics (eq. 6): inertial velocity = R ν_r + current.
  d[kX] = u * cp * ct - v * sp + w * cp * st + current_I.x;
  d[kY] = u * sp * ct + v * cp + w * sp * st + current_I.y;
  d[kZ] = -u * st + w * ct + current_I.z;
  d[kTheta] = q;
  d[kPsi] = r / ct;

  // Fin moments (eq. 2) at the speed through the water.
  const double speed = std::sqrt(u * u + v * v + w * w);
  const double rho = vehicle.water_density_kg_m3;
  const double tau_r = fin_moment(vehicle.rudder, rho, speed, s[kRudder]);
  const double tau_q = fin_moment(vehicle.elevator, rho, speed, s[kElevator]);

  // Optional net buoyancy (W − B) along the body axes (ambiguity 2, off by default).
  const double net_weight =
      vehicle.include_net_buoyancy ? vehicle.weight_N - vehicle.buoyancy_N : 0.0;

  // Dynamics (eq. 7) in the relative velocity.
  const double surge = h.X_uu * u * std::abs(u) + h.X_wq * w * q + h.X_vr * v * r + h.X_qq * q * q +
                       h.X_rr * r * r + m * (v * r - w * q) + input.thrust_N - net_weight * st;
  const double sway = h.Y_rr * r * std::abs(r) + h.Y_vv * v * std::abs(v) + h.Y_uv * u * v +
                      h.Y_ur * u * r - m * u * r;
  const double heave = h.Z_uq * u * q + h.Z_ww * w * std::abs(w) + h.Z_qq * q * std::abs(q) +
                       h.Z_uw * u * w + m * u * q + net_weight * ct;
  const double yaw =
      h.N_vv * v * std::abs(v) + h.N_uv * u * v + h.N_ur * u * r + h.N_rr * r * std::abs(r) + tau_r;
  const double pitch = h.M_uw * u * w + h.M_qq * q * std::abs(q) + h.M_ww * w * std::abs(w) +
                       h.M_uq * u * q + pitch_restoring_moment(vehicle, theta) + tau_q;

  d[kUr] = surge / vehicle.surge_mass();
  d[kVr] = sway / vehicle.sway_mass();
  d[kWr] = heave / vehicle.heave_mass();
  d[kQ] = pitch / vehicle.pitch_inertia();
  d[kR] = yaw / vehicle.yaw_inertia();

  // Fin servos (eq. 3).
  d[kRudder] = servo_rate(vehicle.servo, input.rudder_command_rad, s[kRudder]);
  d[kElevator] = servo_rate(vehicle.servo, input.elevator_command_rad, s[kElevator]);
  return d;
}

}  // namespace auvsim

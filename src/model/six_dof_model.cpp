#include "auvsim/model/six_dof_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "auvsim/actuators/fins.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"

namespace auvsim {

AutopilotFinSigns autopilot_fin_signs(const SixDofVehicle& vehicle) {
  return {vehicle.fins.N_uudr < 0 ? -1.0 : 1.0, vehicle.fins.M_uuds < 0 ? -1.0 : 1.0};
}

SixDofModel::SixDofModel(SixDofVehicle vehicle, Vehicle autopilot_view)
    : body_(std::move(vehicle)), view_(std::move(autopilot_view)) {
  throw_if_invalid(view_.validate());
  fin_signs_ = autopilot_fin_signs(body_.vehicle());
}

std::span<const StateVariable> SixDofModel::state_layout() {
  static constexpr std::array<StateVariable, kSixDofModelStateSize> layout{{
      {"x", "m", "north, {I}"},
      {"y", "m", "east, {I}"},
      {"z", "m", "down, {I}"},
      {"phi", "rad", "roll"},
      {"theta", "rad", "pitch"},
      {"psi", "rad", "yaw (continuous, not wrapped)"},
      {"u_r", "m/s", "surge relative to the water, {B}"},
      {"v_r", "m/s", "sway relative to the water, {B}"},
      {"w_r", "m/s", "heave relative to the water, {B}"},
      {"p", "rad/s", "roll rate"},
      {"q", "rad/s", "pitch rate"},
      {"r", "rad/s", "yaw rate"},
      {"rudder", "rad", "rudder angle δr (autopilot convention)"},
      {"stern", "rad", "stern-plane angle δs (autopilot convention)"},
  }};
  return layout;
}

SixDofModel::State SixDofModel::initial_state(const InitialCondition& initial) const {
  State s{};
  s[k6U] = initial.u_r_mps;
  s[k6Z] = initial.z_m;
  s[k6Psi] = initial.psi_rad;
  s[k6Theta] = initial.theta_rad;
  return s;
}

SixDofModel::Input SixDofModel::input(const ActuatorCommand& command) const {
  return {command.rudder_rad, command.elevator_rad,
          thrust_N(view_.thruster, command.propeller_rpm)};
}

SixDofModel::State SixDofModel::derivative(const State& s, const Input& input,
                                           const Vector3& current_I) const {
  SixDofState rigid;
  std::copy_n(s.begin(), k6StateSize, rigid.begin());
  const FinAngles fins{fin_signs_.rudder * s[kSixDofRudder], fin_signs_.stern * s[kSixDofStern]};
  const SixDofState d_rigid = body_.derivative(rigid, fins, current_I, input.thrust_N);
  State d;
  std::copy(d_rigid.begin(), d_rigid.end(), d.begin());
  d[kSixDofRudder] = servo_rate(view_.servo, view_.servo.rudder_limit_rad(),
                                input.rudder_command_rad, s[kSixDofRudder]);
  d[kSixDofStern] = servo_rate(view_.servo, view_.servo.elevator_limit_rad(),
                               input.elevator_command_rad, s[kSixDofStern]);
  return d;
}

void SixDofModel::project(State& s) const {
  view_.servo.clamp_to_limits(s[kSixDofRudder], s[kSixDofStern]);
}

void SixDofModel::check(const State& s, double t_s) const {
  SixDofState rigid;
  std::copy_n(s.begin(), k6StateSize, rigid.begin());
  check_six_dof_state(rigid, t_s);
  for (int i = k6StateSize; i < kSixDofModelStateSize; ++i) {
    if (!std::isfinite(s[i])) {
      throw SimulationError(t_s, std::string(state_layout()[i].name), "became non-finite");
    }
  }
  if (std::sqrt(s[k6U] * s[k6U] + s[k6V] * s[k6V] + s[k6W] * s[k6W]) > kMaxSpeedThroughWater_mps) {
    throw SimulationError(
        t_s, "u_r,v_r,w_r",
        "speed through the water exceeded " + number_text(kMaxSpeedThroughWater_mps) + " m/s");
  }
  if (std::abs(s[k6Z]) > kMaxDepthMagnitude_m) {
    throw SimulationError(t_s, "z", "left ±" + number_text(kMaxDepthMagnitude_m) + " m");
  }
}

Measurement SixDofModel::measure(const State& s, const Vector3& current_I, double t_s) const {
  const Vector3 c_B = ned_to_body(s[k6Phi], s[k6Theta], s[k6Psi], current_I);
  Measurement m;
  m.time_s = t_s;
  assign_six_dof_fields(m, s);
  m.psi_rad = wrap_angle(m.psi_rad);
  m.u_mps += c_B.x;  // over ground: relative to the water plus the current
  m.v_mps += c_B.y;
  m.w_mps += c_B.z;
  return m;
}

VehicleLog SixDofModel::log(const State& s, const Measurement& truth) const {
  return vehicle_log_from(truth, s[k6Psi], {s[k6U], s[k6V], s[k6W]}, s[kSixDofRudder],
                          s[kSixDofStern]);
}

Vehicle autopilot_view(const SixDofVehicle& v, double propeller_rpm) {
  if (!(propeller_rpm > 0) || !std::isfinite(propeller_rpm)) {
    throw InvalidParameterError({"propulsion.rpm",
                                 "must be a finite number > 0 for a 6-DOF "
                                 "vehicle's thrust, got " +
                                     number_text(propeller_rpm)});
  }
  Vehicle view;
  view.name = v.name + " (5-DOF view for the autopilot)";
  view.source_file = v.source_file;
  view.body.water_density_kg_m3 = 1000;
  view.body.mass_kg = v.body.mass_kg;
  view.body.length_m = v.body.length_m;
  view.body.weight_N = v.body.weight_N;
  view.body.buoyancy_N = v.body.buoyancy_N;
  view.body.Ixx_kg_m2 = v.body.Ixx_kg_m2;
  view.body.Iyy_kg_m2 = v.body.Iyy_kg_m2;
  view.body.Izz_kg_m2 = v.body.Izz_kg_m2;
  view.body.z_B_m = v.body.z_g_m - v.body.z_b_m;
  if (!(view.body.z_B_m >= 0)) {
    throw InvalidParameterError(
        {"body.z_g_m", "the autopilot's 5-DOF view needs the CG at or below the CB (z_g ≥ z_b)"});
  }
  const SixDofHydro& h = v.hydro;
  HydroCoefficients& x = view.hydro;
  x.X_udot = h.X_udot, x.X_uu = h.X_uu, x.X_wq = h.X_wq, x.X_qq = h.X_qq, x.X_vr = h.X_vr;
  x.X_rr = h.X_rr;
  x.Y_vdot = h.Y_vdot, x.Y_vv = h.Y_vv, x.Y_rr = h.Y_rr, x.Y_uv = h.Y_uv, x.Y_ur = h.Y_ur;
  x.Z_wdot = h.Z_wdot, x.Z_ww = h.Z_ww, x.Z_qq = h.Z_qq, x.Z_uw = h.Z_uw, x.Z_uq = h.Z_uq;
  x.M_qdot = h.M_qdot, x.M_qq = h.M_qq, x.M_ww = h.M_ww, x.M_uw = h.M_uw, x.M_uq = h.M_uq;
  x.N_rdot = h.N_rdot, x.N_rr = h.N_rr, x.N_vv = h.N_vv, x.N_uv = h.N_uv, x.N_ur = h.N_ur;
  const auto fin = [&](double coefficient) {
    FinParams f;
    f.lift_slope_per_rad = 1;
    f.arm_m = 1;
    f.area_m2 = 2 * std::abs(coefficient) / view.body.water_density_kg_m3;
    return f;
  };
  view.rudder = fin(v.fins.N_uudr);
  view.elevator = fin(v.fins.M_uuds);
  view.servo = v.servo;
  view.thruster.thrust_coefficient_N_per_rpm2 =
      v.propulsion.thrust_N / (propeller_rpm * propeller_rpm);
  view.thruster.max_rpm = std::max(ThrusterParams::kDefaultMaxRpm, 2 * propeller_rpm);
  view.model.include_net_buoyancy = v.body.weight_N != v.body.buoyancy_N;
  throw_if_invalid(view.validate());
  return view;
}

}  // namespace auvsim

#include "auvsim/model/sprite200.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "auvsim/actuators/fins.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"

namespace auvsim {

Vector3 absolute_body_velocity(const PlantState& s, const Vector3& current_I) {
  const Vector3 c_B = inertial_to_body(s[kTheta], s[kPsi], current_I);
  return {s[kUr] + c_B.x, s[kVr] + c_B.y, s[kWr] + c_B.z};
}

double speed_through_water(const PlantState& s) {
  return Sprite200Bounds::speed_through_water(s[kUr], s[kVr], s[kWr]);
}

double pitch_restoring_coefficient(const Vehicle& vehicle) {
  const double magnitude = vehicle.body.z_B_m * vehicle.body.buoyancy_N;
  return vehicle.model.pitch_restoring_sign == PitchRestoringSign::physical ? -magnitude
                                                                            : magnitude;
}

double pitch_restoring_moment(const Vehicle& vehicle, double theta_rad) {
  return pitch_restoring_moment(vehicle, sin_cos(theta_rad));
}

double pitch_restoring_moment(const Vehicle& vehicle, const SinCos& theta) {
  return pitch_restoring_coefficient(vehicle) * theta.sin;
}

AttitudeTrig attitude_trig(const PlantState& s) {
  return {s[kTheta], s[kPsi], sin_cos(s[kTheta]), sin_cos(s[kPsi])};
}

AttitudeTrig attitude_trig_near(const PlantState& s, const AttitudeTrig& base) {
  return {s[kTheta], s[kPsi], sin_cos_near(s[kTheta], base.theta_rad, base.theta),
          sin_cos_near(s[kPsi], base.psi_rad, base.psi)};
}

PlantState plant_derivative(const Vehicle& vehicle, const PlantState& s, const PlantInput& input,
                            const Vector3& current_I) {
  return plant_derivative(vehicle, s, input, current_I, attitude_trig(s));
}

Sprite200Constants::Sprite200Constants(const Vehicle& vehicle)
    : hydro(vehicle.hydro),
      mass_kg(vehicle.body.mass_kg),
      net_weight_N(vehicle.model.include_net_buoyancy
                       ? vehicle.body.weight_N - vehicle.body.buoyancy_N
                       : 0.0),
      pitch_restoring_N_m(pitch_restoring_coefficient(vehicle)),
      rudder_moment(vehicle.rudder.moment_coefficient(vehicle.body.water_density_kg_m3)),
      elevator_moment(vehicle.elevator.moment_coefficient(vehicle.body.water_density_kg_m3)),
      surge_mass_kg(vehicle.surge_mass()),
      sway_mass_kg(vehicle.sway_mass()),
      heave_mass_kg(vehicle.heave_mass()),
      pitch_inertia_kg_m2(vehicle.pitch_inertia()),
      yaw_inertia_kg_m2(vehicle.yaw_inertia()),
      servo(vehicle.servo),
      rudder_limit_rad(vehicle.servo.rudder_limit_rad()),
      elevator_limit_rad(vehicle.servo.elevator_limit_rad()) {}

PlantState plant_derivative(const Vehicle& vehicle, const PlantState& s, const PlantInput& input,
                            const Vector3& current_I, const AttitudeTrig& trig) {
  return plant_derivative(Sprite200Constants(vehicle), s, input, current_I, trig);
}

std::span<const StateVariable> Sprite200Model::state_layout() {
  static constexpr std::array<StateVariable, kStateSize> layout{{
      {"x", "m", "north, {I}"},
      {"y", "m", "east, {I}"},
      {"z", "m", "down, {I}"},
      {"theta", "rad", "pitch"},
      {"psi", "rad", "yaw (continuous, not wrapped)"},
      {"u_r", "m/s", "surge relative to the water, {B}"},
      {"v_r", "m/s", "sway relative to the water, {B}"},
      {"w_r", "m/s", "heave relative to the water, {B}"},
      {"q", "rad/s", "pitch rate"},
      {"r", "rad/s", "yaw rate"},
      {"rudder", "rad", "vertical fin angle δ_r"},
      {"elevator", "rad", "horizontal fin angle δ_q"},
  }};
  return layout;
}

PlantState Sprite200Model::initial_state(const InitialCondition& initial) const {
  PlantState s{};
  s[kUr] = initial.u_r_mps;
  s[kZ] = initial.z_m;
  s[kPsi] = initial.psi_rad;
  s[kTheta] = initial.theta_rad;
  return s;
}

PlantInput Sprite200Model::input(const ActuatorCommand& command) const {
  return {command.rudder_rad, command.elevator_rad,
          thrust_N(vehicle_.thruster, command.propeller_rpm)};
}

void Sprite200Model::project(PlantState& s) const {
  vehicle_.servo.clamp_to_limits(s[kRudder], s[kElevator]);
}

void Sprite200Model::check(const PlantState& s, double t) const {
  if (!Sprite200Bounds::broken(s)) return;
  for (int i = 0; i < kStateSize; ++i) {
    if (!std::isfinite(s[i])) {
      throw SimulationError(t, std::string(state_layout()[i].name), "became non-finite");
    }
  }
  if (Sprite200Bounds::pitch_beyond(s[kTheta])) {
    throw SimulationError(t, "theta",
                          "pitch reached " + number_text(rad_to_deg(s[kTheta])) +
                              "°; the 5-DOF kinematics are singular at ±90°");
  }
  if (Sprite200Bounds::speed_beyond(speed_through_water(s))) {
    throw SimulationError(
        t, "u_r,v_r,w_r",
        "speed through the water exceeded " + number_text(kMaxSpeedThroughWater_mps) + " m/s");
  }
  if (Sprite200Bounds::depth_beyond(s[kZ])) {
    throw SimulationError(t, "z", "left ±" + number_text(kMaxDepthMagnitude_m) + " m");
  }
}

Measurement Sprite200Model::measure(const PlantState& s, const Vector3& current_I,
                                    double t_s) const {
  return measure(s, current_I, t_s, attitude_trig(s));
}

Measurement Sprite200Model::measure(const PlantState& s, const Vector3& current_I, double t_s,
                                    const AttitudeTrig& trig) const {
  return sprite200_measure<double>(s, t_s, current_I.x, current_I.y, current_I.z, trig.theta.sin,
                                   trig.theta.cos, trig.psi.sin, trig.psi.cos);
}

VehicleLog Sprite200Model::log(const PlantState& s, const Measurement& truth) const {
  return vehicle_log_from(truth, s[kPsi], {s[kUr], s[kVr], s[kWr]}, s[kRudder], s[kElevator]);
}

}  // namespace auvsim

#include "auvsim/simulation.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include "auvsim/actuators.hpp"
#include "auvsim/current.hpp"
#include "auvsim/error.hpp"
#include "auvsim/util.hpp"

namespace auvsim {

namespace {

PlantState add_scaled(const PlantState& a, const PlantState& b, double scale) {
  PlantState out;
  for (int i = 0; i < kStateSize; ++i) out[i] = a[i] + scale * b[i];
  return out;
}

const char* state_name(int index) {
  static constexpr const char* names[kStateSize] = {
      "x", "y", "z", "theta", "psi", "u_r", "v_r", "w_r", "q", "r", "rudder", "elevator"};
  return names[index];
}

void check_state(const PlantState& s, double t) {
  for (int i = 0; i < kStateSize; ++i) {
    if (!std::isfinite(s[i])) throw SimulationError(t, state_name(i), "became non-finite");
  }
  if (std::abs(s[kTheta]) >= deg_to_rad(85)) {
    throw SimulationError(t, "theta",
                          "pitch reached " + std::to_string(rad_to_deg(s[kTheta])) +
                              "°; the 5-DOF kinematics are singular at ±90°");
  }
  if (speed_through_water(s) > 20) {
    throw SimulationError(t, "u_r,v_r,w_r", "speed through the water exceeded 20 m/s");
  }
  if (std::abs(s[kZ]) > 1e4) throw SimulationError(t, "z", "left ±10 km");
}

/// First-order reference prefilter with exact discretisation; pass-through when τ = 0.
struct Prefilter {
  double time_constant_s = 0;
  double value = 0;
  bool started = false;
  /// The filter's output at this tick (x_k, ẋ_k, ẍ_k), then x advanced over the tick with the
  /// raw reference held — the same sampling convention as the controllers' filters.
  ReferenceSample apply(const ReferenceSample& raw, double dt) {
    if (time_constant_s <= 0) return raw;
    if (!started) {
      value = raw.value;
      started = true;
    }
    const double rate = (raw.value - value) / time_constant_s;
    const ReferenceSample out{value, rate, (raw.rate - rate) / time_constant_s};
    value += (1.0 - std::exp(-dt / time_constant_s)) * (raw.value - value);
    return out;
  }
};

}  // namespace

PlantState rk4_step(const Vehicle& vehicle, const PlantState& s, const PlantInput& input,
                    const CurrentField& current, double t, double h) {
  const Vector3 c0 = current.velocity_I(t);
  const Vector3 c1 = current.velocity_I(t + 0.5 * h);
  const Vector3 c2 = current.velocity_I(t + h);
  const PlantState k1 = plant_derivative(vehicle, s, input, c0);
  const PlantState k2 = plant_derivative(vehicle, add_scaled(s, k1, 0.5 * h), input, c1);
  const PlantState k3 = plant_derivative(vehicle, add_scaled(s, k2, 0.5 * h), input, c1);
  const PlantState k4 = plant_derivative(vehicle, add_scaled(s, k3, h), input, c2);
  PlantState out;
  for (int i = 0; i < kStateSize; ++i) {
    out[i] = s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  // The servo rate is cut at the limits; RK4 stages can still overshoot by a hair.
  const double limit = vehicle.servo.max_angle_rad;
  out[kRudder] = clamp(out[kRudder], -limit, limit);
  out[kElevator] = clamp(out[kElevator], -limit, limit);
  return out;
}

SimulationResult simulate(const Scenario& scenario) {
  const Vehicle& vehicle = scenario.vehicle;
  const Timing& timing = scenario.timing;
  const CurrentField current(scenario.current, scenario.seed, timing.duration_s);
  std::unique_ptr<HeadingController> heading =
      make_heading_controller(scenario.heading_controller, vehicle);
  std::unique_ptr<DepthController> depth =
      make_depth_controller(scenario.depth_controller, vehicle);
  if (heading) heading->reset();
  if (depth) depth->reset();

  const auto substeps =
      static_cast<int>(std::lround(timing.control_period_s / timing.plant_step_s));
  const double h = timing.control_period_s / substeps;
  const auto ticks =
      static_cast<std::size_t>(std::lround(timing.duration_s / timing.control_period_s));
  const double rho = vehicle.water_density_kg_m3;

  SimulationResult result;
  result.trace.reserve(ticks + 1);
  PlantState state = scenario.initial_state;
  Prefilter heading_prefilter{scenario.heading_prefilter.time_constant_s};
  Prefilter depth_prefilter{scenario.depth_prefilter.time_constant_s};
  PlantInput input;
  input.thrust_N = thrust_N(vehicle.thruster, scenario.propeller_rpm);

  for (std::size_t tick = 0; tick <= ticks; ++tick) {
    // Time from the tick count, not by accumulation, so long runs do not drift.
    const double t = static_cast<double>(tick) * timing.control_period_s;
    const Vector3 current_I = current.velocity_I(t);
    const Vector3 velocity_B = absolute_body_velocity(state, current_I);

    Measurement m;
    m.time_s = t;
    m.x_m = state[kX];
    m.y_m = state[kY];
    m.z_m = state[kZ];
    m.theta_rad = state[kTheta];
    m.psi_rad = wrap_angle(state[kPsi]);
    m.u_mps = velocity_B.x;
    m.v_mps = velocity_B.y;
    m.w_mps = velocity_B.z;
    m.q_radps = state[kQ];
    m.r_radps = state[kR];
    // The autopilot only knows its over-ground speed; it uses it in the inverse fin relation.
    const double measured_speed =
        std::sqrt(m.u_mps * m.u_mps + m.v_mps * m.v_mps + m.w_mps * m.w_mps);

    const ReferenceSample psi_raw = scenario.heading_reference.sample(t);
    const ReferenceSample z_raw = scenario.depth_reference.sample(t);
    const double dt = timing.control_period_s;
    const ReferenceSample psi_ref = heading_prefilter.apply(psi_raw, dt);
    const ReferenceSample z_ref = depth_prefilter.apply(z_raw, dt);

    double rudder_command = scenario.heading_controller.fixed_fin_rad;
    if (heading) {
      const double moment = heading->update(m, psi_ref, dt);
      // The servo settles at K·δ_d, so the command that delivers the moment is δ / K.
      rudder_command =
          fin_angle_for_moment(vehicle.rudder, rho, measured_speed, moment) / vehicle.servo.gain;
    }
    double elevator_command = scenario.depth_controller.fixed_fin_rad;
    double theta_reference = std::numeric_limits<double>::quiet_NaN();
    if (depth) {
      const double moment = depth->update(m, z_ref, dt);
      elevator_command =
          fin_angle_for_moment(vehicle.elevator, rho, measured_speed, moment) / vehicle.servo.gain;
      theta_reference = depth->pitch_reference_rad();
    }
    if (!std::isfinite(rudder_command)) throw SimulationError(t, "rudder command", "non-finite");
    if (!std::isfinite(elevator_command)) {
      throw SimulationError(t, "elevator command", "non-finite");
    }
    input.rudder_command_rad = saturate_fin_command(vehicle.servo, rudder_command);
    input.elevator_command_rad = saturate_fin_command(vehicle.servo, elevator_command);

    TraceSample& sample = result.trace.emplace_back();
    sample.time_s = t;
    sample.state = state;
    sample.body_velocity = velocity_B;
    sample.psi_reference_rad = psi_raw.value;
    sample.z_reference_m = z_raw.value;
    sample.theta_reference_rad = theta_reference;
    sample.rudder_command_rad = input.rudder_command_rad;
    sample.elevator_command_rad = input.elevator_command_rad;
    sample.thrust_N = input.thrust_N;
    sample.current_I = current_I;
    sample.current_speed_mps = current.speed_mps(t);

    if (tick == ticks) break;
    for (int k = 0; k < substeps; ++k) {
      const double t_sub = t + k * h;
      state = rk4_step(vehicle, state, input, current, t_sub, h);
    }
    check_state(state, t + timing.control_period_s);
  }
  result.metrics = compute_metrics(scenario, result.trace);
  return result;
}

}  // namespace auvsim

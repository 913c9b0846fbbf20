#include "auvsim/sim/six_dof_closed_loop.hpp"

#include <algorithm>
#include <cmath>

#include "auvsim/core/numeric.hpp"
#include "auvsim/model/six_dof_model.hpp"
#include "auvsim/sim/simulate.hpp"

namespace auvsim {

ManoeuvreRun run_turning_circle_holding_depth(const SixDofVehicle& vehicle, double rudder_rad,
                                              double duration_s, const DepthControlConfig& depth,
                                              const ManoeuvreSettings& settings) {
  settings.validate();
  if (depth.type != ControllerType::bc && depth.type != ControllerType::smc &&
      depth.type != ControllerType::bismc) {
    throw InvalidParameterError({"depth.controller", "must be bc, smc or bismc, got " +
                                                         std::string(to_string(depth.type))});
  }
  constexpr double kRpm = 1200;  // any: the view's thrust coefficient gives X_T at this rpm
  Scenario scenario;
  scenario.name = "turning circle holding depth";
  scenario.vehicle = autopilot_view(vehicle, kRpm);
  scenario.propeller_rpm = kRpm;
  scenario.timing.plant_step_s = settings.step_s;
  scenario.timing.control_period_s = 0.01;
  scenario.timing.log_period_s = 0.01;
  scenario.timing.duration_s = duration_s;
  scenario.initial.u_r_mps = settings.initial_speed_mps;
  scenario.initial.z_m = settings.initial_depth_m;
  scenario.guidance.depth =
      ReferenceSchedule(ReferenceSchedule::Kind::steps, {0.0}, {settings.initial_depth_m});
  scenario.metrics.heading_end_s = duration_s;
  scenario.metrics.depth_end_s = duration_s;
  // The autopilot's convention is the paper's (a positive angle, a positive moment); the
  // plant's fins may have the opposite sign (SixDofModel maps it).
  const AutopilotFinSigns signs = autopilot_fin_signs(vehicle);
  const double limit = vehicle.servo.max_angle_rad / vehicle.servo.gain;
  scenario.heading.type = ControllerType::fixed;
  scenario.heading.fixed_fin_rad = std::clamp(signs.rudder * rudder_rad, -limit, limit);
  scenario.depth = depth;

  const SimulationResult result = simulate_six_dof(scenario, vehicle);
  ManoeuvreRun run;
  run.trace.reserve(result.trace.size());
  for (const LogRecord& record : result.trace) {
    const VehicleLog& x = record.vehicle;
    ManoeuvreSample s;
    s.t_s = record.time_s;
    s.x_m = x.x_m, s.y_m = x.y_m, s.z_m = x.z_m;
    s.phi_rad = x.phi_rad, s.theta_rad = x.theta_rad, s.psi_rad = x.psi_rad;
    s.u_mps = x.u_mps, s.v_mps = x.v_mps, s.w_mps = x.w_mps;
    s.p_radps = x.p_radps, s.q_radps = x.q_radps, s.r_radps = x.r_radps;
    s.rudder_rad = signs.rudder * x.rudder_rad;
    s.stern_rad = signs.stern * x.elevator_rad;
    const double cphi = std::cos(x.phi_rad), sphi = std::sin(x.phi_rad);
    s.heading_rate_radps = (x.q_radps * sphi + x.r_radps * cphi) / std::cos(x.theta_rad);
    s.pitch_rate_radps = x.q_radps * cphi - x.r_radps * sphi;
    const Vector3 ground =
        body_to_ned(x.phi_rad, x.theta_rad, x.psi_rad, {x.u_mps, x.v_mps, x.w_mps});
    s.horizontal_speed_mps = std::hypot(ground.x, ground.y);
    run.trace.push_back(s);
  }
  return run;
}

}  // namespace auvsim

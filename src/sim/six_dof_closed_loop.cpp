#include "auvsim/sim/six_dof_closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string_view>
#include <vector>

#include "auvsim/actuators/fin_allocation.hpp"
#include "auvsim/actuators/fins.hpp"
#include "auvsim/control/common.hpp"
#include "auvsim/control/controller.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/sincos.hpp"
#include "auvsim/model/six_dof_model.hpp"
#include "auvsim/sim/record.hpp"
#include "auvsim/sim/simulate.hpp"
#include "auvsim/sim/simulator.hpp"
#include "auvsim/sim/trace_recorder.hpp"

namespace auvsim {

namespace {

constexpr double kRpm = 1200;  // any: the view's thrust coefficient gives X_T at this rpm
constexpr double kControlPeriod_s = 0.01;

/// The scenario of a manoeuvre flown through the Simulator: straight at the settings' speed and
/// depth, the depth reference that depth, the rudder at `rudder_rad` (the autopilot's
/// convention) unless a heading law replaces it.
Scenario holding_depth_scenario(const SixDofVehicle& vehicle, double rudder_rad, double duration_s,
                                const DepthControlConfig& depth,
                                const ManoeuvreSettings& settings) {
  settings.validate();
  if (!depth.type.is_family()) {
    throw InvalidParameterError(
        {"depth.controller", "must be a family with a depth law (" +
                                 join(controller_family_names(ControlAxis::depth)) + "), got " +
                                 std::string(to_string(depth.type))});
  }
  Scenario scenario;
  scenario.name = "manoeuvre holding depth";
  scenario.vehicle = autopilot_view(vehicle, kRpm);
  scenario.propeller_rpm = kRpm;
  scenario.timing.plant_step_s = settings.step_s;
  scenario.timing.control_period_s = kControlPeriod_s;
  scenario.timing.log_period_s = 0.01;
  scenario.timing.duration_s = duration_s;
  scenario.initial.u_r_mps = settings.initial_speed_mps;
  scenario.initial.z_m = settings.initial_depth_m;
  scenario.guidance.depth =
      ReferenceSchedule(ReferenceSchedule::Kind::steps, {0.0}, {settings.initial_depth_m});
  scenario.metrics.heading_end_s = duration_s;
  scenario.metrics.depth_end_s = duration_s;
  scenario.heading.type = ControllerType::fixed;
  scenario.heading.fixed_fin_rad =
      saturate_fin_command(vehicle.servo, vehicle.servo.rudder_limit_rad(), rudder_rad);
  scenario.depth = depth;
  return scenario;
}

/// The Euler heading rate ψ̇ = (q sin φ + r cos φ) / cos θ of a logged state [rad/s].
double euler_heading_rate(const VehicleLog& x) {
  const SinCos phi = trig::sincos_of(x.phi_rad);
  return (x.q_radps * phi.sin + x.r_radps * phi.cos) / trig::cos(x.theta_rad);
}

/// The rudder law's yaw moment [N·m] for a rudder command: the fin allocation is linear in the
/// moment below its saturation, so one unit of moment gives rudder_for_moment(1) of command.
double yaw_moment_for_rudder(const FinAllocation& allocation, double rudder_rad,
                             const Measurement& m) {
  return rudder_rad / allocation.rudder_for_moment(1.0, control::measured_speed_mps(m));
}

/// The Simulator's records as a manoeuvre trace, fin angles in the vehicle's convention.
ManoeuvreTrace manoeuvre_trace(const std::vector<LogRecord>& records,
                               const AutopilotFinSigns& signs) {
  ManoeuvreTrace trace;
  trace.reserve(records.size());
  for (const LogRecord& record : records) {
    const VehicleLog& x = record.vehicle;
    ManoeuvreSample s;
    s.t_s = record.time_s;
    s.x_m = x.x_m, s.y_m = x.y_m, s.z_m = x.z_m;
    s.phi_rad = x.phi_rad, s.theta_rad = x.theta_rad, s.psi_rad = x.psi_rad;
    s.u_mps = x.u_mps, s.v_mps = x.v_mps, s.w_mps = x.w_mps;
    s.p_radps = x.p_radps, s.q_radps = x.q_radps, s.r_radps = x.r_radps;
    s.rudder_rad = signs.rudder * x.rudder_rad;
    s.stern_rad = signs.stern * x.elevator_rad;
    const SinCos phi = trig::sincos_of(x.phi_rad);
    const double cphi = phi.cos, sphi = phi.sin;
    s.heading_rate_radps = euler_heading_rate(x);
    s.pitch_rate_radps = x.q_radps * cphi - x.r_radps * sphi;
    const Vector3 ground =
        body_to_ned(x.phi_rad, x.theta_rad, x.psi_rad, {x.u_mps, x.v_mps, x.w_mps});
    s.horizontal_speed_mps = std::hypot(ground.x, ground.y);
    trace.push_back(s);
  }
  return trace;
}

/// The zig-zag's rudder law on the autopilot (the autopilot's convention: a positive rudder,
/// a positive yaw moment, ψ increasing): ±|rudder| reversed on the tick the measured heading
/// change reaches ±switch angle (its sign first for rudder > 0). It returns the yaw moment the
/// fin allocation turns into that rudder command, so the Autopilot's path is the built-in
/// laws' path.
class ZigZagRudderLaw final : public HeadingController {
 public:
  ZigZagRudderLaw(const Vehicle& view, double rudder_rad, double switch_angle_rad,
                  double initial_heading_rad, std::vector<double>& switch_times_s)
      : allocation_(view),
        rudder_rad_(rudder_rad),
        direction_(rudder_rad > 0 ? 1.0 : -1.0),
        switch_angle_rad_(switch_angle_rad),
        initial_heading_rad_(initial_heading_rad),
        switch_times_s_(switch_times_s) {}

  void reset() override { sign_ = 1.0; }

  double update(const Measurement& m, const ReferenceSample& /*psi_ref*/,
                double /*dt_s*/) override {
    const double change = direction_ * wrap_angle(m.psi_rad - initial_heading_rad_);
    if ((sign_ > 0 && change >= switch_angle_rad_) || (sign_ < 0 && change <= -switch_angle_rad_)) {
      sign_ = -sign_;
      if (switch_times_s_.size() < switch_times_s_.capacity()) switch_times_s_.push_back(m.time_s);
    }
    return yaw_moment_for_rudder(allocation_, sign_ * rudder_rad_, m);
  }

  std::string_view name() const override { return "zig-zag rudder"; }

 private:
  FinAllocation allocation_;
  double rudder_rad_, direction_, switch_angle_rad_, initial_heading_rad_;
  double sign_ = 1.0;
  std::vector<double>& switch_times_s_;
};

/// The spiral's rudder schedule on the autopilot: the i-th rudder (the autopilot's
/// convention) over ticks [i n, (i + 1) n), the last one after the schedule ends.
class ScheduledRudderLaw final : public HeadingController {
 public:
  ScheduledRudderLaw(const Vehicle& view, std::vector<double> rudders_rad, long ticks_per_hold)
      : allocation_(view), rudders_rad_(std::move(rudders_rad)), ticks_per_hold_(ticks_per_hold) {}

  void reset() override { tick_ = 0; }

  double update(const Measurement& m, const ReferenceSample& /*psi_ref*/,
                double /*dt_s*/) override {
    const auto hold =
        std::min(static_cast<std::size_t>(tick_ / ticks_per_hold_), rudders_rad_.size() - 1);
    ++tick_;
    return yaw_moment_for_rudder(allocation_, rudders_rad_[hold], m);
  }

  std::string_view name() const override { return "spiral rudder schedule"; }

 private:
  FinAllocation allocation_;
  std::vector<double> rudders_rad_;
  long ticks_per_hold_;
  long tick_ = 0;
};

/// Sums the body yaw rate and the Euler heading rate over the last ticks of each hold, and the
/// largest depth deviation.
class SpiralAverager final : public TickSink {
 public:
  SpiralAverager(std::size_t holds, long ticks_per_hold, long averaged_ticks,
                 double control_period_s, double z0_m)
      : sums_(holds),
        ticks_per_hold_(ticks_per_hold),
        averaged_ticks_(averaged_ticks),
        control_period_s_(control_period_s),
        z0_m_(z0_m) {}

  void on_tick(const LogRecord& record) override {
    const VehicleLog& x = record.vehicle;
    largest_depth_deviation_m = std::max(largest_depth_deviation_m, std::abs(x.z_m - z0_m_));
    // The record after tick k ends tick k of hold (k − 1) / n.
    const long k = std::lround(record.time_s / control_period_s_);
    if (k < 1) return;
    const auto hold = static_cast<std::size_t>((k - 1) / ticks_per_hold_);
    if (hold >= sums_.size() || (k - 1) % ticks_per_hold_ < ticks_per_hold_ - averaged_ticks_) {
      return;
    }
    sums_[hold].yaw_rate_radps += x.r_radps;
    sums_[hold].heading_rate_radps += euler_heading_rate(x);
  }

  std::vector<SpiralPoint> points(const std::vector<double>& rudders_rad) const {
    std::vector<SpiralPoint> out = sums_;
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i].rudder_rad = rudders_rad[i];
      out[i].yaw_rate_radps /= static_cast<double>(averaged_ticks_);
      out[i].heading_rate_radps /= static_cast<double>(averaged_ticks_);
    }
    return out;
  }

  double largest_depth_deviation_m = 0;

 private:
  std::vector<SpiralPoint> sums_;
  long ticks_per_hold_, averaged_ticks_;
  double control_period_s_, z0_m_;
};

/// `duration_s` as a whole number of control ticks of `period_s`, or InvalidParameterError.
long whole_ticks(double duration_s, double period_s, const char* key) {
  const double ticks = duration_s / period_s;
  if (!(duration_s > 0) || !std::isfinite(duration_s) ||
      std::abs(ticks - std::round(ticks)) > 1e-9 * std::max(1.0, ticks)) {
    throw InvalidParameterError(
        {key, "must be a positive whole number of " + std::to_string(period_s) + " s ticks"});
  }
  return std::lround(ticks);
}

}  // namespace

ManoeuvreRun run_turning_circle_holding_depth(const SixDofVehicle& vehicle, double rudder_rad,
                                              double duration_s, const DepthControlConfig& depth,
                                              const ManoeuvreSettings& settings) {
  // The autopilot's convention is the paper's (a positive angle, a positive moment); the
  // plant's fins may have the opposite sign (SixDofModel maps it).
  const AutopilotFinSigns signs = autopilot_fin_signs(vehicle);
  const Scenario scenario =
      holding_depth_scenario(vehicle, signs.rudder * rudder_rad, duration_s, depth, settings);
  const SimulationResult result = simulate_six_dof(scenario, vehicle);
  return {manoeuvre_trace(result.trace, signs), {}};
}

ManoeuvreRun run_zigzag_holding_depth(const SixDofVehicle& vehicle, double fin_rad,
                                      double switch_angle_rad, double duration_s,
                                      const DepthControlConfig& depth,
                                      const ManoeuvreSettings& settings) {
  if (!(fin_rad != 0) || !std::isfinite(fin_rad)) {
    throw InvalidParameterError({"fin_rad", "must be a finite non-zero angle"});
  }
  if (!(switch_angle_rad > 0 && switch_angle_rad < std::numbers::pi / 2)) {
    throw InvalidParameterError({"switch_angle_rad", "must be in (0, π/2)"});
  }
  const AutopilotFinSigns signs = autopilot_fin_signs(vehicle);
  const Scenario scenario = holding_depth_scenario(vehicle, 0.0, duration_s, depth, settings);
  BasicSimulator<SixDofModel> simulator(SixDofModel(vehicle, scenario.vehicle), scenario.current,
                                        scenario.seed, scenario.autopilot_config(), scenario.timing,
                                        scenario.initial);
  ManoeuvreRun run;
  run.switch_times_s.reserve(1024);
  // In the autopilot's convention a positive rudder turns ψ up: fin_rad > 0 starts so.
  simulator.autopilot().set_heading_controller(std::make_unique<ZigZagRudderLaw>(
      scenario.vehicle,
      saturate_fin_command(vehicle.servo, vehicle.servo.rudder_limit_rad(), fin_rad),
      switch_angle_rad, scenario.initial.psi_rad, run.switch_times_s));
  TraceRecorder recorder(1, simulator.ticks() + 1);
  simulator.add_sink(recorder);
  simulator.run();
  run.trace = manoeuvre_trace(recorder.records(), signs);
  return run;
}

std::vector<SpiralPoint> run_spiral_holding_depth(const SixDofVehicle& vehicle,
                                                  const std::vector<double>& rudders_rad,
                                                  double hold_s, double average_s,
                                                  const DepthControlConfig& depth,
                                                  const ManoeuvreSettings& settings,
                                                  double& largest_depth_deviation_m) {
  if (rudders_rad.empty()) throw InvalidParameterError({"rudders_rad", "must not be empty"});
  const long per_hold = whole_ticks(hold_s, kControlPeriod_s, "hold_s");
  const long averaged = whole_ticks(average_s, kControlPeriod_s, "average_s");
  if (averaged > per_hold) {
    throw InvalidParameterError({"average_s", "must be ≤ hold_s"});
  }
  const AutopilotFinSigns signs = autopilot_fin_signs(vehicle);
  const double duration_s =
      static_cast<double>(per_hold) * static_cast<double>(rudders_rad.size()) * kControlPeriod_s;
  const Scenario scenario = holding_depth_scenario(vehicle, 0.0, duration_s, depth, settings);
  BasicSimulator<SixDofModel> simulator(SixDofModel(vehicle, scenario.vehicle), scenario.current,
                                        scenario.seed, scenario.autopilot_config(), scenario.timing,
                                        scenario.initial);
  std::vector<double> commands;
  for (const double rudder : rudders_rad) {
    commands.push_back(saturate_fin_command(vehicle.servo, vehicle.servo.rudder_limit_rad(),
                                            signs.rudder * rudder));
  }
  simulator.autopilot().set_heading_controller(
      std::make_unique<ScheduledRudderLaw>(scenario.vehicle, std::move(commands), per_hold));
  SpiralAverager averager(rudders_rad.size(), per_hold, averaged, kControlPeriod_s,
                          settings.initial_depth_m);
  simulator.add_sink(averager);
  simulator.run();
  largest_depth_deviation_m = averager.largest_depth_deviation_m;
  return averager.points(rudders_rad);
}

}  // namespace auvsim

#include "auvsim/control/autopilot.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "auvsim/control/common.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/guidance/guidance_registry.hpp"

namespace auvsim {

Autopilot::Autopilot(const AutopilotConfig& config, const Vehicle& vehicle)
    : config_(config),
      allocation_(vehicle),
      heading_(make_heading_controller(config.heading, vehicle)),
      depth_(make_depth_controller(config.depth, vehicle)) {
  set_guidance(make_guidance(config.guidance));  // checks the law's log fields
  reset();
}

void Autopilot::reset() {
  if (heading_) heading_->reset();
  if (depth_) depth_->reset();
  guidance_->reset();
}

void Autopilot::set_heading_controller(std::unique_ptr<HeadingController> controller) {
  heading_ = std::move(controller);
  if (heading_) heading_->reset();
}

void Autopilot::set_depth_controller(std::unique_ptr<DepthController> controller) {
  depth_ = std::move(controller);
  if (depth_) depth_->reset();
}

void Autopilot::set_guidance(std::unique_ptr<Guidance> guidance) {
  if (!guidance) throw std::invalid_argument("Autopilot::set_guidance: no guidance law given");
  const std::string problem = guidance_log_fields_problem(guidance->log_fields());
  if (!problem.empty()) {
    throw std::invalid_argument("Autopilot::set_guidance: guidance '" +
                                std::string(guidance->name()) + "': " + problem);
  }
  guidance_log_count_ = guidance->log_fields().size();
  guidance_ = std::move(guidance);
  guidance_->reset();
}

AutopilotOutput Autopilot::update(const Measurement& m) {
  const double t = m.time_s;
  const double dt = config_.control_period_s;
  // The autopilot only knows its over-ground speed; it uses it in the inverse fin relation.
  const double measured_speed = control::measured_speed_mps(m);

  AutopilotOutput out;
  const GuidanceOutput guidance = guidance_->update(m, dt);
  out.heading_reference = guidance.heading_reported;
  out.depth_reference = guidance.depth_reported;
  if (guidance.log.count != guidance_log_count_) {
    throw std::logic_error("guidance '" + std::string(guidance_->name()) + "' returned " +
                           std::to_string(guidance.log.count) + " log values for its " +
                           std::to_string(guidance_log_count_) + " log fields");
  }
  out.guidance_log = guidance.log;
  const ReferenceSample& psi_ref = guidance.heading_tracked;
  const ReferenceSample& z_ref = guidance.depth_tracked;

  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double rudder = config_.heading.fixed_fin_rad;
  out.yaw_moment_Nm = nan;
  if (heading_) {
    out.yaw_moment_Nm = heading_->update(m, psi_ref, dt);
    rudder = allocation_.rudder_for_moment(out.yaw_moment_Nm, measured_speed);
  }
  double elevator = config_.depth.fixed_fin_rad;
  out.pitch_moment_Nm = nan;
  out.theta_reference_rad = nan;
  if (depth_ && guidance.pitch_tracked) {
    // 3-D guidance steers the pitch: the depth law's pitch loop tracks it.
    out.pitch_moment_Nm = depth_->update_pitch(m, *guidance.pitch_tracked, dt);
    elevator = allocation_.elevator_for_moment(out.pitch_moment_Nm, measured_speed);
    out.theta_reference_rad = depth_->pitch_reference_rad();
  } else if (depth_) {
    out.pitch_moment_Nm = depth_->update(m, z_ref, dt);
    elevator = allocation_.elevator_for_moment(out.pitch_moment_Nm, measured_speed);
    out.theta_reference_rad = depth_->pitch_reference_rad();
  }
  if (!std::isfinite(rudder)) throw SimulationError(t, "rudder command", "non-finite");
  if (!std::isfinite(elevator)) throw SimulationError(t, "elevator command", "non-finite");
  out.command.rudder_rad = allocation_.saturate_rudder(rudder);
  out.command.elevator_rad = allocation_.saturate_elevator(elevator);
  out.command.propeller_rpm = config_.propeller_rpm;
  return out;
}

}  // namespace auvsim

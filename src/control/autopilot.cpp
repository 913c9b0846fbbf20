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

AutopilotOutput Autopilot::update(const Measurement& m) { return decide(m, guide(m)); }

GuidanceOutput Autopilot::guide(const Measurement& m) {
  GuidanceOutput guidance = guidance_->update(m, config_.control_period_s);
  if (guidance.log.count != guidance_log_count_) {
    throw std::logic_error("guidance '" + std::string(guidance_->name()) + "' returned " +
                           std::to_string(guidance.log.count) + " log values for its " +
                           std::to_string(guidance_log_count_) + " log fields");
  }
  return guidance;
}

AutopilotOutput Autopilot::decide(const Measurement& m, const GuidanceOutput& guidance) {
  const double dt = config_.control_period_s;
  const ReferenceSample& psi_ref = guidance.heading_tracked;
  const ReferenceSample& z_ref = guidance.depth_tracked;

  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double yaw_moment = nan;
  if (heading_) yaw_moment = heading_->update(m, psi_ref, dt);
  double pitch_moment = nan;
  double theta_reference = nan;
  if (depth_ && guidance.pitch_tracked) {
    // 3-D guidance steers the pitch: the depth law's pitch loop tracks it.
    pitch_moment = depth_->update_pitch(m, *guidance.pitch_tracked, dt);
    theta_reference = depth_->pitch_reference_rad();
  } else if (depth_) {
    pitch_moment = depth_->update(m, z_ref, dt);
    theta_reference = depth_->pitch_reference_rad();
  }
  // The autopilot only knows its over-ground speed; it uses it in the inverse fin relation.
  const FinStageOf<double> fins = fin_stage(
      allocation_, control::measured_speed_mps(m), heading_ != nullptr, yaw_moment,
      config_.heading.fixed_fin_rad, depth_ != nullptr, pitch_moment, config_.depth.fixed_fin_rad);
  return output(m.time_s, guidance, yaw_moment, pitch_moment, theta_reference, fins);
}

AutopilotOutput Autopilot::output(double t_s, const GuidanceOutput& guidance, double yaw_moment_Nm,
                                  double pitch_moment_Nm, double theta_reference_rad,
                                  const FinStageOf<double>& fins) const {
  if (!fins.rudder_finite) throw SimulationError(t_s, "rudder command", "non-finite");
  if (!fins.elevator_finite) throw SimulationError(t_s, "elevator command", "non-finite");
  AutopilotOutput out;
  out.heading_reference = guidance.heading_reported;
  out.depth_reference = guidance.depth_reported;
  out.guidance_log = guidance.log;
  out.yaw_moment_Nm = yaw_moment_Nm;
  out.pitch_moment_Nm = pitch_moment_Nm;
  out.theta_reference_rad = theta_reference_rad;
  out.command.rudder_rad = fins.rudder_rad;
  out.command.elevator_rad = fins.elevator_rad;
  out.command.propeller_rpm = config_.propeller_rpm;
  return out;
}

}  // namespace auvsim

#include "auvsim/control/autopilot.hpp"

#include <cmath>
#include <limits>

#include "auvsim/core/error.hpp"

namespace auvsim {

Autopilot::Autopilot(const AutopilotConfig& config, const Vehicle& vehicle)
    : config_(config),
      allocation_(vehicle),
      heading_(make_heading_controller(config.heading, vehicle)),
      depth_(make_depth_controller(config.depth, vehicle)),
      heading_prefilter_(config.guidance.heading_prefilter),
      depth_prefilter_(config.guidance.depth_prefilter) {
  reset();
}

void Autopilot::reset() {
  if (heading_) heading_->reset();
  if (depth_) depth_->reset();
  heading_prefilter_.reset();
  depth_prefilter_.reset();
}

void Autopilot::set_heading_controller(std::unique_ptr<HeadingController> controller) {
  heading_ = std::move(controller);
  if (heading_) heading_->reset();
}

void Autopilot::set_depth_controller(std::unique_ptr<DepthController> controller) {
  depth_ = std::move(controller);
  if (depth_) depth_->reset();
}

AutopilotOutput Autopilot::update(const Measurement& m) {
  const double t = m.time_s;
  const double dt = config_.control_period_s;
  // The autopilot only knows its over-ground speed; it uses it in the inverse fin relation.
  const double measured_speed = control::measured_speed_mps(m);

  AutopilotOutput out;
  out.heading_reference = config_.guidance.heading.sample(t);
  out.depth_reference = config_.guidance.depth.sample(t);
  const ReferenceSample psi_ref = heading_prefilter_.apply(out.heading_reference, dt);
  const ReferenceSample z_ref = depth_prefilter_.apply(out.depth_reference, dt);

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
  if (depth_) {
    out.pitch_moment_Nm = depth_->update(m, z_ref, dt);
    elevator = allocation_.elevator_for_moment(out.pitch_moment_Nm, measured_speed);
    out.theta_reference_rad = depth_->pitch_reference_rad();
  }
  if (!std::isfinite(rudder)) throw SimulationError(t, "rudder command", "non-finite");
  if (!std::isfinite(elevator)) throw SimulationError(t, "elevator command", "non-finite");
  out.command.rudder_rad = allocation_.saturate(rudder);
  out.command.elevator_rad = allocation_.saturate(elevator);
  out.command.propeller_rpm = config_.propeller_rpm;
  return out;
}

}  // namespace auvsim

#include "auvsim/sim/scenario.hpp"

#include <cmath>

#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/guidance/guidance_registry.hpp"

namespace auvsim {

namespace {
/// round(a / b) as a count, 0 where it is not a finite, non-negative number (invalid timing).
std::size_t rounded_ratio(double a, double b) {
  const double ratio = a / b;
  if (!std::isfinite(ratio) || !(ratio >= 0) || ratio > 1e15) return 0;
  return static_cast<std::size_t>(std::lround(ratio));
}
}  // namespace

int Timing::substeps() const {
  return static_cast<int>(
      std::min<std::size_t>(rounded_ratio(control_period_s, plant_step_s), 1u << 20));
}

std::size_t Timing::ticks() const { return rounded_ratio(duration_s, control_period_s); }

std::size_t Timing::log_stride() const {
  return std::max<std::size_t>(1, rounded_ratio(log_period_s, control_period_s));
}

namespace {

std::optional<ParameterError> check_timing(const Timing& t, const Vehicle& vehicle) {
  const auto fail = [](const char* key, const std::string& message) {
    return ParameterError{key, message};
  };
  for (auto [value, key] : {std::pair{t.plant_step_s, "timing.plant_step_s"},
                            {t.control_period_s, "timing.control_period_s"},
                            {t.duration_s, "timing.duration_s"},
                            {t.log_period_s, "timing.log_period_s"}}) {
    if (!(value > 0) || !std::isfinite(value)) {
      return fail(key, "must be a finite number > 0, got " + number_text(value));
    }
  }
  // RK4 resolves a first-order lag well when the step is at most a tenth of its time constant;
  // the fastest time constant of the plant is the fin servo's.
  const double fastest = vehicle.servo.time_constant_s;
  if (t.plant_step_s > fastest / 10 * (1 + kRelativeTolerance)) {
    return fail("timing.plant_step_s", "is too large for the vehicle's servo.time_constant_s (" +
                                           number_text(fastest) + " s): must be ≤ " +
                                           number_text(fastest / 10) + " s (a tenth of it), got " +
                                           number_text(t.plant_step_s) + " s");
  }
  const auto is_multiple = [](double big, double small) {
    const double ratio = big / small;
    return ratio >= 1 - kRelativeTolerance && std::abs(ratio - std::round(ratio)) < 1e-6;
  };
  if (t.control_period_s < t.plant_step_s * (1 - kRelativeTolerance)) {
    return fail("timing.control_period_s",
                "must be ≥ plant_step_s (" + number_text(t.plant_step_s) + " s), got " +
                    number_text(t.control_period_s) +
                    " s; the plant may step faster than the controller, not slower");
  }
  if (!is_multiple(t.control_period_s, t.plant_step_s)) {
    return fail("timing.control_period_s", "must be a whole multiple of plant_step_s (" +
                                               number_text(t.plant_step_s) + " s), got " +
                                               number_text(t.control_period_s) + " s");
  }
  if (!is_multiple(t.log_period_s, t.control_period_s)) {
    return fail("timing.log_period_s", "must be a whole multiple of control_period_s (" +
                                           number_text(t.control_period_s) + " s), got " +
                                           number_text(t.log_period_s) + " s");
  }
  if (!(t.duration_s >= t.control_period_s) || t.duration_s > Timing::kMaxDuration_s) {
    return fail("timing.duration_s",
                "must be in [control_period_s, 1e6] s, got " + number_text(t.duration_s) + " s");
  }
  // The run lasts a whole number of control ticks; anything else would be rounded silently.
  if (!is_multiple(t.duration_s, t.control_period_s)) {
    return fail("timing.duration_s", "must be a whole multiple of control_period_s (" +
                                         number_text(t.control_period_s) + " s), got " +
                                         number_text(t.duration_s) + " s");
  }
  return std::nullopt;
}

std::optional<ParameterError> check_fixed_fin(ControllerType type, double fixed_fin_rad,
                                              double limit_rad, const char* limit_key,
                                              const char* key) {
  if (type != ControllerType::fixed) return std::nullopt;
  // A command beyond the servo limit would be saturated without a word: refuse it.
  const double limit_deg = rad_to_deg(limit_rad);
  const double fixed_deg = rad_to_deg(fixed_fin_rad);
  if (!(std::abs(fixed_deg) <= limit_deg * (1 + kRelativeTolerance))) {
    return ParameterError{key, "must be within ±" + number_text(limit_deg) + " (the vehicle's " +
                                   limit_key + "), got " + number_text(fixed_deg)};
  }
  return std::nullopt;
}

}  // namespace

std::optional<ParameterError> validate_path_use(const ReferenceGuidance& guidance) {
  const GuidanceLaw* found = find_guidance_law(guidance.law);
  if (found == nullptr) return std::nullopt;  // reported as guidance.law
  const GuidanceLaw& law = *found;
  if (law.follows_path) {
    if (guidance.path.empty()) {
      return ParameterError{"guidance.path", "the guidance law '" + guidance.law +
                                                 "' follows a path: give [guidance.path] "
                                                 "(waypoints_m, line or lawnmower)"};
    }
    if (auto e = with_key_prefix(check_path(guidance.path), "guidance.path.")) return e;
  } else if (!guidance.path.empty()) {
    std::vector<std::string> path_laws;
    for (const GuidanceLaw* l : guidance_laws()) {
      if (l->follows_path) path_laws.push_back(l->name);
    }
    return ParameterError{"guidance.path", "the guidance law '" + guidance.law +
                                               "' does not follow a path, so the path would be "
                                               "ignored: choose guidance.law = " +
                                               join(path_laws) + ", or remove [guidance.path]"};
  }
  return std::nullopt;
}

std::optional<ParameterError> Scenario::validate() const {
  if (auto e = with_key_prefix(vehicle.validate(), "vehicle: ")) return e;
  if (six_dof_plant) {
    if (auto e = with_key_prefix(six_dof_plant->validate(), "6-DOF vehicle: ")) return e;
  }
  if (autopilot_vehicle) {
    if (auto e = with_key_prefix(autopilot_vehicle->validate(), "autopilot vehicle: ")) return e;
  }
  if (auto e = check_timing(timing, vehicle)) return e;
  if (auto e = with_key_prefix(current.validate(), "current.")) return e;
  if (auto e = with_key_prefix(sensors.validate(), "sensors.")) return e;
  if (auto e = with_key_prefix(heading.gains.validate(), "heading.gains.")) return e;
  if (auto e = with_key_prefix(depth.gains.validate(), "depth.gains.")) return e;
  for (auto [type, axis, key] :
       {std::tuple{heading.type, ControlAxis::heading, "heading.controller"},
        std::tuple{depth.type, ControlAxis::depth, "depth.controller"}}) {
    const std::vector<std::string> names = controller_type_names(axis);
    if (std::find(names.begin(), names.end(), type.name()) == names.end()) {
      return ParameterError{key, "no such controller on this axis (got '" +
                                     std::string(type.name()) + "'); must be one of " +
                                     join(names)};
    }
  }
  if (find_guidance_law(guidance.law) == nullptr) {
    return ParameterError{"guidance.law", "no guidance law '" + guidance.law +
                                              "'; must be one of " + join(guidance_law_names())};
  }
  if (auto e = with_key_prefix(guidance.law_parameters.validate(), "guidance.")) return e;
  if (auto e = validate_path_use(guidance)) return e;
  if (find_guidance_law(guidance.law)->gives_pitch) {
    // The law steers the pitch: the depth controller must have a pitch loop to take it.
    const auto takes_pitch = [&](ControllerType type) {
      DepthControlConfig config = depth;
      config.type = type;
      try {
        const std::unique_ptr<DepthController> law = make_depth_controller(config, vehicle);
        return law != nullptr && law->takes_pitch_reference();
      } catch (const InvalidParameterError&) {
        return false;  // its gains are reported as depth.gains
      }
    };
    if (!takes_pitch(depth.type)) {
      std::vector<std::string> with_pitch;
      for (const std::string& name : controller_family_names(ControlAxis::depth)) {
        if (takes_pitch(*parse_controller_type(name))) with_pitch.push_back(name);
      }
      return ParameterError{"depth.controller",
                            "guidance law '" + guidance.law +
                                "' gives a pitch reference, which depth controller '" +
                                std::string(depth.type.name()) +
                                "' has no pitch loop to track: choose " + join(with_pitch)};
    }
  }
  const ServoParams& servo = vehicle.servo;
  const bool rudder_own = !std::isnan(servo.rudder_max_angle_rad);
  const bool elevator_own = !std::isnan(servo.elevator_max_angle_rad);
  if (auto e = check_fixed_fin(heading.type, heading.fixed_fin_rad, servo.rudder_limit_rad(),
                               rudder_own ? "servo.rudder_max_angle_deg" : "servo.max_angle_deg",
                               "heading.fixed_fin_deg")) {
    return e;
  }
  if (auto e =
          check_fixed_fin(depth.type, depth.fixed_fin_rad, servo.elevator_limit_rad(),
                          elevator_own ? "servo.elevator_max_angle_deg" : "servo.max_angle_deg",
                          "depth.fixed_fin_deg")) {
    return e;
  }
  for (auto [prefilter, key] :
       {std::pair{guidance.heading_prefilter, "heading.reference.prefilter_time_constant_s"},
        {guidance.depth_prefilter, "depth.reference.prefilter_time_constant_s"}}) {
    if (!(prefilter.time_constant_s >= 0) || !std::isfinite(prefilter.time_constant_s)) {
      return ParameterError{key,
                            "must be ≥ 0 (0 = off), got " + number_text(prefilter.time_constant_s)};
    }
  }
  for (auto [start, end, key] :
       {std::tuple{metrics.heading_start_s, metrics.heading_end_s, "metrics.heading_window_s"},
        std::tuple{metrics.depth_start_s, metrics.depth_end_s, "metrics.depth_window_s"}}) {
    if (!std::isfinite(start) || !std::isfinite(end) || start < 0 || !(end > start)) {
      return ParameterError{key, "must be [start, end] with 0 ≤ start < end, got [" +
                                     number_text(start) + ", " + number_text(end) + "]"};
    }
  }
  if (!(metrics.asse_tail_fraction > 0 && metrics.asse_tail_fraction <= 1)) {
    return ParameterError{"metrics.asse_tail_fraction",
                          "must be in (0, 1], got " + number_text(metrics.asse_tail_fraction)};
  }
  if (!(std::abs(initial.theta_rad) < deg_to_rad(kMaxInitialPitch_deg))) {
    return ParameterError{"initial.theta_deg",
                          "must be within ±" + number_text(kMaxInitialPitch_deg) +
                              "° (the 5-DOF kinematics are singular at 90°), got " +
                              number_text(rad_to_deg(initial.theta_rad)) + "°"};
  }
  for (auto [value, key] : {std::pair{initial.u_r_mps, "initial.u_r_mps"},
                            {initial.z_m, "initial.z_m"},
                            {initial.psi_rad, "initial.psi_deg"}}) {
    if (!std::isfinite(value)) {
      return ParameterError{key, "must be a finite number, got " + number_text(value)};
    }
  }
  if (!(std::abs(propeller_rpm) <= vehicle.thruster.max_rpm)) {
    return ParameterError{"propulsion.rpm", "must be within ±" +
                                                number_text(vehicle.thruster.max_rpm) +
                                                " (the vehicle's thruster.max_rpm), got " +
                                                number_text(propeller_rpm)};
  }
  return std::nullopt;
}

AutopilotConfig Scenario::autopilot_config() const {
  AutopilotConfig config;
  config.control_period_s = timing.control_period_s;
  config.heading = heading;
  config.depth = depth;
  config.guidance = guidance;
  config.propeller_rpm = propeller_rpm;
  return config;
}

void validate_scenario(const Scenario& scenario) {
  if (auto error = scenario.validate()) {
    throw InputError(scenario.file, 0, error->key, error->message);
  }
}

void select_controller_family(Scenario& scenario, ControllerType heading, ControllerType depth) {
  scenario.heading.type = heading;
  scenario.depth.type = depth;
}

}  // namespace auvsim

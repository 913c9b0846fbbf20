#include "auvsim/sim/manoeuvre.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "auvsim/actuators/fins.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/parameters.hpp"
#include "auvsim/core/rk4.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/model/six_dof_model.hpp"

namespace auvsim {

namespace {

constexpr int kRudderState = k6StateSize;     // fin angles, integrated with servos
constexpr int kSternState = k6StateSize + 1;  // (unused with ideal fins)
constexpr int kAugmentedSize = k6StateSize + 2;
using AugmentedState = std::array<double, kAugmentedSize>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// How the stern planes are commanded.
enum class SternMode {
  pitch_hold,  ///< δs = k_θ (θ − θ_c) + k_q q
  fixed,       ///< δs = stern_command_rad
};

/// One manoeuvre's integration: the rigid body, the fins and their laws, RK4 with a step that
/// a caller may shorten (event location).
class ManoeuvreIntegrator {
 public:
  ManoeuvreIntegrator(const SixDofRigidBody& body, const ManoeuvreSettings& settings)
      : body_(body), settings_(settings) {
    settings.validate();
    state_.fill(0);
    state_[k6U] = settings.initial_speed_mps;
    state_[k6Z] = settings.initial_depth_m;
    held_stern_rad_ = stern_law(state_);
  }

  double rudder_command_rad = 0;
  double stern_command_rad = 0;
  SternMode stern_mode = SternMode::pitch_hold;
  std::optional<DepthChangeSettings> depth_hold;

  double time_s() const { return t_s_; }
  const AugmentedState& state() const { return state_; }

  /// The stern-plane command of the law at a state.
  double stern_law(const AugmentedState& s) const {
    if (stern_mode == SternMode::fixed) return stern_command_rad;
    double commanded_pitch = settings_.commanded_pitch_rad;
    if (depth_hold) {
      commanded_pitch =
          std::clamp(-depth_hold->depth_gain_rad_per_m * (depth_hold->target_depth_m - s[k6Z]),
                     -depth_hold->max_pitch_rad, depth_hold->max_pitch_rad);
    }
    return settings_.pitch_hold_kp * (s[k6Theta] - commanded_pitch) +
           settings_.pitch_hold_kd * s[k6Q];
  }

  /// At the start of a step: a sampled law takes its new value at its control instants.
  void sample_control() {
    if (settings_.control_period_s <= 0) return;
    if (t_s_ + 1e-9 >= next_control_s_) {
      held_stern_rad_ = stern_law(state_);
      next_control_s_ += settings_.control_period_s;
    }
  }

  /// The commands acting during a stage at `s`.
  FinAngles commands(const AugmentedState& s) const {
    const bool continuous = settings_.control_period_s <= 0;
    return {rudder_command_rad, continuous ? stern_law(s) : held_stern_rad_};
  }

  /// The fin angles acting at `s` (ideal: the commands; servo: the servos' angles).
  FinAngles fins(const AugmentedState& s) const {
    if (settings_.actuation == FinActuation::ideal) return commands(s);
    return {s[kRudderState], s[kSternState]};
  }

  AugmentedState derivative(const AugmentedState& s) const {
    SixDofState rigid;
    std::copy_n(s.begin(), k6StateSize, rigid.begin());
    const SixDofState d_rigid = body_.derivative(rigid, fins(s), Vector3{});
    AugmentedState d{};
    std::copy(d_rigid.begin(), d_rigid.end(), d.begin());
    if (settings_.actuation == FinActuation::servo) {
      const ServoParams& servo = body_.vehicle().servo;
      const FinAngles command = commands(s);
      const double rudder = servo.rudder_limit_rad(), stern = servo.elevator_limit_rad();
      d[kRudderState] = servo_rate(
          servo, rudder, saturate_fin_command(servo, rudder, command.rudder_rad), s[kRudderState]);
      d[kSternState] = servo_rate(
          servo, stern, saturate_fin_command(servo, stern, command.stern_rad), s[kSternState]);
    }
    return d;
  }

  /// One classical RK4 step of `h` from the current state (not committed).
  AugmentedState trial_step(double h) const {
    AugmentedState next =
        rk4_combination(state_, h, [&](const AugmentedState& s, int) { return derivative(s); });
    if (settings_.actuation == FinActuation::servo) {
      body_.vehicle().servo.clamp_to_limits(next[kRudderState], next[kSternState]);
    }
    return next;
  }

  void commit(const AugmentedState& next, double h) {
    state_ = next;
    t_s_ += h;
    SixDofState rigid;
    std::copy_n(state_.begin(), k6StateSize, rigid.begin());
    check_six_dof_state(rigid, t_s_);
  }

  ManoeuvreSample sample() const {
    const AugmentedState d = derivative(state_);
    const FinAngles acting = fins(state_);
    ManoeuvreSample out;
    out.t_s = t_s_;
    assign_six_dof_fields(out, state_);
    out.rudder_rad = acting.rudder_rad;
    out.stern_rad = acting.stern_rad;
    out.heading_rate_radps = d[k6Psi];
    out.pitch_rate_radps = d[k6Theta];
    out.horizontal_speed_mps = std::hypot(d[k6X], d[k6Y]);
    return out;
  }

  double step_s() const { return settings_.step_s; }

 private:
  const SixDofRigidBody& body_;
  ManoeuvreSettings settings_;
  AugmentedState state_{};
  double t_s_ = 0;
  double held_stern_rad_ = 0;
  double next_control_s_ = 0;
};

/// Number of whole steps in `duration_s` (rounded, so 300 / 0.01 is 30 000).
long step_count(double duration_s, double step_s) { return std::lround(duration_s / step_s); }

void check_duration(double duration_s, const char* what) {
  if (!(duration_s > 0) || !std::isfinite(duration_s)) {
    throw InvalidParameterError(
        {what, "must be a finite number > 0, got " + number_text(duration_s)});
  }
}

/// Runs `steps` plain steps, recording each.
void run_steps(ManoeuvreIntegrator& integrator, long steps, ManoeuvreTrace& trace) {
  for (long k = 0; k < steps; ++k) {
    integrator.sample_control();
    const double h = integrator.step_s();
    integrator.commit(integrator.trial_step(h), h);
    trace.push_back(integrator.sample());
  }
}

}  // namespace

void ManoeuvreSettings::validate() const {
  const auto fail = [](const char* key, const std::string& message) {
    throw InvalidParameterError({key, message});
  };
  if (!(step_s > 0) || !std::isfinite(step_s)) {
    fail("step_s", "must be a finite number > 0, got " + number_text(step_s));
  }
  if (!(initial_speed_mps >= 0) || !std::isfinite(initial_speed_mps)) {
    fail("initial_speed_mps", "must be a finite number ≥ 0, got " + number_text(initial_speed_mps));
  }
  if (!std::isfinite(initial_depth_m)) fail("initial_depth_m", "must be finite");
  if (!(control_period_s >= 0) || !std::isfinite(control_period_s)) {
    fail("control_period_s", "must be 0 (continuous) or a finite number > 0");
  }
  if (control_period_s > 0) {
    const double ratio = control_period_s / step_s;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1) {
      fail("control_period_s", "must be a whole multiple of step_s (" + number_text(step_s) +
                                   " s), got " + number_text(control_period_s) + " s");
    }
  }
  for (auto [value, key] :
       {std::pair{pitch_hold_kp, "pitch_hold_kp"}, std::pair{pitch_hold_kd, "pitch_hold_kd"},
        std::pair{commanded_pitch_rad, "commanded_pitch_rad"}}) {
    if (!std::isfinite(value)) fail(key, "must be finite");
  }
}

ManoeuvreRun run_turning_circle(const SixDofRigidBody& body, double rudder_rad, double duration_s,
                                const ManoeuvreSettings& settings) {
  check_duration(duration_s, "duration_s");
  ManoeuvreIntegrator integrator(body, settings);
  integrator.rudder_command_rad = rudder_rad;
  ManoeuvreRun run;
  const long steps = step_count(duration_s, settings.step_s);
  run.trace.reserve(static_cast<std::size_t>(steps) + 1);
  run.trace.push_back(integrator.sample());
  run_steps(integrator, steps, run.trace);
  return run;
}

ManoeuvreRun run_zigzag(const SixDofRigidBody& body, double fin_rad, double switch_angle_rad,
                        ZigZagPlane plane, double duration_s, const ManoeuvreSettings& settings) {
  check_duration(duration_s, "duration_s");
  if (!(switch_angle_rad > 0) || !std::isfinite(switch_angle_rad)) {
    throw InvalidParameterError(
        {"switch_angle", "must be a finite angle > 0, got " + number_text(switch_angle_rad)});
  }
  ManoeuvreIntegrator integrator(body, settings);
  const bool horizontal = plane == ZigZagPlane::horizontal;
  if (!horizontal) integrator.stern_mode = SternMode::fixed;
  // +1 while the angle is driven up, −1 while it is driven down; a negative fin_rad starts
  // the mirror image (the angle driven down first). The fin that drives ψ (θ) up is the one
  // whose moment is positive: its angle is the autopilot convention's, taken to the vehicle's
  // own by its sign (autopilot_fin_signs; −1 for Prestero's REMUS-100, whose δr > 0 turns to
  // port and δs > 0 pitches the nose down).
  const AutopilotFinSigns signs = autopilot_fin_signs(body.vehicle());
  double direction = fin_rad < 0 ? -1.0 : 1.0;
  const double fin_magnitude = std::abs(fin_rad);
  const auto set_fin = [&] {
    if (horizontal) {
      integrator.rudder_command_rad = signs.rudder * direction * fin_magnitude;
    } else {
      integrator.stern_command_rad = signs.stern * direction * fin_magnitude;
    }
  };
  set_fin();
  const double psi0 = integrator.state()[k6Psi];
  const auto angle = [&](const AugmentedState& s) {
    return horizontal ? s[k6Psi] - psi0 : s[k6Theta];
  };
  // ≥ 0 once the angle has reached the switch angle in the driven direction.
  const auto past_switch = [&](const AugmentedState& s) {
    return direction * angle(s) - switch_angle_rad;
  };

  ManoeuvreRun run;
  run.trace.reserve(static_cast<std::size_t>(step_count(duration_s, settings.step_s)) + 64);
  run.trace.push_back(integrator.sample());
  const double end_s = duration_s;
  const double h = settings.step_s;
  while (integrator.time_s() < end_s - 1e-9 * h) {
    integrator.sample_control();
    const double step = std::min(h, end_s - integrator.time_s());
    const AugmentedState next = integrator.trial_step(step);
    if (past_switch(next) < 0) {
      integrator.commit(next, step);
      run.trace.push_back(integrator.sample());
      continue;
    }
    // The angle reaches the switch angle inside this step: shorten the step by bisection
    // until it lands on the switch angle (to 1e-12 s), then reverse the fin there.
    double lo = 0, hi = step;
    AugmentedState at_hi = next;
    while (hi - lo > 1e-12) {
      const double mid = 0.5 * (lo + hi);
      const AugmentedState trial = integrator.trial_step(mid);
      if (past_switch(trial) < 0) {
        lo = mid;
      } else {
        hi = mid;
        at_hi = trial;
      }
    }
    integrator.commit(at_hi, hi);
    run.switch_times_s.push_back(integrator.time_s());
    direction = -direction;
    set_fin();
    run.trace.push_back(integrator.sample());
  }
  return run;
}

std::vector<SpiralPoint> run_spiral(const SixDofRigidBody& body,
                                    const std::vector<double>& rudders_rad, double hold_s,
                                    double average_s, const ManoeuvreSettings& settings) {
  check_duration(hold_s, "hold_s");
  check_duration(average_s, "average_s");
  if (average_s > hold_s) {
    throw InvalidParameterError({"average_s", "must be ≤ hold_s (" + number_text(hold_s) +
                                                  " s), got " + number_text(average_s) + " s"});
  }
  ManoeuvreIntegrator integrator(body, settings);
  std::vector<SpiralPoint> points;
  const long steps = step_count(hold_s, settings.step_s);
  const long averaged = std::max(1L, step_count(average_s, settings.step_s));
  ManoeuvreTrace hold;
  for (const double rudder : rudders_rad) {
    integrator.rudder_command_rad = rudder;
    hold.clear();
    run_steps(integrator, steps, hold);
    SpiralPoint point;
    point.rudder_rad = rudder;
    const auto first = hold.end() - std::min<long>(averaged, static_cast<long>(hold.size()));
    double r = 0, psi_dot = 0;
    for (auto it = first; it != hold.end(); ++it) {
      r += it->r_radps;
      psi_dot += it->heading_rate_radps;
    }
    const double count = static_cast<double>(hold.end() - first);
    point.yaw_rate_radps = r / count;
    point.heading_rate_radps = psi_dot / count;
    points.push_back(point);
  }
  return points;
}

ManoeuvreRun run_depth_change(const SixDofRigidBody& body, const DepthChangeSettings& depth,
                              const ManoeuvreSettings& settings) {
  check_duration(depth.duration_s, "duration_s");
  if (!(depth.depth_gain_rad_per_m > 0) || !(depth.max_pitch_rad > 0) ||
      !(depth.max_pitch_rad < kPi / 2) || !std::isfinite(depth.target_depth_m)) {
    throw InvalidParameterError(
        {"depth_change",
         "needs a finite target depth, a depth gain > 0 and a pitch limit in "
         "(0°, 90°)"});
  }
  ManoeuvreIntegrator integrator(body, settings);
  integrator.depth_hold = depth;
  ManoeuvreRun run;
  const long steps = step_count(depth.duration_s, settings.step_s);
  run.trace.reserve(static_cast<std::size_t>(steps) + 1);
  run.trace.push_back(integrator.sample());
  run_steps(integrator, steps, run.trace);
  return run;
}

DepthChangeFigures depth_change_figures(const ManoeuvreTrace& trace, double target_depth_m,
                                        double settle_band_m) {
  DepthChangeFigures out;
  out.target_depth_m = target_depth_m;
  out.rise_time_s = out.overshoot_m = out.settling_time_s = kNaN;
  if (trace.size() < 2) return out;
  out.start_depth_m = trace.front().z_m;
  const double change = target_depth_m - out.start_depth_m;
  if (change == 0) return out;
  const double sign = change > 0 ? 1.0 : -1.0;
  // Fraction of the change reached, interpolated at the crossing of a level.
  const auto crossing = [&](double fraction) {
    const double level = fraction * std::abs(change);
    for (std::size_t k = 1; k < trace.size(); ++k) {
      const double a = sign * (trace[k - 1].z_m - out.start_depth_m);
      const double b = sign * (trace[k].z_m - out.start_depth_m);
      if (a < level && b >= level) {
        return trace[k - 1].t_s + (level - a) / (b - a) * (trace[k].t_s - trace[k - 1].t_s);
      }
    }
    return kNaN;
  };
  out.rise_time_s = crossing(0.9) - crossing(0.1);
  double beyond = 0;
  for (const ManoeuvreSample& s : trace) {
    beyond = std::max(beyond, sign * (s.z_m - target_depth_m));
    out.max_pitch_rad = std::max(out.max_pitch_rad, std::abs(s.theta_rad));
  }
  out.overshoot_m = beyond;
  // Settling: the instant after which the depth stays within the band.
  if (std::abs(trace.back().z_m - target_depth_m) <= settle_band_m) {
    std::size_t k = trace.size() - 1;
    while (k > 0 && std::abs(trace[k - 1].z_m - target_depth_m) <= settle_band_m) --k;
    out.settling_time_s = trace[k].t_s;
  }
  return out;
}

}  // namespace auvsim

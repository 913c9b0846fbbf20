#include "auvsim/sim/manoeuvre_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "auvsim/analysis/manoeuvre_figures.hpp"
#include "auvsim/analysis/straight_line_stability.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/model/six_dof_model.hpp"
#include "auvsim/sim/manoeuvre.hpp"
#include "auvsim/sim/six_dof_closed_loop.hpp"

namespace auvsim {

namespace {

constexpr double kTurnDuration_s = 300, kSteadyFrom_s = 240;
constexpr double kZigZagDuration_s = 150;
constexpr double kVerticalZigZag_deg = 10, kVerticalZigZagDuration_s = 100;
/// Spiral rudder angles, from port (δr > 0) down to 0 and mirrored; finer near 0, where a
/// directionally unstable vehicle's hysteresis loop lies.
constexpr std::array kSpiralRudders_deg{20.0, 15.0, 10.0, 7.0, 5.0, 4.0,
                                        3.0,  2.0,  1.5,  1.0, 0.5, 0.0};
constexpr double kSpiralHold_s = 60, kSpiralAverage_s = 20;
/// Every tenth step goes to the CSV traces (and every zig-zag switch instant).
constexpr std::size_t kTraceStride = 10;

nlohmann::json number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
}
nlohmann::json degrees(double rad) { return number(rad_to_deg(rad)); }
std::string cell(double value, int decimals = 2) {
  return std::isfinite(value) ? fmt::format("{:.{}f}", value, decimals) : std::string("-");
}
std::string cell_deg(double rad, int decimals = 2) { return cell(rad_to_deg(rad), decimals); }

/// Every fin angle the report shows is in the command line's convention, the autopilot's (the
/// paper's): a positive rudder turns to starboard, a positive stern plane pitches the nose up,
/// whatever the vehicle file's own signs (Prestero's REMUS-100: δr > 0 turns to port). `signs`
/// take the vehicle's angles to it (autopilot_fin_signs).
std::string trace_csv(const ManoeuvreRun& run, const AutopilotFinSigns& signs) {
  std::string out =
      "t_s,x_m,y_m,z_m,phi_deg,theta_deg,psi_deg,u_mps,v_mps,w_mps,p_degps,q_degps,r_degps,"
      "rudder_deg,stern_deg,heading_rate_degps\n";
  std::size_t next_switch = 0;
  for (std::size_t k = 0; k < run.trace.size(); ++k) {
    const ManoeuvreSample& s = run.trace[k];
    const bool at_switch =
        next_switch < run.switch_times_s.size() && s.t_s == run.switch_times_s[next_switch];
    if (at_switch) ++next_switch;
    if (!at_switch && k % kTraceStride != 0 && k + 1 != run.trace.size()) continue;
    out += fmt::format(
        "{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},"
        "{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n",
        s.t_s, s.x_m, s.y_m, s.z_m, rad_to_deg(s.phi_rad), rad_to_deg(s.theta_rad),
        rad_to_deg(s.psi_rad), s.u_mps, s.v_mps, s.w_mps, rad_to_deg(s.p_radps),
        rad_to_deg(s.q_radps), rad_to_deg(s.r_radps), rad_to_deg(signs.rudder * s.rudder_rad) + 0.0,
        rad_to_deg(signs.stern * s.stern_rad) + 0.0, rad_to_deg(s.heading_rate_radps));
  }
  return out;  // (+ 0.0 above: a sign-flipped zero prints as 0, not −0)
}

nlohmann::json turning_json(const TurningCircleFigures& f, double length_m) {
  return {{"rudder_deg", degrees(f.rudder_rad)},
          {"steady_speed_mps", number(f.steady_speed_mps)},
          {"steady_u_mps", number(f.steady_u_mps)},
          {"steady_v_mps", number(f.steady_v_mps)},
          {"steady_yaw_rate_degps", degrees(f.steady_yaw_rate_radps)},
          {"steady_heading_rate_degps", degrees(f.steady_heading_rate_radps)},
          {"steady_drift_angle_deg", degrees(f.steady_drift_angle_rad)},
          {"steady_bank_angle_deg", degrees(f.steady_bank_angle_rad)},
          {"steady_pitch_angle_deg", degrees(f.steady_pitch_angle_rad)},
          {"turning_radius_m", number(f.turning_radius_m)},
          {"turning_radius_over_length", number(f.turning_radius_m / length_m)},
          {"circle_fit_radius_m", number(f.circle.radius_m)},
          {"circle_fit_rms_residual_m", number(f.circle.rms_residual_m)},
          {"t90_s", number(f.t90_s)},
          {"t180_s", number(f.t180_s)},
          {"advance_m", number(f.advance_m)},
          {"transfer_m", number(f.transfer_m)},
          {"tactical_diameter_m", number(f.tactical_diameter_m)},
          {"max_advance_m", number(f.max_advance_m)}};
}

nlohmann::json zigzag_json(const ZigZagFigures& z, double fin_deg) {
  nlohmann::json overshoots = nlohmann::json::array();
  for (double o : z.overshoot_rad) overshoots.push_back(degrees(o));
  return {{"fin_deg", fin_deg},
          {"switch_angle_deg", degrees(z.switch_angle_rad)},
          {"switch_times_s", z.switch_times_s},
          {"overshoots_deg", overshoots},
          {"initial_turning_time_s", number(z.initial_turning_time_s)},
          {"first_overshoot_deg", degrees(z.first_overshoot_rad)},
          {"second_overshoot_deg", degrees(z.second_overshoot_rad)},
          {"period_s", number(z.period_s)},
          {"late_period_s", number(z.late_period_s)},
          {"late_overshoot_deg", degrees(z.late_overshoot_rad)}};
}

nlohmann::json plane_json(const PlaneStability& plane) {
  nlohmann::json values = nlohmann::json::array();
  for (const auto& value : plane.eigenvalues) values.push_back({value.real(), value.imag()});
  return {{"eigenvalues_per_s", values}, {"stable", plane.stable}};
}

std::string eigenvalue_text(const PlaneStability& plane) {
  std::string out;
  for (const auto& value : plane.eigenvalues) {
    if (!out.empty()) out += ", ";
    out += value.imag() == 0 ? fmt::format("{:.3f}", value.real())
                             : fmt::format("{:.3f}{:+.3f}i", value.real(), value.imag());
  }
  return out + (plane.stable ? " (stable)" : " (unstable)");
}

/// The depth controllers of the manoeuvres holding depth, in table order.
constexpr std::array kDepthHoldingFamilies{ControllerType::bc, ControllerType::smc,
                                           ControllerType::bismc};

/// A controller family's name as a table shows it ("BISMC").
std::string upper_case(std::string_view name) {
  std::string out(name);
  for (char& ch : out) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return out;
}

/// The largest |z − z0| of a trace [m].
double largest_depth_deviation(const ManoeuvreTrace& trace, double z0_m) {
  double largest = 0;
  for (const ManoeuvreSample& sample : trace)
    largest = std::max(largest, std::abs(sample.z_m - z0_m));
  return largest;
}

struct ConditionsRun {
  std::string name;
  ManoeuvreSettings settings;
};

}  // namespace

std::optional<ParameterError> ManoeuvreReportOptions::validate() const {
  for (const std::string& name : conditions) {
    if (name != "reference" && name != "realistic") {
      return ParameterError{"conditions", "'" + name + "' is not one of reference, realistic"};
    }
  }
  if (!(step_s > 0) || !(step_s <= 0.01 + 1e-12) || !std::isfinite(step_s) ||
      std::abs(0.01 / step_s - std::round(0.01 / step_s)) > 1e-9) {
    return ParameterError{"step_s", fmt::format("must divide the 0.01 s control period (0.01, "
                                                "0.005, 0.0025, ...), got {:g} s",
                                                step_s)};
  }
  if (kTurnDuration_s / step_s > kMaxTraceSamples) {
    const double finest = 0.01 / std::floor(0.01 * kMaxTraceSamples / kTurnDuration_s);
    return ParameterError{
        "step_s",
        fmt::format("{:g} s would record {:.3g} samples ({:.3g} GB) in the {:g} s turning circle; "
                    "a trace holds at most {:.3g} samples, so the finest step is {:.3g} s",
                    step_s, kTurnDuration_s / step_s,
                    kTurnDuration_s / step_s * sizeof(ManoeuvreSample) / 1e9, kTurnDuration_s,
                    kMaxTraceSamples, finest)};
  }
  return std::nullopt;
}

namespace {

/// The report; `doing` names the manoeuvre being run, for a divergence's message.
ManoeuvreReport manoeuvre_report(const SixDofVehicle& vehicle, const ManoeuvreReportOptions& o,
                                 std::string& doing) {
  const auto start = [&](std::string manoeuvre) {
    doing = std::move(manoeuvre);
    if (o.on_manoeuvre) o.on_manoeuvre(doing);
  };
  std::vector<ConditionsRun> conditions;
  for (const std::string& name : o.conditions) {
    conditions.push_back({name, name == "reference" ? ManoeuvreSettings::reference()
                                                    : ManoeuvreSettings::realistic()});
  }
  const std::vector<double>& rudders_deg = o.turning_rudders_deg;
  const std::vector<double>& zigzags_deg = o.zigzag_angles_deg;
  const std::string& changes = o.changes_text;
  // The depth gains of the manoeuvres that hold depth with the project's controllers.
  const DepthGainSet& depth_gains = o.depth_gains;
  // One depth controller of the manoeuvres holding depth, with those gains.
  const auto holding = [&depth_gains](ControllerType family) {
    DepthControlConfig depth;
    depth.type = family;
    depth.gains = depth_gains;
    return depth;
  };
  const std::string gains_text = o.depth_gains_file.empty()
                                     ? "the paper's gains"
                                     : fmt::format("the gains of `{}`", o.depth_gains_file);
  const SixDofRigidBody body(vehicle);
  const AutopilotFinSigns signs = autopilot_fin_signs(vehicle);
  // The pitch hold acts on the vehicle's own stern angle, δs_vehicle = 3θ + 2q; shown in the
  // command line's convention.
  const std::string hold = signs.stern < 0 ? "−(3θ + 2q)" : "3θ + 2q";
  const double length = vehicle.body.length_m;
  const double design_speed = ManoeuvreSettings::reference().initial_speed_mps;
  std::vector<std::pair<std::string, std::string>> files;
  std::string md = fmt::format(
      "# Manoeuvres of {}\n\nVehicle file `{}`; L = {} m; start at "
      "u = {} m/s, straight and level; RK4 step {} s.\n",
      vehicle.name, vehicle.source_file, length, design_speed, o.step_s);
  md +=
      "Fin angles as on the command line: δr > 0 turns to starboard, δs > 0 pitches the nose "
      "up, whatever the vehicle file's own signs.\n";
  if (!changes.empty()) md += fmt::format("Changed from the file: {}.\n", changes);
  if (!o.depth_gains_file.empty()) {
    md += fmt::format("Depth gains of the manoeuvres holding depth: those of `{}`.\n",
                      o.depth_gains_file);
  }
  nlohmann::json summary = {{"vehicle", vehicle.name}, {"vehicle_file", vehicle.source_file},
                            {"length_m", length},      {"step_s", o.step_s},
                            {"changes", o.changes},    {"conditions", nlohmann::json::object()}};
  summary["depth_gains_file"] = o.depth_gains_file;

  const StraightLineStability stability = straight_line_stability(body, design_speed);
  summary["straight_line_stability"] = {
      {"speed_mps", design_speed},
      {"horizontal", plane_json(stability.horizontal)},
      {"vertical", plane_json(stability.vertical)},
      {"vertical_with_pitch_hold", plane_json(stability.vertical_with_pitch_hold)}};
  md += fmt::format(
      "\n## Straight-line stability at {} m/s (eigenvalues, 1/s)\n\n"
      "| plane | eigenvalues |\n|---|---|\n| horizontal, fins fixed | {} |\n"
      "| vertical, fins fixed | {} |\n| vertical, pitch hold δs = {} | {} |\n",
      design_speed, eigenvalue_text(stability.horizontal), eigenvalue_text(stability.vertical),
      hold, eigenvalue_text(stability.vertical_with_pitch_hold));

  for (ConditionsRun& c : conditions) {
    c.settings.step_s = o.step_s;
    const std::string dir = c.name + "/";
    // A manoeuvre flown with the depth held by `family`: its trace written as `name` and its
    // figures marked with the controller and the trace's path.
    const auto depth_held = [&](ControllerType family, const std::string& name,
                                const ManoeuvreRun& run, nlohmann::json figures) {
      files.push_back({dir + name, trace_csv(run, signs)});
      figures["depth_controller"] = std::string(to_string(family));
      figures["trace"] = c.name + "/" + name;
      return figures;
    };
    nlohmann::json& entry = summary["conditions"][c.name];
    md += fmt::format("\n## {} conditions\n\n", c.name);
    md += c.settings.actuation == FinActuation::ideal
              ? "Ideal fins (no servo, no limit); pitch hold δs = " + hold +
                    " inside every RK4 stage.\n"
              : fmt::format(
                    "Fin servos T = {} s, limit ±{:g}°; pitch hold δs = {} sampled "
                    "every {} s.\n",
                    vehicle.servo.time_constant_s, rad_to_deg(vehicle.servo.max_angle_rad), hold,
                    c.settings.control_period_s);

    // Turning circles to starboard (δr > 0; port turns are their exact mirror images), the
    // vehicle's own angle signs.rudder · δr.
    md += fmt::format(
        "\n### Turning circles (starboard, steady values over {:g}–{:g} s)\n\n"
        "| δr commanded [°] | δr acting [°] | U [m/s] | β [°] | r [°/s] | ψ̇ [°/s] | φ [°] | R [m] "
        "| R/L | R fit [m] | t90 "
        "[s] | t180 [s] | advance [m] | transfer [m] | tactical diameter [m] | max advance [m] "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
        kSteadyFrom_s, kTurnDuration_s);
    entry["turning_circles"] = nlohmann::json::array();
    for (double rudder : rudders_deg) {
      start(fmt::format("turning circle, rudder {:g}°, {} conditions", rudder, c.name));
      const ManoeuvreRun run = run_turning_circle(body, signs.rudder * deg_to_rad(std::abs(rudder)),
                                                  kTurnDuration_s, c.settings);
      TurningCircleFigures f = turning_circle_figures(run.trace, kSteadyFrom_s, kTurnDuration_s);
      f.rudder_rad = deg_to_rad(std::abs(rudder));  // commanded (a servo starts at 0)
      const double acting_rad = signs.rudder * run.trace.back().rudder_rad;
      const std::string name = fmt::format("turn_{:g}deg.csv", std::abs(rudder));
      files.push_back({dir + name, trace_csv(run, signs)});
      nlohmann::json figures = turning_json(f, length);
      figures["trace"] = c.name + "/" + name;
      figures["acting_rudder_deg"] = degrees(acting_rad);
      entry["turning_circles"].push_back(figures);
      md += fmt::format(
          "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | "
          "{} | {} |\n",
          cell_deg(f.rudder_rad, 1), cell_deg(acting_rad, 1), cell(f.steady_speed_mps, 3),
          cell_deg(f.steady_drift_angle_rad), cell_deg(f.steady_yaw_rate_radps),
          cell_deg(f.steady_heading_rate_radps), cell_deg(f.steady_bank_angle_rad),
          cell(f.turning_radius_m), cell(f.turning_radius_m / length), cell(f.circle.radius_m),
          cell(f.t90_s), cell(f.t180_s), cell(f.advance_m), cell(f.transfer_m),
          cell(f.tactical_diameter_m), cell(f.max_advance_m));
    }

    if (c.settings.actuation == FinActuation::servo) {
      // The same turns flown through the Simulator, the depth held by the project's depth
      // controllers instead of the pitch hold (sim/six_dof_closed_loop.hpp).
      md += fmt::format(
          "\n### Turning circles with the depth held by the project's controllers (Simulator, "
          "autopilot at 100 Hz, {} on the vehicle's 5-DOF view; θ range over "
          "{:g}–{:g} s)\n\n",
          gains_text, kSteadyFrom_s, kTurnDuration_s);
      md += markdown_table_header({"depth controller", "δr commanded [°]", "δr acting [°]",
                                   "U [m/s]", "r [°/s]", "φ [°]", "R [m]", "tactical diameter [m]",
                                   "largest \\|z − z₀\\| [m]", "θ min [°]", "θ max [°]"});
      entry["turning_circles_depth_held"] = nlohmann::json::array();
      for (const ControllerType family : kDepthHoldingFamilies) {
        for (double rudder : rudders_deg) {
          const DepthControlConfig depth = holding(family);
          start(fmt::format("turning circle, rudder {:g}°, depth held by {}, {} conditions", rudder,
                            family.name(), c.name));
          const ManoeuvreRun run =
              run_turning_circle_holding_depth(vehicle, signs.rudder * deg_to_rad(std::abs(rudder)),
                                               kTurnDuration_s, depth, c.settings);
          TurningCircleFigures f =
              turning_circle_figures(run.trace, kSteadyFrom_s, kTurnDuration_s);
          f.rudder_rad = deg_to_rad(std::abs(rudder));
          const double acting_rad = signs.rudder * run.trace.back().rudder_rad;
          const double depth_error = largest_depth_deviation(run.trace, c.settings.initial_depth_m);
          double pitch_min = 0, pitch_max = 0;
          bool first = true;
          for (const ManoeuvreSample& sample : run.trace) {
            if (sample.t_s < kSteadyFrom_s) continue;
            pitch_min = first ? sample.theta_rad : std::min(pitch_min, sample.theta_rad);
            pitch_max = first ? sample.theta_rad : std::max(pitch_max, sample.theta_rad);
            first = false;
          }
          const std::string name =
              fmt::format("turn_{:g}deg_depth_{}.csv", std::abs(rudder), to_string(family));
          nlohmann::json figures = depth_held(family, name, run, turning_json(f, length));
          figures["acting_rudder_deg"] = degrees(acting_rad);
          figures["largest_depth_deviation_m"] = number(depth_error);
          figures["steady_pitch_min_deg"] = degrees(pitch_min);
          figures["steady_pitch_max_deg"] = degrees(pitch_max);
          entry["turning_circles_depth_held"].push_back(figures);
          const std::string label = upper_case(to_string(family));
          md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", label,
                            cell_deg(f.rudder_rad, 1), cell_deg(acting_rad, 1),
                            cell(f.steady_speed_mps, 3), cell_deg(f.steady_yaw_rate_radps),
                            cell_deg(f.steady_bank_angle_rad), cell(f.turning_radius_m),
                            cell(f.tactical_diameter_m), cell(depth_error, 3), cell_deg(pitch_min),
                            cell_deg(pitch_max));
        }
      }
    }

    // Zig-zags.
    md +=
        "\n### Zig-zags (first rudder to starboard; switch instants located exactly)\n\n"
        "| test | t1 [s] | 1st overshoot [°] | 2nd overshoot [°] | period t3 − t1 [s] | late "
        "period [s] | late overshoot [°] |\n|---|---|---|---|---|---|---|\n";
    entry["zigzags"] = nlohmann::json::array();
    const auto add_zigzag = [&](double fin_deg, ZigZagPlane plane, double duration_s,
                                const std::string& label, const std::string& file) {
      const double angle = deg_to_rad(fin_deg);
      start(label + ", " + c.name + " conditions");
      const ManoeuvreRun run = run_zigzag(body, angle, angle, plane, duration_s, c.settings);
      const ZigZagFigures z = zigzag_figures(run.trace, run.switch_times_s, angle, plane);
      files.push_back({dir + file, trace_csv(run, signs)});
      nlohmann::json figures = zigzag_json(z, fin_deg);
      figures["plane"] = plane == ZigZagPlane::horizontal ? "horizontal" : "vertical";
      figures["trace"] = c.name + "/" + file;
      entry["zigzags"].push_back(figures);
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", label,
                        cell(z.initial_turning_time_s), cell_deg(z.first_overshoot_rad),
                        cell_deg(z.second_overshoot_rad), cell(z.period_s), cell(z.late_period_s),
                        cell_deg(z.late_overshoot_rad));
    };
    for (double fin : zigzags_deg) {
      const double a = std::abs(fin);
      const bool limited = c.settings.actuation == FinActuation::servo &&
                           deg_to_rad(a) > vehicle.servo.rudder_limit_rad();
      add_zigzag(a, ZigZagPlane::horizontal, kZigZagDuration_s,
                 fmt::format("horizontal {:g}/{:g}{}", a, a,
                             limited ? fmt::format(" (rudder held at its ±{:g}° limit)",
                                                   rad_to_deg(vehicle.servo.rudder_limit_rad()))
                                     : std::string()),
                 fmt::format("zigzag_{:g}.csv", a));
    }
    add_zigzag(kVerticalZigZag_deg, ZigZagPlane::vertical, kVerticalZigZagDuration_s,
               fmt::format("vertical {:g}/{:g} (stern planes, θ)", kVerticalZigZag_deg,
                           kVerticalZigZag_deg),
               fmt::format("vertical_zigzag_{:g}.csv", kVerticalZigZag_deg));

    if (c.settings.actuation == FinActuation::servo) {
      // The horizontal zig-zags through the Simulator, the depth held by the project's
      // controllers, the rudder reversed on the autopilot's tick (sim/six_dof_closed_loop.hpp).
      md += fmt::format(
          "\n### Horizontal zig-zags with the depth held by the project's controllers "
          "(Simulator, autopilot at 100 Hz, {}; the rudder reversed on the first tick at or "
          "beyond the switch angle)\n\n",
          gains_text);
      md += markdown_table_header({"depth controller", "test", "t1 [s]", "1st overshoot [°]",
                                   "2nd overshoot [°]", "period t3 − t1 [s]", "late overshoot [°]",
                                   "largest \\|z − z₀\\| [m]"});
      entry["zigzags_depth_held"] = nlohmann::json::array();
      for (const ControllerType family : kDepthHoldingFamilies) {
        for (double fin : zigzags_deg) {
          const double a = std::abs(fin);
          const DepthControlConfig depth = holding(family);
          start(fmt::format("zig-zag {:g}/{:g}, depth held by {}, {} conditions", a, a,
                            family.name(), c.name));
          const ManoeuvreRun run = run_zigzag_holding_depth(vehicle, deg_to_rad(a), deg_to_rad(a),
                                                            kZigZagDuration_s, depth, c.settings);
          const ZigZagFigures z =
              zigzag_figures(run.trace, run.switch_times_s, deg_to_rad(a), ZigZagPlane::horizontal);
          const double depth_error = largest_depth_deviation(run.trace, c.settings.initial_depth_m);
          const std::string name = fmt::format("zigzag_{:g}_depth_{}.csv", a, to_string(family));
          nlohmann::json figures = depth_held(family, name, run, zigzag_json(z, a));
          figures["plane"] = "horizontal";
          figures["largest_depth_deviation_m"] = number(depth_error);
          entry["zigzags_depth_held"].push_back(figures);
          const std::string label = upper_case(to_string(family));
          md += fmt::format("| {} | {:g}/{:g} | {} | {} | {} | {} | {} | {} |\n", label, a, a,
                            cell(z.initial_turning_time_s), cell_deg(z.first_overshoot_rad),
                            cell_deg(z.second_overshoot_rad), cell(z.period_s),
                            cell_deg(z.late_overshoot_rad), cell(depth_error, 3));
        }
      }
    }

    // Depth change.
    const DepthChangeSettings depth;
    start("depth change, " + c.name + " conditions");
    const ManoeuvreRun dive = run_depth_change(body, depth, c.settings);
    const DepthChangeFigures d = depth_change_figures(dive.trace, depth.target_depth_m);
    files.push_back({dir + "depth_change.csv", trace_csv(dive, signs)});
    entry["depth_change"] = {{"start_depth_m", d.start_depth_m},
                             {"target_depth_m", d.target_depth_m},
                             {"depth_gain_rad_per_m", depth.depth_gain_rad_per_m},
                             {"max_commanded_pitch_deg", degrees(depth.max_pitch_rad)},
                             {"rise_time_s", number(d.rise_time_s)},
                             {"overshoot_m", number(d.overshoot_m)},
                             {"settling_time_s", number(d.settling_time_s)},
                             {"max_pitch_deg", degrees(d.max_pitch_rad)},
                             {"trace", c.name + "/depth_change.csv"}};
    md += fmt::format(
        "\n### Depth change {:g} → {:g} m (θ_c = −{:g} (z_target − z), |θ_c| ≤ {:g}°)\n\n"
        "| rise time 10–90 % [s] | overshoot [m] | settling ±0.05 m [s] | max pitch [°] |\n"
        "|---|---|---|---|\n| {} | {} | {} | {} |\n",
        d.start_depth_m, d.target_depth_m, depth.depth_gain_rad_per_m,
        rad_to_deg(depth.max_pitch_rad), cell(d.rise_time_s), cell(d.overshoot_m, 3),
        cell(d.settling_time_s), cell_deg(d.max_pitch_rad));

    // Spiral: +max down to −max and back (the command line's convention: +max turns to
    // starboard), the state carried from hold to hold; run at the vehicle's own angles.
    std::vector<double> rudders;  // +20° … 0 … −20° … 0 … +20°
    for (double d : kSpiralRudders_deg) rudders.push_back(deg_to_rad(d));
    for (auto it = kSpiralRudders_deg.rbegin() + 1; it != kSpiralRudders_deg.rend(); ++it) {
      rudders.push_back(-deg_to_rad(*it));
    }
    for (auto it = kSpiralRudders_deg.begin() + 1; it != kSpiralRudders_deg.end(); ++it) {
      rudders.push_back(-deg_to_rad(*it));
    }
    for (auto it = kSpiralRudders_deg.rbegin() + 1; it != kSpiralRudders_deg.rend(); ++it) {
      rudders.push_back(deg_to_rad(*it));
    }
    const int steps = static_cast<int>(2 * (kSpiralRudders_deg.size() - 1));  // index of −20°
    std::vector<double> vehicle_rudders;
    for (double d : rudders) vehicle_rudders.push_back(signs.rudder * d);
    start("spiral, " + c.name + " conditions");
    std::vector<SpiralPoint> spiral =
        run_spiral(body, vehicle_rudders, kSpiralHold_s, kSpiralAverage_s, c.settings);
    for (SpiralPoint& p : spiral) p.rudder_rad = signs.rudder * p.rudder_rad + 0.0;
    std::string spiral_csv = "order,direction,rudder_deg,yaw_rate_degps,heading_rate_degps\n";
    nlohmann::json points = nlohmann::json::array();
    md += fmt::format(
        "\n### Spiral ({:g} s per rudder angle, rates over its last {:g} s)\n\n"
        "| δr [°] | r, δr decreasing [°/s] | r, δr increasing [°/s] |\n"
        "|---|---|---|\n",
        kSpiralHold_s, kSpiralAverage_s);
    for (std::size_t k = 0; k < spiral.size(); ++k) {
      const char* direction = static_cast<int>(k) <= steps ? "decreasing" : "increasing";
      spiral_csv += fmt::format(
          "{},{},{:.3f},{:.6f},{:.6f}\n", k, direction, rad_to_deg(spiral[k].rudder_rad),
          rad_to_deg(spiral[k].yaw_rate_radps), rad_to_deg(spiral[k].heading_rate_radps));
      points.push_back(
          {{"rudder_deg", std::round(rad_to_deg(spiral[k].rudder_rad) * 1e9) / 1e9 + 0.0},
           {"direction", direction},
           {"yaw_rate_degps", rad_to_deg(spiral[k].yaw_rate_radps)},
           {"heading_rate_degps", rad_to_deg(spiral[k].heading_rate_radps)}});
    }
    for (int k = 0; k <= steps; ++k) {
      const auto back = static_cast<std::size_t>(2 * steps - k);
      md += fmt::format(
          "| {} | {} | {} |\n", cell_deg(spiral[k].rudder_rad, 1),
          cell_deg(spiral[k].yaw_rate_radps),
          k == steps ? std::string("(turning point)") : cell_deg(spiral[back].yaw_rate_radps));
    }
    files.push_back({dir + "spiral.csv", spiral_csv});
    entry["spiral"] = {{"hold_s", kSpiralHold_s},
                       {"average_s", kSpiralAverage_s},
                       {"points", points},
                       {"table", c.name + "/spiral.csv"}};

    if (c.settings.actuation == FinActuation::servo) {
      // The same sweep in one Simulator run per depth controller, the rudder scheduled on the
      // autopilot (sim/six_dof_closed_loop.hpp).
      std::vector<std::vector<SpiralPoint>> held;
      std::vector<double> deviations;
      entry["spiral_depth_held"] = nlohmann::json::array();
      for (const ControllerType family : kDepthHoldingFamilies) {
        const DepthControlConfig depth = holding(family);
        double deviation = 0;
        start(fmt::format("spiral, depth held by {}, {} conditions", family.name(), c.name));
        held.push_back(run_spiral_holding_depth(vehicle, vehicle_rudders, kSpiralHold_s,
                                                kSpiralAverage_s, depth, c.settings, deviation));
        for (SpiralPoint& p : held.back()) p.rudder_rad = signs.rudder * p.rudder_rad + 0.0;
        deviations.push_back(deviation);
        nlohmann::json family_points = nlohmann::json::array();
        for (std::size_t k = 0; k < held.back().size(); ++k) {
          family_points.push_back(
              {{"rudder_deg", std::round(rad_to_deg(held.back()[k].rudder_rad) * 1e9) / 1e9 + 0.0},
               {"direction", static_cast<int>(k) <= steps ? "decreasing" : "increasing"},
               {"yaw_rate_degps", rad_to_deg(held.back()[k].yaw_rate_radps)},
               {"heading_rate_degps", rad_to_deg(held.back()[k].heading_rate_radps)}});
        }
        entry["spiral_depth_held"].push_back({{"depth_controller", std::string(to_string(family))},
                                              {"largest_depth_deviation_m", number(deviation)},
                                              {"points", family_points}});
      }
      md += fmt::format(
          "\n### Spiral with the depth held by the project's controllers (Simulator, {}; r "
          "[°/s], δr decreasing / increasing)\n\n"
          "| δr [°] | BC ↓ | BC ↑ | SMC ↓ | SMC ↑ | BISMC ↓ | BISMC ↑ |\n"
          "|---|---|---|---|---|---|---|\n",
          gains_text);
      for (int k = 0; k <= steps; ++k) {
        const auto back = static_cast<std::size_t>(2 * steps - k);
        md += fmt::format("| {} |", cell_deg(held[0][k].rudder_rad, 1));
        for (const std::vector<SpiralPoint>& points : held) {
          md += fmt::format(" {} | {} |", cell_deg(points[k].yaw_rate_radps),
                            k == steps ? std::string("—") : cell_deg(points[back].yaw_rate_radps));
        }
        md += "\n";
      }
      md += fmt::format("\nLargest |z − z₀| over the sweep: BC {} m, SMC {} m, BISMC {} m.\n",
                        cell(deviations[0], 3), cell(deviations[1], 3), cell(deviations[2], 3));
    }
  }

  return {std::move(summary), std::move(md), std::move(files)};
}

}  // namespace

ManoeuvreReport run_manoeuvre_report(const SixDofVehicle& vehicle,
                                     const ManoeuvreReportOptions& o) {
  throw_if_invalid(o.validate());
  std::string doing;
  try {
    return manoeuvre_report(vehicle, o, doing);
  } catch (const SimulationError& error) {
    // Named as run names its scenario: the vehicle file (or the vehicle) and the manoeuvre.
    const std::string vehicle_text =
        vehicle.source_file.empty() ? "vehicle '" + vehicle.name + "'" : vehicle.source_file;
    throw error.in_file(vehicle_text + " (" + doing + ")");
  }
}

}  // namespace auvsim

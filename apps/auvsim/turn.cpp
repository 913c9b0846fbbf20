// auvsim turn --rudder 10,20,30: the turning test (paper Sec. 4.2, Fig. 8).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/io/outputs.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/io/vehicle_file.hpp"
#include "auvsim/sim/turning_test.hpp"
#include "command.hpp"

namespace auvsim::cli {

namespace {

/// Every tenth control tick goes to the turning trace CSVs (the figure needs no more).
constexpr std::size_t kTurnTraceStride = 10;

std::string format_number(double value) {
  return std::isfinite(value) ? fmt::format("{:.2f}", value) : std::string("-");
}

nlohmann::json measures_json(const TurningMeasures& m, double length_m) {
  const auto number = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  return {{"rudder_deg", m.rudder_deg},
          {"steady_turn_rate_degps", number(m.steady_turn_rate_degps)},
          {"turning_radius_m", number(m.turning_radius_m)},
          {"tactical_diameter_m", number(m.tactical_diameter_m)},
          {"advance_m", number(m.advance_m)},
          {"transfer_m", number(m.transfer_m)},
          {"length_m", length_m}};
}

}  // namespace

std::vector<double> parse_angle_list(const std::string& text, const std::string& option) {
  std::vector<double> angles;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(value)) {
      throw InputError("command line", 0, option,
                       "'" + item + "' is not a number; expected a list like 10,20,30 (degrees)");
    }
    if (std::abs(value) >= 90 || value == 0) {
      throw InputError("command line", 0, option,
                       fmt::format("angles must be non-zero and within ±90°, got {:g}", value));
    }
    // Outputs are named by the angle as {:g} writes it (turn_10deg.csv): two entries that
    // write alike would be one run twice, or one file written twice.
    for (double earlier : angles) {
      if (fmt::format("{:g}", earlier) == fmt::format("{:g}", value)) {
        throw InputError("command line", 0, option,
                         fmt::format("{:g}° is listed twice{}; list each angle once", value,
                                     earlier == value ? "" : fmt::format(" (as {:g})", earlier)));
      }
    }
    angles.push_back(value);
  }
  if (angles.empty()) throw InputError("command line", 0, option, "give at least one angle");
  return angles;
}

int turn_command(const TurnOptions& o) {
  const std::filesystem::path out_dir(o.out_dir);
  check_output_folder("--out", o.out_dir, {"turn_summary.json"});
  const std::vector<double> angles = parse_angle_list(o.rudder, "--rudder");
  Scenario scenario = load_scenario(o.scenario_path);
  if (!o.vehicle_path.empty()) {
    scenario.vehicle = load_vehicle(o.vehicle_path);
    validate_scenario(scenario);
  }
  const double max_deg = rad_to_deg(scenario.vehicle.servo.max_angle_rad);
  for (double angle : angles) {
    if (std::abs(angle) > max_deg * (1 + kRelativeTolerance)) {
      throw InputError("command line", 0, "--rudder",
                       fmt::format("{:g}° exceeds the vehicle's servo.max_angle_deg ({:g}°, in {})",
                                   angle, max_deg, scenario.vehicle.source_file));
    }
  }
  const double length = scenario.vehicle.body.length_m;
  nlohmann::json summary = {{"vehicle", scenario.vehicle.name},
                            {"vehicle_file", scenario.vehicle.source_file},
                            {"length_m", length},
                            {"speed_mps_initial", scenario.initial.u_r_mps},
                            {"propeller_rpm", scenario.propeller_rpm},
                            {"runs", nlohmann::json::array()}};
  fmt::print("Turning test, {} (L = {} m), {} rpm, {} s per run\n", scenario.vehicle.name, length,
             scenario.propeller_rpm, scenario.timing.duration_s);
  fmt::print("{:>8} {:>12} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "rudder", "rate", "radius",
             "radius/L", "tactical", "advance", "transfer");
  fmt::print("{:>8} {:>12} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "[deg]", "[deg/s]", "[m]", "[-]",
             "diam [m]", "[m]", "[m]");
  std::vector<OutputFile> files;
  for (double angle : angles) {
    const TurningRun run = run_turning_test(scenario, angle);  // a divergence names the file
    const TurningMeasures& m = run.measures;
    fmt::print("{:>8.1f} {:>12} {:>10} {:>10} {:>10} {:>10} {:>10}\n", angle,
               format_number(m.steady_turn_rate_degps), format_number(m.turning_radius_m),
               format_number(m.turning_radius_m / length), format_number(m.tactical_diameter_m),
               format_number(m.advance_m), format_number(m.transfer_m));
    const std::string name = fmt::format("turn_{:g}deg.csv", angle);
    files.push_back({(out_dir / name).string(), trace_to_csv(run.result.trace, kTurnTraceStride)});
    nlohmann::json entry = measures_json(m, length);
    entry["trace"] = name;
    summary["runs"].push_back(entry);
  }
  const std::size_t traces = files.size();
  files.push_back({(out_dir / "turn_summary.json").string(), summary.dump(2) + "\n"});
  write_files_together(files);  // the traces and their summary, or none
  fmt::print("wrote {} and {}\n", counted(traces, "trace"), files.back().path);
  return 0;
}

}  // namespace auvsim::cli

// auvsim: the command line. Thin: it parses arguments, calls the library and reports.
// Exit status: 0 success, 1 other failure, 2 bad input (file, key, value), 3 a run that
// diverged or left the physical bounds.
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "auvsim/calibration.hpp"
#include "auvsim/error.hpp"
#include "auvsim/output.hpp"
#include "auvsim/reproduce.hpp"
#include "auvsim/scenario.hpp"
#include "auvsim/simulation.hpp"
#include "auvsim/turning.hpp"
#include "auvsim/util.hpp"

namespace {

namespace fs = std::filesystem;
using namespace auvsim;

constexpr int kExitInput = 2;
constexpr int kExitSimulation = 3;

std::string data_path(const std::string& relative) {
  // Prefer the working directory (a checkout), then the source tree the binary was built from.
  if (fs::exists(relative)) return relative;
  return (fs::path(AUVSIM_SOURCE_DIR) / relative).string();
}

std::vector<double> parse_angle_list(const std::string& text) {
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
      throw InputError("command line", 0, "--rudder",
                       "'" + item + "' is not a number; expected a list like 10,20,30 (degrees)");
    }
    if (std::abs(value) >= 90 || value == 0) {
      throw InputError("command line", 0, "--rudder", "angles must be non-zero and within ±90°");
    }
    angles.push_back(value);
  }
  if (angles.empty()) throw InputError("command line", 0, "--rudder", "give at least one angle");
  return angles;
}

std::string format_number(double value, int precision = 2) {
  return std::isfinite(value) ? fmt::format("{:.{}f}", value, precision) : std::string("-");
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

// Holds off SIGINT, SIGTERM, SIGHUP and SIGQUIT while outputs are written, so an interrupted
// command leaves neither a `.partial` file nor a trace without its summary; a signal that
// arrives meanwhile takes effect as soon as the files are in place.
class DeferSignals {
 public:
  DeferSignals() {
    sigset_t set;
    sigemptyset(&set);
    for (int signal : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&set, signal);
    pthread_sigmask(SIG_BLOCK, &set, &previous_);
  }
  ~DeferSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  DeferSignals(const DeferSignals&) = delete;
  DeferSignals& operator=(const DeferSignals&) = delete;

 private:
  sigset_t previous_;
};

int command_run(const std::string& scenario_path, const std::string& out_dir) {
  const Scenario scenario = load_scenario(scenario_path);
  const auto start = std::chrono::steady_clock::now();
  const SimulationResult result = simulate(scenario);
  const double elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  {
    const DeferSignals defer;
    write_run_outputs(out_dir, scenario, result);
  }
  const RunMetrics& m = result.metrics;
  fmt::print("{}: {} s simulated in {:.1f} ms ({} samples), heading {} / depth {}\n", scenario.name,
             scenario.timing.duration_s, elapsed_ms, result.trace.size(),
             scenario.heading_controller.type, scenario.depth_controller.type);
  fmt::print("  heading  IAE {:.2f} deg·s  AVE {:.3f} deg  ITAE {:.4g} deg·s²  ASSE {:.3f} deg\n",
             m.heading_deg.IAE, m.heading_deg.AVE, m.heading_deg.ITAE, m.heading_deg.ASSE);
  fmt::print("  depth    IAE {:.2f} m·s    AVE {:.3f} m    ITAE {:.4g} m·s²    ASSE {:.3f} m\n",
             m.depth_m.IAE, m.depth_m.AVE, m.depth_m.ITAE, m.depth_m.ASSE);
  fmt::print("  wrote {}/trace.csv and {}/summary.json\n", out_dir, out_dir);
  return 0;
}

int command_turn(const std::string& rudder_list, const std::string& vehicle_path,
                 const std::string& scenario_path, const std::string& out_dir) {
  const std::vector<double> angles = parse_angle_list(rudder_list);
  Scenario scenario = load_scenario(scenario_path);
  if (!vehicle_path.empty()) {
    scenario.vehicle = load_vehicle(vehicle_path);
    validate_scenario(scenario);
  }
  const double max_deg = rad_to_deg(scenario.vehicle.servo.max_angle_rad);
  for (double angle : angles) {
    if (std::abs(angle) > max_deg * (1 + 1e-9)) {
      throw InputError("command line", 0, "--rudder",
                       fmt::format("{:g}° exceeds the vehicle's servo.max_angle_deg ({:g}°, in {})",
                                   angle, max_deg, scenario.vehicle.source_file));
    }
  }
  const double length = scenario.vehicle.length_m;
  nlohmann::json summary = {{"vehicle", scenario.vehicle.name},
                            {"vehicle_file", scenario.vehicle.source_file},
                            {"length_m", length},
                            {"speed_mps_initial", scenario.initial_state[kUr]},
                            {"propeller_rpm", scenario.propeller_rpm},
                            {"runs", nlohmann::json::array()}};
  fmt::print("Turning test, {} (L = {} m), {} rpm, {} s per run\n", scenario.vehicle.name, length,
             scenario.propeller_rpm, scenario.timing.duration_s);
  fmt::print("{:>8} {:>12} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "rudder", "rate", "radius",
             "radius/L", "tactical", "advance", "transfer");
  fmt::print("{:>8} {:>12} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "[deg]", "[deg/s]", "[m]", "[-]",
             "diam [m]", "[m]", "[m]");
  std::vector<std::pair<std::string, std::string>> files;
  for (double angle : angles) {
    const TurningRun run = run_turning_test(scenario, angle);
    const TurningMeasures& m = run.measures;
    fmt::print("{:>8.1f} {:>12} {:>10} {:>10} {:>10} {:>10} {:>10}\n", angle,
               format_number(m.steady_turn_rate_degps), format_number(m.turning_radius_m),
               format_number(m.turning_radius_m / length), format_number(m.tactical_diameter_m),
               format_number(m.advance_m), format_number(m.transfer_m));
    const std::string name = fmt::format("turn_{:g}deg.csv", angle);
    files.emplace_back(name, trace_to_csv(run.result.trace, 10));
    nlohmann::json entry = measures_json(m, length);
    entry["trace"] = name;
    summary["runs"].push_back(entry);
  }
  {
    const DeferSignals defer;
    for (const auto& [name, content] : files) write_file_atomically(out_dir + "/" + name, content);
    write_file_atomically(out_dir + "/turn_summary.json", summary.dump(2) + "\n");
  }
  fmt::print("wrote {} traces and {}/turn_summary.json\n", files.size(), out_dir);
  return 0;
}

int command_validate(const std::string& path) {
  // A scenario names a vehicle; a vehicle file has a [body] table and no "vehicle" key.
  std::string text;
  if (fs::is_regular_file(path)) {  // else the loader says what is wrong (missing, a folder)
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const bool is_vehicle =
      text.find("[body]") != std::string::npos && text.find("\nvehicle") == std::string::npos;
  if (is_vehicle) {
    const Vehicle vehicle = load_vehicle(path);
    fmt::print("{}: valid vehicle '{}'\n", path, vehicle.name);
  } else {
    const Scenario scenario = load_scenario(path);
    fmt::print("{}: valid scenario '{}' (vehicle '{}', current '{}', heading '{}', depth '{}')\n",
               path, scenario.name, scenario.vehicle.name, to_string(scenario.current.model),
               scenario.heading_controller.type, scenario.depth_controller.type);
  }
  return 0;
}

int command_plot(const std::string& results_dir, const std::string& only) {
  const std::string script = data_path("tools/auvsim_plot.py");
  std::string command = "/usr/bin/python3 '" + script + "' '" + results_dir + "'";
  if (!only.empty()) command += " --only '" + only + "'";
  std::fflush(stdout);  // keep our lines ahead of the child's
  const int status = std::system(command.c_str());
  if (status == -1) return 1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "auvsim: simulate and control underactuated AUVs in ocean currents.\n"
      "Units: SI; angles in files and on the command line in degrees; NED frame (z down)."};
  app.set_version_flag("--version", std::string("auvsim ") + AUVSIM_VERSION);
  app.require_subcommand(1);

  std::string scenario_path, out_dir = "results/run";
  CLI::App* run =
      app.add_subcommand("run", "Run one scenario file; write trace.csv and summary.json");
  run->add_option("scenario", scenario_path, "Scenario TOML file (see data/scenarios/)")
      ->required();
  run->add_option("--out", out_dir, "Output folder")->capture_default_str();

  std::string rudder = "10,20,30", vehicle_path,
              turn_scenario = data_path("data/scenarios/turning.toml"), turn_out = "results/turn";
  CLI::App* turn = app.add_subcommand("turn", "Turning test (paper Sec. 4.2, Fig. 8)");
  turn->add_option("--rudder", rudder, "Comma-separated rudder angles [deg]")
      ->capture_default_str();
  turn->add_option("--vehicle", vehicle_path, "Vehicle TOML file (default: the scenario's)");
  turn->add_option("--scenario", turn_scenario, "Turning scenario file")->capture_default_str();
  turn->add_option("--out", turn_out, "Output folder")->capture_default_str();

  std::string validate_path;
  CLI::App* validate = app.add_subcommand("validate", "Check a scenario or vehicle file");
  validate->add_option("file", validate_path, "TOML file")->required();

  ReproduceOptions reproduce_options;
  reproduce_options.scenario_dir = data_path("data/scenarios");
  reproduce_options.paper_tables = data_path("data/paper/paper_tables.json");
  reproduce_options.out_dir = "results";
  std::string report_path = "docs/reproduction.md";
  bool no_plots = false, no_turn = false;
  CLI::App* reproduce = app.add_subcommand(
      "reproduce", "Run the paper's Cases 1-4 x {BC, SMC, BISMC}, the turning test and figures");
  reproduce->add_option("--out", reproduce_options.out_dir, "Results folder")
      ->capture_default_str();
  reproduce->add_option("--scenarios", reproduce_options.scenario_dir, "Folder of case1..4.toml")
      ->capture_default_str();
  reproduce->add_option("--profile-dir", reproduce_options.profile_dir,
                        "Folder of profile files (default: data/profiles beside the scenarios)");
  std::string profile_list = "paper-literal,calibrated";
  reproduce
      ->add_option("--profile", profile_list,
                   "Comma-separated parameter profiles (data/profiles/); the first is the main one")
      ->capture_default_str();
  reproduce
      ->add_option("--report", report_path,
                   "Where to write the generated reproduction report ('' for none)")
      ->capture_default_str();
  reproduce->add_flag("--no-plots", no_plots, "Skip the figures");
  reproduce->add_flag("--no-turn", no_turn, "Skip the turning test (and so Fig. 8)");

  ReproduceOptions calibrate_options = reproduce_options;
  calibrate_options.out_dir = "results/calibration";
  calibrate_options.profile = "paper-literal";
  CalibrationGrid grid;
  CLI::App* calibrate = app.add_subcommand(
      "calibrate", "Grid search over what the paper leaves out, scored against Tables 4-5");
  calibrate->add_option("--out", calibrate_options.out_dir, "Folder for calibration.csv")
      ->capture_default_str();
  calibrate->add_option("--base-profile", calibrate_options.profile, "Profile the grid starts from")
      ->capture_default_str();
  calibrate
      ->add_option("--prefilter", grid.heading_prefilter_s,
                   "Heading reference prefilter time constants [s]")
      ->delimiter(',');
  calibrate->add_option("--rudder-scale", grid.rudder_area_scale, "Rudder area scales [-]")
      ->delimiter(',');
  calibrate->add_option("--elevator-scale", grid.elevator_area_scale, "Elevator area scales [-]")
      ->delimiter(',');
  calibrate
      ->add_option("--theta-limit", grid.theta_limit_deg,
                   "Pitch reference limits of the depth controllers [deg]")
      ->delimiter(',');

  std::string plot_dir, plot_only;
  CLI::App* plot = app.add_subcommand("plot", "Regenerate the figures from a results folder");
  plot->add_option("results", plot_dir, "Results folder written by reproduce")->required();
  plot->add_option("--only", plot_only, "Comma-separated figure names");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : kExitInput;
  }

  try {
    if (*run) return command_run(scenario_path, out_dir);
    if (*turn) return command_turn(rudder, vehicle_path, turn_scenario, turn_out);
    if (*validate) return command_validate(validate_path);
    if (*plot) return command_plot(plot_dir, plot_only);
    if (*calibrate) {
      const Profile base = load_profile(profile_file(calibrate_options));
      const auto start = std::chrono::steady_clock::now();
      fmt::print("calibration grid: {} x {} x {} x {} points, 12 runs each\n",
                 grid.heading_prefilter_s.size(), grid.rudder_area_scale.size(),
                 grid.elevator_area_scale.size(), grid.theta_limit_deg.size());
      std::fflush(stdout);
      calibrate_options.progress = [](const std::string& line) {
        fmt::print("{}\n", line);
        std::fflush(stdout);
      };
      const std::vector<CalibrationPoint> points = run_calibration(calibrate_options, base, grid);
      const std::string csv = calibration_to_csv(points);
      write_file_atomically(calibrate_options.out_dir + "/calibration.csv", csv);
      fmt::print(
          "{} points in {:.1f} s; best five (score = RMS of log(ours/paper), IAE and ITAE):\n",
          points.size(),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      std::istringstream lines(csv);
      std::string line;
      for (int k = 0; k < 6 && std::getline(lines, line); ++k) fmt::print("  {}\n", line);
      fmt::print("wrote {}/calibration.csv\n", calibrate_options.out_dir);
      return 0;
    }
    if (*reproduce) {
      // The first profile is the main one (traces, turning test, figures in --out); the others
      // are reported beside it, their traces under --out/profiles/<name>.
      std::vector<std::string> profiles;
      std::stringstream list(profile_list);
      for (std::string name; std::getline(list, name, ',');) {
        if (!name.empty()) profiles.push_back(name);
      }
      if (profiles.empty()) throw InputError("", 0, "--profile", "give at least one profile name");
      std::vector<ReproduceReport> reports;
      const std::string main_out = reproduce_options.out_dir;
      for (std::size_t i = 0; i < profiles.size(); ++i) {
        ReproduceOptions options = reproduce_options;
        options.profile = profiles[i];
        if (i > 0) options.out_dir = main_out + "/profiles/" + profiles[i];
        options.progress = [](const std::string& line) {
          fmt::print("{}\n", line);
          std::fflush(stdout);
        };
        fmt::print("profile '{}' -> {}\n", profiles[i], options.out_dir);
        reports.push_back(run_reproduction(options));
        fmt::print("{}", reports.back().tables_text);
      }
      if (!report_path.empty()) {
        const std::string notes = (fs::path(reproduce_options.scenario_dir).parent_path() /
                                   "paper" / "reproduction_notes.md")
                                      .string();
        write_file_atomically(report_path, reproduction_document(reports, notes));
        fmt::print("wrote {}\n", report_path);
      }
      if (!no_turn) {
        const int turn_status = command_turn(
            "10,20,30", "", data_path("data/scenarios/turning.toml"), main_out + "/turn");
        if (turn_status != 0) return turn_status;
      }
      if (!no_plots && !no_turn) return command_plot(main_out, "");
      return 0;
    }
  } catch (const InputError& error) {
    fmt::print(stderr, "error: {}\n", error.what());
    return kExitInput;
  } catch (const SimulationError& error) {
    fmt::print(stderr, "error: simulation stopped {}\n", error.what());
    return kExitSimulation;
  } catch (const std::exception& error) {
    fmt::print(stderr, "error: {}\n", error.what());
    return 1;
  }
  return 0;
}

// auvsim run SCENARIO [--vehicle FILE] --out DIR: one scenario, its trace and summary. The
// scenario's vehicle, or a --vehicle that replaces it, may be a 6-DOF one
// (dynamics = "prestero-6dof"): it becomes the plant, its 5-DOF view what the autopilot reads
// (io/scenario_file.hpp load_scenario_with_plant; sim/simulate.hpp simulate runs either).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/control/factory.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/io/outputs.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/io/six_dof_vehicle_file.hpp"
#include "auvsim/io/vehicle_file.hpp"
#include "auvsim/sim/scenario_parameters.hpp"
#include "auvsim/sim/simulate.hpp"
#include "command.hpp"

namespace auvsim::cli {

namespace {

/// After every --set: each key set must be one the changed scenario reads (the file loader's
/// rule, unused_parameter; and, for this one run, a family's gains only where the axis runs
/// that family), and a choice changed (current.model, AXIS.controller) must come with the
/// parameters its new value reads that have no default.
void check_changes_used(const std::vector<std::string>& sets, const Scenario& scenario,
                        const std::vector<std::string>& required_before, bool six_dof) {
  std::vector<std::string> keys;
  for (const std::string& set : sets) {
    const std::string key = parse_key_value(set, "--set", "heading.controller=smc").key;
    keys.push_back(key);
    if (six_dof && key.starts_with("vehicle.")) continue;
    if (auto unused = unused_parameter(scenario, key)) {
      throw InputError("command line", 0, "--set", "'" + set + "': " + key + " " + unused->message);
    }
    if (const std::optional<GainKey> gain = gain_key_of(key)) {
      const std::string axis(to_string(gain->axis));
      const ControllerType type =
          gain->axis == ControlAxis::heading ? scenario.heading.type : scenario.depth.type;
      if (gain->family != type.name()) {
        throw InputError("command line", 0, "--set",
                         "'" + set + "': nothing in this run reads " + key + ": " + axis +
                             ".controller is '" + std::string(type.name()) + "' (add --set " +
                             axis + ".controller=" + gain->family + " to run it)");
      }
    }
  }
  std::vector<std::string> missing;
  for (const std::string& key : keys_without_default(scenario)) {
    const bool before =
        std::find(required_before.begin(), required_before.end(), key) != required_before.end();
    const bool given = std::find(keys.begin(), keys.end(), key) != keys.end();
    if (!before && !given) missing.push_back(key);
  }
  if (!missing.empty()) {
    throw InputError("command line", 0, "--set",
                     "the changed choices read " + join(missing) +
                         ", which neither the scenario file nor --set gives: add --set " +
                         missing.front() + "=VALUE" +
                         (missing.size() > 1 ? " and the others" : ""));
  }
}

/// Applies the --set changes in order: "vehicle.KEY" to the 6-DOF plant where there is one
/// (KEY as in its file: vehicle.hydro.Y_vv), every other key to the scenario by name
/// (sim/scenario_parameters.hpp; a choice by its name: heading.controller=smc).
void apply_changes(const std::vector<std::string>& sets, Scenario& scenario,
                   std::optional<SixDofVehicle>& six_dof) {
  constexpr std::string_view kVehicle = "vehicle.";
  const std::vector<std::string> required_before = keys_without_default(scenario);
  for (const std::string& set : sets) {
    const auto [key, text, value] = parse_key_value(set, "--set", "heading.controller=smc");
    try {
      if (six_dof && key.starts_with(kVehicle)) {
        if (!value) {
          throw InputError("command line", 0, "--set",
                           "'" + set + "': the value must be a finite number");
        }
        std::vector<std::string> names = six_dof_parameter_names();
        if (std::find(names.begin(), names.end(), key.substr(kVehicle.size())) == names.end()) {
          for (std::string& name : names) name.insert(0, kVehicle);
          throw InputError(
              "command line", 0, "--set",
              "'" + set + "': unknown parameter of the 6-DOF vehicle; " + suggestion(key, names));
        }
        set_six_dof_parameter(*six_dof, key.substr(kVehicle.size()), *value);
        continue;
      }
      const ScenarioParameter* parameter = find_scenario_parameter(key);
      if (parameter == nullptr) {
        (void)get_scenario_parameter(scenario, key);  // throws, saying what is valid
        throw InputError("command line", 0, "--set", "'" + set + "': unknown key " + key);
      }
      if (parameter->is_choice()) {
        set_scenario_parameter(scenario, key, scenario_parameter_choice(key, text));
      } else if (value) {
        set_scenario_parameter(scenario, key, *value);
      } else {
        throw InputError("command line", 0, "--set",
                         "'" + set + "': the value of " + key + " must be a finite number [" +
                             parameter->unit + "]");
      }
    } catch (const InvalidParameterError& error) {
      throw InputError("command line", 0, "--set", "'" + set + "': " + error.what());
    }
  }
  check_changes_used(sets, scenario, required_before, six_dof.has_value());
}

}  // namespace

int run_command(const RunOptions& o) {
  check_output_folder("--out", o.out_dir, {"trace.csv", "summary.json"});
  Scenario scenario = load_scenario_with_plant(o.scenario_path);
  // Changed apart (--vehicle, --set vehicle.*), then put back with its view.
  std::optional<SixDofVehicle> six_dof = std::move(scenario.six_dof_plant);
  scenario.six_dof_plant.reset();
  if (!o.vehicle_path.empty()) {
    six_dof.reset();
    if (is_six_dof_vehicle_file(o.vehicle_path)) {
      six_dof = load_six_dof_vehicle(o.vehicle_path);
    } else {
      scenario.vehicle = load_vehicle(o.vehicle_path);
    }
  }
  apply_changes(o.sets, scenario, six_dof);
  // Where the source of a problem is: the --vehicle file, or the command line's changes.
  const std::string culprit = !o.sets.empty() ? "command line" : o.vehicle_path;
  const std::string culprit_key = !o.sets.empty() ? "--set" : "";
  if (six_dof) {
    if (auto error = six_dof->validate()) {
      throw InputError(culprit, 0, culprit_key.empty() ? error->key : culprit_key,
                       "the 6-DOF vehicle is invalid: " + error->key + ": " + error->message);
    }
    try {
      scenario = with_six_dof_plant(std::move(scenario), *six_dof);
    } catch (const InvalidParameterError& error) {
      // A value derived for the autopilot's 5-DOF view: say what the user wrote, then why.
      const std::string given = o.sets.empty() ? std::string() : "'" + join(o.sets) + "': ";
      throw InputError(culprit, 0, culprit_key.empty() ? error.error().key : culprit_key,
                       given + "the autopilot's 5-DOF view of the vehicle is invalid: " +
                           error.error().key + " " + error.error().message);
    }
  }
  if (!o.sets.empty()) {
    if (auto error = scenario.validate()) {
      throw InputError("command line", 0, "--set",
                       "the changed scenario is invalid: " + error->key + ": " + error->message);
    }
  } else if (!o.vehicle_path.empty()) {
    validate_scenario(scenario);
  }
  const auto start = std::chrono::steady_clock::now();
  // A divergence names the scenario file.
  const SimulationResult result = simulate(scenario);
  const double elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  write_run_outputs(o.out_dir, scenario, result, o.sets);
  const RunMetrics& m = result.metrics;
  if (six_dof) fmt::print("{}: 6-DOF plant '{}'\n", scenario.name, six_dof->name);
  fmt::print("{}: {} s simulated in {:.1f} ms ({} samples), heading {} / depth {}\n", scenario.name,
             scenario.timing.duration_s, elapsed_ms, result.trace.size(),
             to_string(scenario.heading.type), to_string(scenario.depth.type));
  fmt::print("  heading  IAE {:.2f} deg·s  AVE {:.3f} deg  ITAE {:.4g} deg·s²  ASSE {:.3f} deg\n",
             m.heading_deg.IAE, m.heading_deg.AVE, m.heading_deg.ITAE, m.heading_deg.ASSE);
  fmt::print("  depth    IAE {:.2f} m·s    AVE {:.3f} m    ITAE {:.4g} m·s²    ASSE {:.3f} m\n",
             m.depth_m.IAE, m.depth_m.AVE, m.depth_m.ITAE, m.depth_m.ASSE);
  if (const std::optional<PathMetrics>& p = result.path) {
    fmt::print("  path     {} law, cross-track RMS {:.3f} m  max {:.3f} m, waypoints {}/{}{}\n",
               scenario.guidance.law, p->cross_track_rms_m, p->cross_track_max_m,
               p->waypoints_reached, p->waypoint_count > 0 ? p->waypoint_count - 1 : 0,
               std::isnan(p->completion_time_s)
                   ? std::string(", the last not reached")
                   : fmt::format(", the last at {:.1f} s", p->completion_time_s));
  }
  const std::filesystem::path out(o.out_dir);
  fmt::print("  wrote {} and {}\n", (out / "trace.csv").string(), (out / "summary.json").string());
  return 0;
}

}  // namespace auvsim::cli

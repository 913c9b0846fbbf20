// auvsim manoeuvre [VEHICLE]: the standard manoeuvres of a 6-DOF vehicle (turning circles,
// horizontal and vertical zig-zags, spiral, depth change) and its straight-line stability,
// under the reference and/or the realistic conditions: the options and the files around the
// library's report (sim/manoeuvre_report.hpp, docs/remus100.md).
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "auvsim/core/error.hpp"
#include "auvsim/io/outputs.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/io/six_dof_vehicle_file.hpp"
#include "auvsim/sim/manoeuvre_report.hpp"
#include "command.hpp"

namespace auvsim::cli {

namespace {

/// The vehicle with the --set changes applied and validated, and the changes as text.
std::pair<SixDofVehicle, std::string> changed_vehicle(SixDofVehicle vehicle,
                                                      const std::vector<std::string>& sets) {
  std::string changes;
  for (const std::string& set : sets) {
    const auto [key, text, value] = parse_key_value(set, "--set", "hydro.Y_vv=-131");
    if (!value) {
      throw InputError("command line", 0, "--set",
                       "'" + set + "': the value must be a finite number, e.g. hydro.Y_vv=-131");
    }
    try {
      set_six_dof_parameter(vehicle, key, *value);
    } catch (const InvalidParameterError& error) {
      throw InputError("command line", 0, "--set", error.what());
    }
    changes += (changes.empty() ? "" : ", ") + key + " = " + text;
  }
  if (auto error = vehicle.validate()) {
    throw InputError("command line", 0, "--set",
                     "the changed vehicle is invalid: " + error->key + ": " + error->message);
  }
  return {std::move(vehicle), changes};
}

}  // namespace

int manoeuvre_command(const ManoeuvreOptions& o) {
  ManoeuvreReportOptions report;
  report.turning_rudders_deg = parse_angle_list(o.rudder, "--rudder");
  report.zigzag_angles_deg = parse_angle_list(o.zigzag, "--zigzag");
  if (o.conditions == "reference" || o.conditions == "realistic") {
    report.conditions = {o.conditions};
  } else if (o.conditions != "both") {
    throw InputError("command line", 0, "--conditions",
                     "'" + o.conditions + "' is not one of reference, realistic, both");
  }
  report.step_s = o.step_s;
  if (const auto error = report.validate()) {  // before any file is read
    throw InputError("command line", 0, error->key == "step_s" ? "--step" : "--conditions",
                     error->message);
  }
  check_output_folder("--out", o.out_dir, {"manoeuvres.json", "manoeuvres.md"});
  const auto [vehicle, changes] = changed_vehicle(load_six_dof_vehicle(o.vehicle_path), o.sets);
  report.changes_text = changes;
  report.changes = o.sets;
  if (!o.depth_gains_path.empty()) {
    report.depth_gains = load_scenario_with_plant(o.depth_gains_path).depth.gains;
    report.depth_gains_file = o.depth_gains_path;
  }
  // Progress on standard error once the work has taken more than 2 s (a fine --step), one line
  // as each manoeuvre starts.
  const auto started = std::chrono::steady_clock::now();
  std::size_t index = 0;
  report.on_manoeuvre = [&](const std::string& manoeuvre) {
    ++index;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (elapsed > 2) {
      fmt::print(stderr, "{:.0f} s: manoeuvre {}: {}\n", elapsed, index, manoeuvre);
      std::fflush(stderr);
    }
  };
  const ManoeuvreReport result = run_manoeuvre_report(vehicle, report);

  const std::filesystem::path out_dir(o.out_dir);
  std::vector<OutputFile> files;
  for (const auto& [path, content] : result.traces) {
    files.push_back({(out_dir / path).string(), content});
  }
  files.push_back({(out_dir / "manoeuvres.md").string(), result.markdown});
  files.push_back({(out_dir / "manoeuvres.json").string(), result.data.dump(2) + "\n"});
  write_files_together(files);
  fmt::print("{}\nwrote {} files under {}\n", result.markdown, files.size(), o.out_dir);
  return 0;
}

}  // namespace auvsim::cli

// The standard manoeuvres of a 6-DOF vehicle as one report: straight-line stability, then for
// each of the reference and realistic conditions (sim/manoeuvre.hpp) the turning circles, the
// horizontal and vertical zig-zags, the depth change and the spiral, and under the realistic
// conditions the same turns, zig-zags and spiral flown through the Simulator with the depth held
// by each of the project's depth controllers (sim/six_dof_closed_loop.hpp). The result is data:
// `data` holds every figure with its unit in its key (`turning_radius_m`, `t90_s`,
// `first_overshoot_deg`), `markdown` the tables `auvsim manoeuvre` prints, and `traces` the
// CSV traces by their path relative to the output folder. docs/remus100.md defines the figures.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "auvsim/control/factory.hpp"
#include "auvsim/core/parameters.hpp"
#include "auvsim/model/prestero6dof.hpp"

namespace auvsim {

struct ManoeuvreReportOptions {
  std::vector<double> turning_rudders_deg{10, 20};  ///< turning circles, |δr| [deg]
  std::vector<double> zigzag_angles_deg{10, 20};    ///< horizontal zig-zags δ/ψ [deg]
  std::vector<std::string> conditions{"reference", "realistic"};
  double step_s = 0.01;  ///< RK4 step; must divide the 0.01 s control period
  /// The gains of the depth controllers that hold depth (the paper's by default), and where
  /// they came from ("" for the paper's; quoted in the report).
  DepthGainSet depth_gains;
  std::string depth_gains_file;
  /// The changes made to the vehicle's file values, as text for the report ("" for none) and
  /// as the KEY=VALUE list that made them (kept in `data`).
  std::string changes_text;
  std::vector<std::string> changes;
  /// Called as each manoeuvre starts, with its name ("turning circle, rudder 10°, reference
  /// conditions"), for progress on long work; may be empty.
  std::function<void(const std::string& manoeuvre)> on_manoeuvre;

  /// The most samples one manoeuvre's trace may hold (every RK4 step is a sample, 152 bytes):
  /// the 300 s turning circle at step_s = 0.01/133 s, about 0.6 GB.
  static constexpr double kMaxTraceSamples = 4e6;

  /// Keys "conditions" (each reference or realistic) and "step_s" (divides 0.01 s, and leaves
  /// the longest trace within kMaxTraceSamples).
  std::optional<ParameterError> validate() const;
};

struct ManoeuvreReport {
  nlohmann::json data;                                      ///< manoeuvres.json
  std::string markdown;                                     ///< manoeuvres.md
  std::vector<std::pair<std::string, std::string>> traces;  ///< {relative path, CSV text}
};

/// Runs every manoeuvre of the report. Throws InvalidParameterError where options.validate()
/// finds a problem.
ManoeuvreReport run_manoeuvre_report(const SixDofVehicle& vehicle,
                                     const ManoeuvreReportOptions& options);

}  // namespace auvsim

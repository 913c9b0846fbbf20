// Every numeric setting of a scenario by name: the registry behind "change any parameter by
// name" (the Python bindings' Scenario.set/get, users' own tools). Names are the scenario and
// vehicle files' keys joined by dots, and values are in the files' units (degrees where the
// name ends in _deg):
//   seed, timing.duration_s, propulsion.rpm, initial.psi_deg, sensors.depth_white_m,
//   current.model, current.speed_mps, heading.controller, heading.fixed_fin_deg,
//   heading.gains.bismc.k1, depth.gains.smc.eta, vehicle.body.mass_kg, vehicle.hydro.X_udot,
//   vehicle.fins.rudder.area_m2, vehicle.servo.max_angle_deg, ...
// The vehicle's and the gains' entries come from those structs' own parameters() tables
// (core/parameters.hpp), so a parameter added there appears here by itself. Texts, arrays (the
// reference schedules, the metric windows), the vehicle file path and the autopilot's own
// vehicle (Scenario::autopilot_vehicle) are not in the registry.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/sim/scenario.hpp"

namespace auvsim {

struct ScenarioParameter {
  std::string name;                  ///< dotted key, as above
  std::string unit;                  ///< of the value as written ("-" for none)
  std::string description;           ///< one line
  std::vector<std::string> choices;  ///< for an enum: its names, the value is the index
  std::function<double(const Scenario&)> get;
  std::function<void(Scenario&, double)> set;
  /// The valid values on their own, where a table declares them (gains, vehicle, sensors, a
  /// registered law's numbers); Range::any() where validity depends on other fields (timing,
  /// windows, the current: Scenario::validate() checks those). Ignored for choices.
  Range range = Range::any();
  /// The value of a default-constructed Scenario (the paper's gains and settings); NaN for the
  /// vehicle's entries, which have no default (the vehicle file gives every one), and where
  /// the default is "derived".
  double default_value = 0;
  /// A count or a seed: valid values are the whole numbers in `range` (campaigns refuse a
  /// continuous distribution, a fractional or out-of-range value or step, and a scale or offset
  /// of it).
  bool whole_number = false;

  bool is_choice() const { return !choices.empty(); }
};

/// Every entry, in file order (top-level keys, timing, propulsion, initial, sensors, current,
/// heading, depth, vehicle).
const std::vector<ScenarioParameter>& scenario_parameters();

/// The entry called `name`, or nullptr.
const ScenarioParameter* find_scenario_parameter(std::string_view name);

/// The value of `name` (a choice as the index of its name). Throws InvalidParameterError for an
/// unknown name, with a suggestion.
double get_scenario_parameter(const Scenario& scenario, std::string_view name);

/// Sets `name` (a choice by the index of its name; see scenario_parameter_choice). Throws
/// InvalidParameterError for an unknown name or an index that names no choice. Not range-checked
/// here: Scenario::validate() checks the whole scenario, as before a run.
void set_scenario_parameter(Scenario& scenario, std::string_view name, double value);

/// The index of `choice` among the choices of `name`; throws InvalidParameterError naming the
/// valid ones.
double scenario_parameter_choice(std::string_view name, std::string_view choice);

/// Why `name` means nothing in `scenario`, or nullopt where the scenario uses it: a parameter
/// its choices leave unread, the rule scenario files apply (io/scenario_file.cpp), for every
/// entry point that sets or varies a key (run --set, campaigns, Python):
///  - current.KEY that the current's model does not read (CurrentConfig::keys_of);
///  - AXIS.fixed_fin_deg while AXIS.controller is not "fixed".
/// The gains of a family the axis does not run, and the parameters of a guidance law that does
/// not guide, are used: a scenario carries them for whoever chooses that family or law (campaign
/// arms, --set AXIS.controller=...), as its files may. The error's key is `name`; its message
/// says what would use it.
std::optional<ParameterError> unused_parameter(const Scenario& scenario, std::string_view name);

/// The axis and family a gain key names: "heading.gains.smc.c1" → {heading, "smc"}; nullopt
/// for a key that is no family's gain.
struct GainKey {
  ControlAxis axis;
  std::string family;
};
std::optional<GainKey> gain_key_of(std::string_view name);

/// The keys the scenario's choices read that have no default, so that whoever changes a choice
/// must give them: the current model's (current.speed_mps, …; not start_s and sample_period_s)
/// and AXIS.fixed_fin_deg for a "fixed" controller.
std::vector<std::string> keys_without_default(const Scenario& scenario);

}  // namespace auvsim

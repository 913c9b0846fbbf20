// Scenario files (TOML, docs/scenario-format.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "auvsim/core/error.hpp"  // InputError, thrown by the functions below
#include "auvsim/model/prestero6dof.hpp"
#include "auvsim/sim/scenario.hpp"

namespace auvsim {

/// Reads and validates a scenario file. The vehicle path inside is relative to the scenario
/// file and must name a Sprite-class vehicle file (a 6-DOF one is refused, naming
/// load_scenario_with_plant). Throws InputError (file, line, key, what is valid).
Scenario load_scenario(const std::string& path);

/// The same from TOML text: reads `text` as the content of the file `path`, which names it in
/// messages and whose folder the vehicle path is relative to (the vehicle file is read from
/// disk; `path` itself is not read).
Scenario load_scenario_from_text(std::string_view text, const std::string& path);

/// Reads a scenario file that may name either kind of vehicle, the plant in the scenario: for
/// a Sprite-class vehicle file what load_scenario gives; for a 6-DOF vehicle file
/// (`dynamics = "prestero-6dof"`, io/six_dof_vehicle_file.hpp) `six_dof_plant` is that vehicle
/// and `vehicle` its 5-DOF view at the scenario's rpm (autopilot_view), what the autopilot
/// reads. simulate() runs either. Throws InputError as load_scenario does, and for a 6-DOF
/// vehicle file as load_six_dof_vehicle does.
Scenario load_scenario_with_plant(const std::string& path);

/// The same from TOML text (`path` names it in messages; the vehicle path is relative to it).
Scenario load_scenario_with_plant_from_text(std::string_view text, const std::string& path);

}  // namespace auvsim

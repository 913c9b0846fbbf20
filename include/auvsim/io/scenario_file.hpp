// Scenario files (TOML, docs/scenario-format.md).
#pragma once

#include <string>
#include <string_view>

#include "auvsim/core/error.hpp"  // InputError, thrown by the functions below
#include "auvsim/sim/scenario.hpp"

namespace auvsim {

/// Reads and validates a scenario file. The vehicle path inside is relative to the scenario
/// file. Throws InputError (file, line, key, what is valid).
Scenario load_scenario(const std::string& path);

/// The same from TOML text: reads `text` as the content of the file `path`, which names it in
/// messages and whose folder the vehicle path is relative to (the vehicle file is read from
/// disk; `path` itself is not read).
Scenario load_scenario_from_text(std::string_view text, const std::string& path);

}  // namespace auvsim

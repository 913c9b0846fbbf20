// Scenario files (TOML, docs/scenario-format.md).
#pragma once

#include <string>

#include "auvsim/core/error.hpp"  // InputError, thrown by the functions below
#include "auvsim/sim/scenario.hpp"

namespace auvsim {

/// Reads and validates a scenario file. The vehicle path inside is relative to the scenario
/// file. Throws InputError (file, line, key, what is valid).
Scenario load_scenario(const std::string& path);

}  // namespace auvsim

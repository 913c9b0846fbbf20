// Vehicle files (TOML, see data/vehicles/sprite200.toml and docs/scenario-format.md).
#pragma once

#include <string>
#include <string_view>

#include "auvsim/core/error.hpp"  // InputError, thrown by the functions below
#include "auvsim/model/vehicle.hpp"

namespace auvsim {

/// Reads and validates a vehicle file. Throws InputError with file, line and key on any
/// problem (unknown keys with a "did you mean", values out of range, inconsistent masses).
Vehicle load_vehicle(const std::string& path);

/// The same from TOML text: reads `text` as the content of the file `path`, which only names it
/// in messages (nothing is read from it).
Vehicle load_vehicle_from_text(std::string_view text, const std::string& path);

}  // namespace auvsim

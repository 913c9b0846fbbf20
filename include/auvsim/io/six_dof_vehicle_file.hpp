// 6-DOF vehicle files (TOML; data/vehicles/remus100.toml, docs/remus100.md). A top-level
// `dynamics = "prestero-6dof"` marks them; the tables are [body], [hydro], [fins],
// [propulsion], [servo] (optional) and [model] (optional: roll_locked).
#pragma once

#include <string>
#include <string_view>

#include "auvsim/core/error.hpp"  // InputError, thrown by the functions below
#include "auvsim/model/prestero6dof.hpp"

namespace auvsim {

/// The `dynamics` value of a 6-DOF vehicle file.
inline constexpr std::string_view kSixDofDynamics = "prestero-6dof";

/// Whether the file (a vehicle file) declares 6-DOF dynamics. Throws InputError for a file that
/// cannot be read or parsed.
bool is_six_dof_vehicle_file(const std::string& path);

/// Reads and validates a 6-DOF vehicle file. Throws InputError with file, line and key on any
/// problem (unknown keys with a "did you mean", values out of range, a mass matrix that is not
/// symmetric positive definite).
SixDofVehicle load_six_dof_vehicle(const std::string& path);

/// The same from TOML text: `path` only names it in messages.
SixDofVehicle load_six_dof_vehicle_from_text(std::string_view text, const std::string& path);

}  // namespace auvsim

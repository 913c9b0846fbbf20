// What kind of auvsim file a TOML file is, decided from its parsed structure (or from a
// declared top-level `kind = "vehicle" | "scenario" | "profile" | "campaign" | "tuning"`), never
// from a text search:
//   vehicle:  a [body] table;
//   tuning:   a `variables` or an [optimiser] table (docs/tuning-format.md);
//   campaign: an `arms` key, or `scenario` and `samples` keys (docs/campaign-format.md);
//   scenario: a `vehicle` key and a [heading] or [depth] table with a `controller` or
//             `reference` (a scenario's axes are more than gain tables);
//   profile:  anything else with a `name` (prefilters, fin scales, gain tables only).
#pragma once

#include <string>
#include <string_view>

#include "auvsim/core/error.hpp"  // InputError, thrown by the functions below

namespace auvsim {

enum class FileKind { vehicle, scenario, profile, campaign, tuning };

const char* to_string(FileKind kind);

/// Parses the file and tells its kind. Throws InputError for a file that cannot be read or
/// parsed, or a declared kind that is not one of the four.
FileKind detect_file_kind(const std::string& path);

/// The same from TOML text: reads `text` as the content of the file `path`, which only names it
/// in messages (nothing is read from it).
FileKind detect_file_kind_from_text(std::string_view text, const std::string& path);

}  // namespace auvsim

// The campaign file's readers that the tuning file shares (internal): an arm table and a list of
// [[vary]] tables, read strictly as campaign files read them (campaign_file.cpp).
#pragma once

#include <toml++/toml.h>

#include <vector>

#include "auvsim/campaign/campaign.hpp"
#include "toml_reader.hpp"

namespace auvsim::campaign::readers {

/// An arm table: name, controller (or heading_controller and depth_controller), gain
/// overrides ([heading], [depth]), guidance_law and [guidance.<law>]; `base` gives the gains
/// and the guidance it starts from.
Arm read_arm(auvsim::detail::TableReader& table, const Scenario& base);

/// The base scenario named by `scenario` in `top`, a path relative to the file `path` (of the
/// kind `kind`, "campaign" or "tuning", for the message of an empty name), with its plant.
Scenario read_base_scenario(auvsim::detail::TableReader& top, const std::string& path,
                            const std::string& kind);

/// The [[vary]] tables under `key` of `parent` (absent: none), `parent` allowing the key.
std::vector<Variation> read_variations(auvsim::detail::TableReader& parent, const std::string& key);

}  // namespace auvsim::campaign::readers

// Campaign files (TOML, strict like the other files; docs/campaign-format.md). Every error
// names the file, the line and the key, and says what would be valid.
#pragma once

#include <string>
#include <string_view>

#include "auvsim/campaign/campaign.hpp"

namespace auvsim::campaign {

/// Loads and validates a campaign file and the base scenario it names (a path relative to the
/// campaign file). Throws InputError.
CampaignSpec load_campaign(const std::string& path);
/// The same from text; `path` names the file in messages and anchors relative paths.
CampaignSpec load_campaign_from_text(std::string_view text, const std::string& path);

}  // namespace auvsim::campaign

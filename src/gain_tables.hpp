// Reading [<axis>.gains.<family>] tables, shared by scenario and profile files (internal).
#pragma once

#include <string>
#include <vector>

#include "auvsim/control/controller.hpp"
#include "toml_reader.hpp"

namespace auvsim::detail {

/// The gain tables under `axis` (e.g. the [heading] table), one ControllerSpec per family, each
/// gain with its line. Rejects a family without a control law, with a suggestion.
std::vector<ControllerSpec> read_gain_tables(TableReader& axis, const std::string& axis_name);

}  // namespace auvsim::detail

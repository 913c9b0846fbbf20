// Reading [<axis>.gains.<family>] tables, shared by scenario and profile files (internal).
#pragma once

#include <string>
#include <vector>

#include "auvsim/io/gain_overrides.hpp"
#include "toml_reader.hpp"

namespace auvsim::detail {

/// The gain tables under `axis`, the table of the axis `which` (the [heading] table, or a
/// campaign arm's; `axis_name` its dotted name for messages). Each key must be a gain of its
/// family (else a "did you mean"), a number, or one of the names of a choice. Ranges are
/// checked when the tables are applied (apply_gain_tables).
std::vector<GainTable> read_gain_tables(TableReader& axis, ControlAxis which,
                                        const std::string& axis_name);

}  // namespace auvsim::detail

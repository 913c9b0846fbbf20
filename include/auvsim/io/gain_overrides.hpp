// Gain tables as files write them ([heading.gains.<family>], [depth.gains.<family>] in
// scenario and profile files): which gains a file overrides, with the lines to blame.
#pragma once

#include <string>
#include <vector>

#include "auvsim/control/factory.hpp"
#include "auvsim/core/error.hpp"  // InputError, thrown by the functions below

namespace auvsim {

/// One gain a file sets. Choices (e.g. form = "lyapunov") hold the index of their name.
struct GainOverride {
  std::string key;
  double value = 0;
  int line = 0;
};

/// One [<axis>.gains.<family>] table.
struct GainTable {
  ControllerType family = ControllerType::bc;
  std::string file;
  std::string table;  ///< e.g. "heading.gains.bismc", for messages
  int line = 0;
  std::vector<GainOverride> gains;
};

/// Applies gain tables in order (a later table's value wins) to a gain set and validates every
/// family they touch. Throws InputError at the line of the offending gain (or its table).
void apply_gain_tables(const std::vector<GainTable>& tables, HeadingGainSet& gains);
void apply_gain_tables(const std::vector<GainTable>& tables, DepthGainSet& gains);

}  // namespace auvsim

// Profiles: a named overlay on scenarios — another vehicle file, fin area scales, reference
// prefilters and gain overrides — read from a TOML file (data/profiles/*.toml). The paper's
// reproduction uses them to keep what the paper states apart from what it leaves out.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "auvsim/core/error.hpp"  // InputError, thrown by the functions below
#include "auvsim/io/gain_overrides.hpp"
#include "auvsim/sim/scenario.hpp"

namespace auvsim {

struct Profile {
  std::string name;
  std::string description;
  std::string file;                ///< where it was loaded from
  std::string vehicle_file;        ///< "" = the scenario's own
  double heading_prefilter_s = 0;  ///< reference prefilter time constant, 0 = leave as is
  double depth_prefilter_s = 0;
  double rudder_area_scale = 1;  ///< multiplies the vehicle's fin areas
  double elevator_area_scale = 1;
  /// Gain overrides per axis and family, as in a scenario's [heading.gains.<type>].
  std::vector<GainTable> heading_gains;
  std::vector<GainTable> depth_gains;
};

/// Reads a profile and checks it on its own: every gain override is applied to the paper's
/// default gains and validated, so a bad value is reported at its line before any run.
Profile load_profile(const std::string& path);

/// The same from TOML text: reads `text` as the content of the file `path`, which names it in
/// messages and whose folder the vehicle path is relative to (the vehicle file is read from
/// disk; `path` itself is not read).
Profile load_profile_from_text(std::string_view text, const std::string& path);

/// Applies a profile to a loaded scenario (vehicle, fin scales, prefilters, gain overrides)
/// and validates the result. Throws InputError.
void apply_profile(Scenario& scenario, const Profile& profile);

}  // namespace auvsim

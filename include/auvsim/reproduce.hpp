// The paper's reproduction: Cases 1–4 × {BC, SMC, BISMC}, every trace and a metrics file, and
// Tables 4 and 5 with the paper's values beside ours.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "auvsim/metrics.hpp"
#include "auvsim/scenario.hpp"

namespace auvsim {

/// A parameter profile: what the paper leaves out, chosen one way. Read from
/// data/profiles/<name>.toml (docs/reproduction.md says what each holds and why).
struct Profile {
  std::string name;
  std::string description;
  std::string vehicle_file;        ///< "" = the scenario's own
  double heading_prefilter_s = 0;  ///< reference prefilter (not in the paper), 0 = off
  double depth_prefilter_s = 0;
  double rudder_area_scale = 1;  ///< multiplies the vehicle's fin areas
  double elevator_area_scale = 1;
  /// Gain overrides per axis and family, as in a scenario's [heading.gains.<type>].
  std::vector<ControllerSpec> heading_gains;
  std::vector<ControllerSpec> depth_gains;
};

Profile load_profile(const std::string& path);
/// Applies a profile to a loaded scenario (vehicle, fin scale, prefilters, gain overrides).
void apply_profile(Scenario& scenario, const Profile& profile);

struct ReproduceOptions {
  std::string scenario_dir = "data/scenarios";  ///< holds case1.toml … case4.toml
  std::string profile_dir = "";                 ///< "" = <scenario_dir>/../profiles
  std::string profile = "paper-literal";
  std::string paper_tables = "data/paper/paper_tables.json";
  std::string out_dir = "results";
  bool write_traces = true;
  unsigned threads = 2;
  std::function<void(const std::string&)> progress;  ///< one line per finished run
};

struct CaseResult {
  int case_number = 0;
  std::string family;  ///< "bc", "smc", "bismc"
  RunMetrics metrics;
};

struct ReproduceReport {
  std::string profile_name;
  std::vector<CaseResult> results;
  std::string tables_text;  ///< Tables 4 and 5 side by side, plain text
  std::string markdown;     ///< this profile's section of docs/reproduction.md
  std::string metrics_json;
};

/// The families in the paper's order and their display names.
const std::vector<std::string>& paper_families();

/// Runs one case with one family under a profile and returns its metrics (no files written).
RunMetrics run_case(const ReproduceOptions& options, const Profile& profile, int case_number,
                    const std::string& family);

ReproduceReport run_reproduction(const ReproduceOptions& options);

/// The whole generated docs/reproduction.md: every profile's section, then the hand-written
/// analysis read from notes_path.
std::string reproduction_document(const std::vector<ReproduceReport>& reports,
                                  const std::string& notes_path);

/// The file of the profile options.profile names; throws InputError listing the valid names.
std::string profile_file(const ReproduceOptions& options);

}  // namespace auvsim

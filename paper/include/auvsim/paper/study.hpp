// The paper's study as a user of the library: Cases 1–4 (data/scenarios/case<N>.toml) ×
// {BC, SMC, BISMC} under a parameter profile (data/profiles/<name>.toml).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "auvsim/analysis/metrics.hpp"
#include "auvsim/io/profile_file.hpp"
#include "auvsim/sim/scenario.hpp"

namespace auvsim::paper {

/// The paper's four current cases (Section 4.3): Tables 4 (Cases 1–3) and 5 (Case 4).
inline constexpr int kCaseCount = 4;

/// The families in the paper's order ("bc", "smc", "bismc").
const std::vector<std::string>& families();
/// "BC", "SMC", "BISMC": the names the paper's tables use.
std::string display_name(const std::string& family);
/// "Case 1: no current", …
std::string case_title(int case_number);
/// "Table 4" for Cases 1–3, "Table 5" for Case 4.
std::string table_name(int case_number);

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

/// The file of the profile options.profile names; throws InputError listing the valid names.
std::string profile_file(const ReproduceOptions& options);

/// The scenario of one case with one family under a profile (loaded and validated).
Scenario case_scenario(const ReproduceOptions& options, const Profile& profile, int case_number,
                       const std::string& family);

/// Runs one case with one family under a profile and returns its metrics (no files written).
RunMetrics run_case(const ReproduceOptions& options, const Profile& profile, int case_number,
                    const std::string& family);

/// The metrics of one case and family in a result list; throws std::invalid_argument if absent.
const RunMetrics& find_result(const std::vector<CaseResult>& results, int case_number,
                              const std::string& family);

}  // namespace auvsim::paper

// The paper's reproduction under one profile: 12 runs (Cases 1–4 × BC, SMC, BISMC) on a few
// threads, every trace, metrics.json, the tables and the report section.
#pragma once

#include <string>
#include <vector>

#include "auvsim/paper/study.hpp"

namespace auvsim::paper {

struct ReproduceReport {
  std::string profile_name;
  std::vector<CaseResult> results;
  std::string tables_text;  ///< Tables 4 and 5 side by side, plain text
  std::string markdown;     ///< this profile's section of docs/reproduction.md
  std::string metrics_json;
};

/// Loads the profile and every scenario first (so bad input fails before any run or file),
/// runs them, writes OUT/runs/case<N>/<family>/{trace.csv,summary.json} (unless
/// options.write_traces is false) and OUT/metrics.json, and returns the report.
ReproduceReport run_reproduction(const ReproduceOptions& options);

}  // namespace auvsim::paper

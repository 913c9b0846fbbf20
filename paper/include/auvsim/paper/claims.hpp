// The paper's qualitative claims (Section 4.3, Figs. 10–15), each as a check on our metrics.
#pragma once

#include <string>
#include <vector>

#include "auvsim/paper/study.hpp"

namespace auvsim::paper {

struct ClaimCheck {
  std::string id;        ///< short identifier, e.g. "case1_bismc_fastest_heading"
  std::string claim;     ///< what the paper says
  bool holds = false;    ///< whether it holds in our runs
  std::string evidence;  ///< the numbers that decide it
};

/// Evaluates every claim on the results of a reproduction (all four cases, three families).
/// Throws std::invalid_argument if a case or family is missing.
std::vector<ClaimCheck> check_paper_claims(const std::vector<CaseResult>& results);

}  // namespace auvsim::paper

#include "auvsim/paper/claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace auvsim::paper {

namespace {

// A steady error "kept" by BC/SMC and "removed" by BISMC: BISMC's ASSE is below a fifth of the
// smaller of the other two, and small in absolute terms.
constexpr double kRemovedRatio = 0.2;
// "Far above": at least five times the total variation.
constexpr double kFarAboveRatio = 5.0;

}  // namespace

std::vector<ClaimCheck> check_paper_claims(const std::vector<CaseResult>& results) {
  std::vector<ClaimCheck> checks;
  const auto m = [&](int c, const char* f) -> const RunMetrics& {
    return find_result(results, c, f);
  };

  for (const char* axis : {"heading", "depth"}) {
    const bool heading = std::string(axis) == "heading";
    const auto iae = [&](const char* f) {
      return heading ? m(1, f).heading_deg.IAE : m(1, f).depth_m.IAE;
    };
    const bool holds = iae("bismc") < iae("bc") && iae("bismc") < iae("smc");
    checks.push_back({fmt::format("case1_bismc_fastest_{}", axis),
                      fmt::format("Case 1: BISMC converges fastest in {} (lowest IAE)", axis),
                      holds,
                      fmt::format("IAE BC {:.1f}, SMC {:.1f}, BISMC {:.1f}", iae("bc"), iae("smc"),
                                  iae("bismc"))});
  }

  for (int c : {2, 3}) {
    for (const char* axis : {"heading", "depth"}) {
      const bool heading = std::string(axis) == "heading";
      const auto asse = [&](const char* f) {
        return heading ? m(c, f).heading_deg.ASSE : m(c, f).depth_m.ASSE;
      };
      const double others = std::min(asse("bc"), asse("smc"));
      const bool holds = asse("bismc") < kRemovedRatio * others;
      checks.push_back({fmt::format("case{}_bismc_removes_{}_error", c, axis),
                        fmt::format("Case {}: BC and SMC keep a {} {} error, BISMC removes it", c,
                                    c == 2 ? "steady" : "dynamic", axis),
                        holds,
                        fmt::format("ASSE BC {:.3f}, SMC {:.3f}, BISMC {:.3f} {}", asse("bc"),
                                    asse("smc"), asse("bismc"), heading ? "deg" : "m")});
    }
  }

  for (int c : {1, 4}) {
    for (const char* fin : {"rudder", "elevator"}) {
      const bool rudder = std::string(fin) == "rudder";
      const auto tv = [&](const char* f) {
        return rudder ? m(c, f).rudder.total_variation_degps
                      : m(c, f).elevator.total_variation_degps;
      };
      checks.push_back({fmt::format("case{}_smc_chatters_{}", c, fin),
                        fmt::format("Case {}: SMC's {} activity is far above BISMC's", c, fin),
                        tv("smc") > kFarAboveRatio * tv("bismc"),
                        fmt::format("fin total variation SMC {:.2f} deg/s, BISMC {:.2f} deg/s",
                                    tv("smc"), tv("bismc"))});
    }
  }

  {
    const auto saturated = [&](const char* f) { return m(1, f).elevator.saturated_fraction; };
    const bool holds = saturated("bc") > 0 && saturated("smc") > 0 && saturated("bismc") < 0.001;
    checks.push_back(
        {"case1_bc_smc_saturate_elevator",
         "Case 1: BC and SMC saturate the horizontal fin while diving, BISMC does not", holds,
         fmt::format("elevator time saturated BC {:.1f}%, SMC {:.1f}%, BISMC {:.1f}%",
                     100 * saturated("bc"), 100 * saturated("smc"), 100 * saturated("bismc"))});
  }

  for (const char* axis : {"heading", "depth"}) {
    const bool heading = std::string(axis) == "heading";
    const auto asse = [&](const char* f) {
      return heading ? m(4, f).heading_deg.ASSE : m(4, f).depth_m.ASSE;
    };
    checks.push_back({fmt::format("case4_smc_smallest_{}_steady_error", axis),
                      fmt::format("Case 4: SMC has the smallest steady {} error", axis),
                      asse("smc") < asse("bc") && asse("smc") < asse("bismc"),
                      fmt::format("ASSE BC {:.3f}, SMC {:.3f}, BISMC {:.3f} {}", asse("bc"),
                                  asse("smc"), asse("bismc"), heading ? "deg" : "m")});
  }
  return checks;
}

}  // namespace auvsim::paper

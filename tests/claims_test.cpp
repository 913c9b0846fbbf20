// The paper's claims as integration tests on the paper-literal reproduction (12 full runs,
// once per test process: CTest runs this file as two processes, not one per test).
// ClaimsTest: claims that hold. ClaimsCharacterisationTest: claims that do not hold in our
// model; those tests pin today's outcome (EXPECT_FALSE(claim.holds)) and assert what does hold
// instead, and docs/reproduction.md (generated) says which claim failed and why. A change that
// makes one of them hold should update the test and the report, not be silenced.
#include "auvsim/paper/claims.hpp"

#include <gtest/gtest.h>

#include <map>

#include "auvsim/io/profile_file.hpp"
#include "auvsim/paper/study.hpp"
#include "test_support.hpp"

namespace auvsim::paper {
namespace {

class ClaimsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ReproduceOptions options;
    options.scenario_dir = test::source_path("data/scenarios");
    options.profile = "paper-literal";
    const Profile profile = load_profile(profile_file(options));
    for (int c = 1; c <= 4; ++c) {
      for (const std::string& family : families()) {
        results_->push_back({c, family, run_case(options, profile, c, family)});
      }
    }
    for (const ClaimCheck& check : check_paper_claims(*results_)) (*checks_)[check.id] = check;
  }
  static const RunMetrics& m(int c, const std::string& family) {
    for (const CaseResult& r : *results_) {
      if (r.case_number == c && r.family == family) return r.metrics;
    }
    throw std::logic_error("missing result");
  }
  static const ClaimCheck& claim(const std::string& id) { return checks_->at(id); }

  static inline std::vector<CaseResult>* results_ = new std::vector<CaseResult>;
  static inline std::map<std::string, ClaimCheck>* checks_ = new std::map<std::string, ClaimCheck>;
};

/// Claims that do not hold in our runs: characterisation of today's outcome.
class ClaimsCharacterisationTest : public ClaimsTest {};

// Claim: BISMC converges fastest in Case 1. In our model it does not: with Table 2's gains BC
// (k1 = 2, k2 = 10) is the fastest heading loop and SMC (c1 = 1) the slowest; the three depth
// loops are all limited by the same 30° pitch limit and end within 3 % of each other, BC (which
// settles exactly at the limit while climbing) the fastest.
TEST_F(ClaimsCharacterisationTest, Case1ConvergenceOrder) {
  EXPECT_FALSE(claim("case1_bismc_fastest_heading").holds);
  EXPECT_LT(m(1, "bc").heading_deg.IAE, m(1, "bismc").heading_deg.IAE);
  EXPECT_LT(m(1, "bismc").heading_deg.IAE, m(1, "smc").heading_deg.IAE);
  EXPECT_FALSE(claim("case1_bismc_fastest_depth").holds);
  const double bismc = m(1, "bismc").depth_m.IAE;
  EXPECT_NEAR(m(1, "bc").depth_m.IAE / bismc, 1.0, 0.03);
  EXPECT_NEAR(m(1, "smc").depth_m.IAE / bismc, 1.0, 0.03);
  EXPECT_LT(m(1, "bc").depth_m.IAE, m(1, "smc").depth_m.IAE);
}

// Claim: under the constant current BC and SMC keep a steady error, BISMC removes it. Holds.
TEST_F(ClaimsTest, Case2BismcRemovesTheSteadyError) {
  EXPECT_TRUE(claim("case2_bismc_removes_heading_error").holds)
      << claim("case2_bismc_removes_heading_error").evidence;
  EXPECT_TRUE(claim("case2_bismc_removes_depth_error").holds)
      << claim("case2_bismc_removes_depth_error").evidence;
  EXPECT_GT(m(2, "bc").heading_deg.ASSE, 0.1);
  EXPECT_GT(m(2, "smc").depth_m.ASSE, 0.1);
  EXPECT_LT(m(2, "bismc").depth_m.ASSE, 0.01);
}

// Claim: under the varying current BC and SMC keep a dynamic error, BISMC tracks. Holds for
// depth; for heading BISMC has the smallest error but does not remove it (the current's
// direction moves at 0.2 rad/s, faster than the integral, c1 = 0.5, follows).
TEST_F(ClaimsTest, Case3BismcTracksTheVaryingCurrent) {
  EXPECT_TRUE(claim("case3_bismc_removes_depth_error").holds);
  EXPECT_LT(m(3, "bismc").heading_deg.ASSE, m(3, "bc").heading_deg.ASSE);
  EXPECT_LT(m(3, "bismc").heading_deg.ASSE, m(3, "smc").heading_deg.ASSE);
}

// Claim: SMC's fins chatter, BISMC's do not (Cases 1 and 4). Holds, by a factor > 5.
TEST_F(ClaimsTest, SmcChattersBismcDoesNot) {
  for (const char* id : {"case1_smc_chatters_rudder", "case1_smc_chatters_elevator",
                         "case4_smc_chatters_rudder", "case4_smc_chatters_elevator"}) {
    EXPECT_TRUE(claim(id).holds) << id << ": " << claim(id).evidence;
  }
  EXPECT_GT(m(1, "smc").rudder.high_frequency_share, 0.9);
}

// Claim: BC and SMC saturate the horizontal fin while diving and BISMC does not. In our model
// all three touch the limit briefly at the large depth steps; BISMC's double loop, driven by
// the outer loop's θ_d jump (E1 = 10 through a 30° limit), touches it longest. What holds: no
// controller sits at the limit for more than 5 % of the run.
TEST_F(ClaimsCharacterisationTest, ElevatorSaturationIsBrief) {
  EXPECT_FALSE(claim("case1_bc_smc_saturate_elevator").holds);
  for (const std::string& family : families()) {
    EXPECT_GT(m(1, family).elevator.saturated_fraction, 0.0) << family;
    EXPECT_LT(m(1, family).elevator.saturated_fraction, 0.05) << family;
  }
}

// Claim: in Case 4 SMC has the smallest steady error. Holds for heading; for depth BISMC's
// integral makes its error the smallest and SMC's depth model error (ż ≈ −uθ ignores the
// vertical current) leaves it the largest.
TEST_F(ClaimsCharacterisationTest, Case4SteadyErrors) {
  EXPECT_TRUE(claim("case4_smc_smallest_heading_steady_error").holds);
  EXPECT_FALSE(claim("case4_smc_smallest_depth_steady_error").holds);
  EXPECT_LT(m(4, "bismc").depth_m.ASSE, m(4, "bc").depth_m.ASSE);
  EXPECT_LT(m(4, "bc").depth_m.ASSE, m(4, "smc").depth_m.ASSE);
}

TEST(ClaimsInputTest, MissingResultsAreAnError) {
  EXPECT_THROW(check_paper_claims({}), std::invalid_argument);
}

}  // namespace
}  // namespace auvsim::paper

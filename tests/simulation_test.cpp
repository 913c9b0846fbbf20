// The simulation loop: determinism, re-entrancy, step convergence, divergence detection.
#include "auvsim/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "auvsim/error.hpp"
#include "auvsim/util.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

Scenario paper_case(int number, const std::string& family) {
  Scenario s =
      load_scenario(test::source_path("data/scenarios/case" + std::to_string(number) + ".toml"));
  select_controller_family(s, family, family);
  return s;
}

bool identical(const std::vector<TraceSample>& a, const std::vector<TraceSample>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (int i = 0; i < kStateSize; ++i) {
      if (a[k].state[i] != b[k].state[i]) return false;
    }
    if (a[k].rudder_command_rad != b[k].rudder_command_rad) return false;
    if (a[k].current_speed_mps != b[k].current_speed_mps) return false;
  }
  return true;
}

TEST(SimulationTest, SameScenarioAndSeedGiveBitIdenticalTraces) {
  const Scenario s = paper_case(4, "smc");
  EXPECT_TRUE(identical(simulate(s).trace, simulate(s).trace));
}

TEST(SimulationTest, DifferentSeedsGiveDifferentRandomCurrents) {
  Scenario a = paper_case(4, "bismc");
  Scenario b = a;
  b.seed = a.seed + 1;
  EXPECT_FALSE(identical(simulate(a).trace, simulate(b).trace));
}

TEST(SimulationTest, TwoRunsOnTwoThreadsMatchSerialRuns) {
  const Scenario s1 = paper_case(4, "bismc");
  const Scenario s2 = paper_case(3, "smc");
  const SimulationResult serial1 = simulate(s1), serial2 = simulate(s2);
  SimulationResult parallel1, parallel2;
  {
    std::jthread t1([&] { parallel1 = simulate(s1); });
    std::jthread t2([&] { parallel2 = simulate(s2); });
  }
  EXPECT_TRUE(identical(serial1.trace, parallel1.trace));
  EXPECT_TRUE(identical(serial2.trace, parallel2.trace));
}

// Halving the plant step (controller period fixed) must change every reported metric by less
// than 0.1 %. Metrics near zero (ASSE of a converged run) are compared with an absolute floor
// of 1e-4 of their unit, below which a relative change means nothing.
void expect_close(double fine, double coarse, const std::string& what) {
  const double scale = std::max(std::abs(fine), 1e-1);
  EXPECT_LT(std::abs(coarse - fine), 1e-3 * scale + 1e-4)
      << what << ": " << coarse << " vs " << fine;
}

class ConvergenceTest : public ::testing::TestWithParam<std::tuple<int, std::string>> {};

TEST_P(ConvergenceTest, HalvingThePlantStepChangesEveryMetricByLessThanPointOnePercent) {
  const auto [number, family] = GetParam();
  Scenario coarse = paper_case(number, family);
  Scenario fine = coarse;
  fine.timing.plant_step_s = coarse.timing.plant_step_s / 2;
  const RunMetrics a = simulate(coarse).metrics, b = simulate(fine).metrics;
  for (auto [x, y, name] : {std::tuple{a.heading_deg, b.heading_deg, "heading"},
                            std::tuple{a.depth_m, b.depth_m, "depth"}}) {
    expect_close(y.IAE, x.IAE, std::string(name) + " IAE");
    expect_close(y.AVE, x.AVE, std::string(name) + " AVE");
    expect_close(y.ITAE, x.ITAE, std::string(name) + " ITAE");
    expect_close(y.ASSE, x.ASSE, std::string(name) + " ASSE");
  }
  for (auto [x, y, name] :
       {std::tuple{a.rudder, b.rudder, "rudder"}, std::tuple{a.elevator, b.elevator, "elevator"}}) {
    expect_close(y.total_variation_degps, x.total_variation_degps, std::string(name) + " TV");
    expect_close(y.saturated_fraction, x.saturated_fraction, std::string(name) + " saturation");
  }
}

INSTANTIATE_TEST_SUITE_P(PaperCases, ConvergenceTest,
                         ::testing::Combine(::testing::Values(1, 4),
                                            ::testing::Values("bc", "smc", "bismc")));

TEST(SimulationTest, ControllerPeriodIsHonoured) {
  Scenario s = paper_case(1, "smc");
  s.timing.duration_s = 5;
  s.timing.control_period_s = 0.05;
  const SimulationResult r = simulate(s);
  ASSERT_EQ(r.trace.size(), 101u);
  EXPECT_NEAR(r.trace[1].time_s, 0.05, 1e-12);
}

TEST(SimulationTest, RunawayStateStopsWithTheTimeAndTheVariable) {
  // Ten times the thrust drives the vehicle far beyond any physical speed of an 11 kg AUV.
  Scenario s = test::open_loop_scenario(60.0);
  s.vehicle.thruster.thrust_coefficient_N_per_rpm2 *= 1e3;
  s.vehicle.thruster.max_rpm = 1e5;
  s.propeller_rpm = 1e4;
  try {
    simulate(s);
    FAIL() << "expected a SimulationError";
  } catch (const SimulationError& error) {
    EXPECT_GT(error.time_s(), 0.0);
    EXPECT_NE(std::string(error.what()).find("speed"), std::string::npos) << error.what();
  }
}

TEST(SimulationTest, PitchBeyondEightyFiveDegreesStops) {
  Scenario s = test::open_loop_scenario(60.0, 0.0, 30.0);  // full elevator, no controller
  s.vehicle.elevator.area_m2 *= 20;                        // absurd authority
  EXPECT_THROW(simulate(s), SimulationError);
}

TEST(SimulationTest, PrefilterSmoothsTheReferenceTheControllerSees) {
  Scenario raw = paper_case(1, "bismc");
  Scenario filtered = raw;
  filtered.heading_prefilter.time_constant_s = 2.0;
  // The prefilter is an option that changes the behaviour: slower heading response, larger IAE
  // against the raw reference.
  EXPECT_GT(simulate(filtered).metrics.heading_deg.IAE, simulate(raw).metrics.heading_deg.IAE + 20);
}

}  // namespace
}  // namespace auvsim

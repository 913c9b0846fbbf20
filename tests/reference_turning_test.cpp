// Reference schedules and the turning test.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/guidance/reference.hpp"
#include "auvsim/sim/turning_test.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

TEST(ReferenceTest, StepsHoldAndHaveZeroRates) {
  const ReferenceSchedule r(ReferenceSchedule::Kind::steps, {0, 30, 60}, {0, 2, -1});
  EXPECT_EQ(r.sample(-1).value, 0.0);
  EXPECT_EQ(r.sample(29.999).value, 0.0);
  EXPECT_EQ(r.sample(30).value, 2.0);
  EXPECT_EQ(r.sample(100).value, -1.0);
  EXPECT_EQ(r.sample(45).rate, 0.0);
}

TEST(ReferenceTest, BreakpointsInterpolateWithTheirSlope) {
  const ReferenceSchedule r(ReferenceSchedule::Kind::breakpoints, {0, 10, 20}, {0, 5, 5});
  EXPECT_DOUBLE_EQ(r.sample(4).value, 2.0);
  EXPECT_DOUBLE_EQ(r.sample(4).rate, 0.5);
  EXPECT_DOUBLE_EQ(r.sample(15).rate, 0.0);
  EXPECT_DOUBLE_EQ(r.sample(30).value, 5.0);
}

TEST(ReferenceTest, ASegmentHintNeverChangesASample) {
  // A run's ticks forward, then times at random (backwards, on breakpoints, before the first,
  // NaN), each with the hint the last call left and with a wrong one: always sample(t)'s bits.
  for (const auto kind : {ReferenceSchedule::Kind::steps, ReferenceSchedule::Kind::breakpoints}) {
    const ReferenceSchedule r(kind, {0.5, 30, 60, 90.25}, {0, 2, -1, 3});
    const auto same = [&](double t, std::size_t& hint) {
      const ReferenceSample a = r.sample(t), b = r.sample(t, hint);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.value), std::bit_cast<std::uint64_t>(b.value)) << t;
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.rate), std::bit_cast<std::uint64_t>(b.rate)) << t;
    };
    std::size_t hint = ReferenceSchedule::kNoSegment;
    for (int k = 0; k <= 12000; ++k) same(k * 0.01, hint);
    std::uint64_t state = 12345;
    for (int k = 0; k < 2000; ++k) {
      state = state * 6364136223846793005u + 1442695040888963407u;
      const double t = static_cast<double>(state >> 11) / 9007199254740992.0 * 120.0 - 10.0;
      same(t, hint);
      std::size_t wrong = (state >> 3) % 7;
      same(t, wrong);
    }
    for (double t : {0.5, 30.0, 60.0, 90.25, -1.0, std::nan("")}) same(t, hint);
  }
}

TEST(ReferenceTest, RejectsBadSchedules) {
  EXPECT_THROW(ReferenceSchedule(ReferenceSchedule::Kind::steps, {0, 0}, {1, 2}),
               std::invalid_argument);
  EXPECT_THROW(ReferenceSchedule(ReferenceSchedule::Kind::steps, {0}, {1, 2}),
               std::invalid_argument);
}

Scenario turning() { return load_scenario(test::source_path("data/scenarios/turning.toml")); }

TEST(TurningTest, MoreFinTurnsFasterAndTighter) {
  const TurningMeasures m10 = run_turning_test(turning(), 10).measures;
  const TurningMeasures m20 = run_turning_test(turning(), 20).measures;
  const TurningMeasures m30 = run_turning_test(turning(), 30).measures;
  EXPECT_GT(m20.steady_turn_rate_degps, m10.steady_turn_rate_degps);
  EXPECT_GT(m30.steady_turn_rate_degps, m20.steady_turn_rate_degps);
  EXPECT_LT(m20.turning_radius_m, m10.turning_radius_m);
  EXPECT_LT(m30.turning_radius_m, m20.turning_radius_m);
  EXPECT_LT(m30.tactical_diameter_m, m10.tactical_diameter_m);
}

TEST(TurningTest, SteadyCircleIsConsistent) {
  const TurningRun run = run_turning_test(turning(), 20);
  const TurningMeasures& m = run.measures;
  // A steady circle: the tactical diameter is about twice the steady radius (the approach
  // transient adds a little), and the transfer is about the radius.
  EXPECT_NEAR(m.tactical_diameter_m / (2 * m.turning_radius_m), 1.0, 0.1);
  EXPECT_NEAR(m.transfer_m / m.turning_radius_m, 1.0, 0.15);
  // Positive rudder gives a positive (starboard) yaw moment: ψ grows, y grows.
  EXPECT_GT(run.result.trace.back().vehicle.psi_rad, 0.0);
  EXPECT_GT(m.transfer_m, 0.0);
}

TEST(TurningTest, MirroredRudderGivesTheSameMeasures) {
  const TurningMeasures right = run_turning_test(turning(), 20).measures;
  const TurningMeasures left = run_turning_test(turning(), -20).measures;
  EXPECT_NEAR(left.turning_radius_m, right.turning_radius_m, 1e-9);
  EXPECT_NEAR(left.tactical_diameter_m, right.tactical_diameter_m, 1e-9);
  EXPECT_NEAR(left.advance_m, right.advance_m, 1e-9);
}

}  // namespace
}  // namespace auvsim

// The controllers' pieces written once over the value type (core/filters.hpp,
// control/common.hpp): eight lanes of a vector give, lane by lane, the bits of eight runs of
// the double instantiation, with each lane's own gains, on inputs that reach the boundary layer,
// the saturation of the conditional anti-windup and the filter's first sample.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "auvsim/analysis/metrics.hpp"
#include "auvsim/control/autopilot_lanes.hpp"
#include "auvsim/control/common.hpp"
#include "auvsim/core/counter_random.hpp"
#include "auvsim/core/sincos.hpp"

namespace {

using namespace auvsim;
using namespace auvsim::control;
using Lanes = trig::f64x8;
constexpr std::size_t kLanes = lane_count<Lanes>;

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

class BismcLoopLanesTest : public ::testing::TestWithParam<std::tuple<BismcForm, AntiWindup>> {};

TEST_P(BismcLoopLanesTest, EveryLaneIsTheScalarLoopBitForBit) {
  const auto [form, anti_windup] = GetParam();
  CounterRandom random(2026, 12, 24);
  const auto u = [&](double lo, double hi) { return lo + (hi - lo) * random.uniform(); };
  std::array<BismcLoopGains, kLanes> gains;
  BismcLoopGainsOf<Lanes> lane_gains;
  lane_gains.form = form;
  lane_gains.anti_windup = anti_windup;
  for (std::size_t l = 0; l < kLanes; ++l) {
    BismcLoopGains& g = gains[l];
    g = {u(0.2, 2),    u(0.05, 0.5), u(0.1, 1), u(0.05, 0.5), u(0.5, 5),
         u(0.01, 0.2), form,         u(1, 3),   anti_windup};
    set_lane(lane_gains, l, g);
  }
  std::array<BismcLoop, kLanes> loops{BismcLoop(gains[0]), BismcLoop(gains[1]), BismcLoop(gains[2]),
                                      BismcLoop(gains[3]), BismcLoop(gains[4]), BismcLoop(gains[5]),
                                      BismcLoop(gains[6]), BismcLoop(gains[7])};
  BismcLoopOf<Lanes> lanes(lane_gains);
  for (int tick = 0; tick < 2000; ++tick) {
    if (tick == 1200) {  // a reset: the filter takes its next input as its first
      for (BismcLoop& loop : loops) loop.reset();
      lanes.reset();
    }
    Lanes error{}, ref_rate{}, rate{}, dt{};
    AchievableAccelerationOf<Lanes> achievable;
    for (std::size_t l = 0; l < kLanes; ++l) {
      error[l] = u(-1, 1) * (tick % 300 < 150 ? 1.0 : 0.01);  // outside and inside the layer
      ref_rate[l] = u(-0.2, 0.2);
      rate[l] = u(-0.5, 0.5);
      dt[l] = tick % 500 == 7 ? 0.0 : 0.01 + 0.001 * static_cast<double>(l % 2);
      const double half_range = u(0.01, 2);  // often narrower than the command: saturated
      achievable.min[l] = u(-0.5, 0.5) - half_range;
      achievable.max[l] = achievable.min[l] + 2 * half_range;
    }
    const Lanes cmd = lanes.update(error, ref_rate, rate, dt, achievable);
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double expected = loops[l].update(error[l], ref_rate[l], rate[l], dt[l],
                                              {achievable.min[l], achievable.max[l]});
      ASSERT_EQ(bits(cmd[l]), bits(expected)) << "lane " << l << ", tick " << tick;
      ASSERT_EQ(bits(lanes.integral()[l]), bits(loops[l].integral())) << "lane " << l;
      ASSERT_EQ(bits(lanes.sliding_surface()[l]), bits(loops[l].sliding_surface()));
      ASSERT_EQ(bits(lanes.rate_reference()[l]), bits(loops[l].rate_reference()));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Forms, BismcLoopLanesTest,
    ::testing::Combine(::testing::Values(BismcForm::paper, BismcForm::lyapunov),
                       ::testing::Values(AntiWindup::none, AntiWindup::conditional)),
    [](const ::testing::TestParamInfo<std::tuple<BismcForm, AntiWindup>>& info) {
      return std::string(kBismcFormNames[static_cast<std::size_t>(std::get<0>(info.param))]) + "_" +
             std::string(kAntiWindupNames[static_cast<std::size_t>(std::get<1>(info.param))]);
    });

TEST(IntegratorLanesTest, ClampsAndHoldsLaneByLaneAsTheScalarIntegrator) {
  Lanes limit{};
  std::array<Integrator, kLanes> scalar{Integrator(0.3), Integrator(0.3), Integrator(1),
                                        Integrator(1),   Integrator(5),   Integrator(5),
                                        Integrator(),    Integrator()};
  for (std::size_t l = 0; l < kLanes; ++l) limit[l] = scalar[l].limit();
  IntegratorOf<Lanes> lanes(limit);
  CounterRandom random(7, 7, 7);
  for (int tick = 0; tick < 500; ++tick) {
    Lanes x{};
    Mask<Lanes> upper{}, lower{};
    for (std::size_t l = 0; l < kLanes; ++l) {
      x[l] = 4 * random.uniform() - 1.5;
      const int direction = static_cast<int>(tick + l) % 3 - 1;
      upper[l] = direction > 0 ? ~std::uint64_t{0} : 0;
      lower[l] = direction < 0 ? ~std::uint64_t{0} : 0;
      scalar[l].advance(x[l], 0.1, direction);
    }
    lanes.advance(x, Lanes{} + 0.1, upper, lower);
    for (std::size_t l = 0; l < kLanes; ++l) {
      ASSERT_EQ(bits(lanes.value()[l]), bits(scalar[l].value())) << "lane " << l;
    }
  }
}

}  // namespace

namespace {

// A lane body compiled for AVX2 or AVX-512 moves vector members with aligned instructions of
// their full width, so every object with such members must be aligned to the vector's size
// (core/value_type.hpp), wherever it lives: on the stack, in a std::optional or a std::vector.
TEST(LaneTypesTest, ABroadcastKeepsEveryBitOfItsValueNegativeZeroToo) {
  for (const double x : {-0.0, 0.0, -1.5, std::numeric_limits<double>::denorm_min(),
                         std::numeric_limits<double>::infinity()}) {
    const trig::f64x8 v = broadcast<trig::f64x8>(x);
    for (std::size_t i = 0; i < 8; ++i) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(v[i]), std::bit_cast<std::uint64_t>(x)) << x;
    }
    EXPECT_EQ(std::bit_cast<std::uint64_t>(broadcast<double>(x)), std::bit_cast<std::uint64_t>(x));
  }
}

TEST(LaneTypesTest, ObjectsWithVectorMembersAreAlignedToTheVectorsSize) {
  using auvsim::trig::f64x4;
  using auvsim::trig::f64x8;
  static_assert(alignof(auvsim::AutopilotLaneGroup<f64x8>) == 64);
  static_assert(alignof(auvsim::AutopilotLaneGroup<f64x4>) == 32);
  static_assert(alignof(auvsim::MetricsAccumulatorOf<f64x8>) == 64);
  static_assert(alignof(auvsim::MetricsSampleOf<f64x8>) == 64);
  static_assert(alignof(auvsim::control::BismcDepthLawOf<f64x8>) == 64);
  static_assert(alignof(auvsim::MeasurementOf<f64x8>) == 64);
  // The scalar instantiations keep a double's alignment.
  static_assert(alignof(auvsim::MeasurementOf<double>) == alignof(double));
  static_assert(alignof(auvsim::control::BismcDepthLaw) == alignof(double));
  std::vector<auvsim::MetricsAccumulatorOf<f64x8>> on_the_heap;
  for (int i = 0; i < 5; ++i) on_the_heap.emplace_back(auvsim::MetricsSpec{}, 10.0);
  for (const auto& m : on_the_heap) {
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(&m) % 64, 0u);
  }
}

}  // namespace

// Metrics on signals whose integrals are known exactly.
#include "auvsim/analysis/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "auvsim/sim/simulate.hpp"
#include "auvsim/sim/simulator.hpp"

namespace auvsim {
namespace {

std::vector<double> grid(double end, double dt) {
  std::vector<double> t;
  for (int k = 0; k * dt <= end + 1e-12; ++k) t.push_back(k * dt);
  return t;
}

TEST(MetricsTest, ConstantErrorHasExactIntegrals) {
  const std::vector<double> t = grid(200, 0.01);
  const std::vector<double> e(t.size(), -2.0);
  const TrackingMetrics m = tracking_metrics(t, e, 0, 120, {0, 30, 60, 90}, 0.5);
  EXPECT_NEAR(m.IAE, 240.0, 1e-9);  // |−2| × 120 s
  EXPECT_NEAR(m.AVE, 2.0, 1e-12);
  EXPECT_NEAR(m.ITAE, 2.0 * 120 * 120 / 2, 1e-6);  // ∫ 2t dt over 0–120 s: absolute time
  EXPECT_NEAR(m.ASSE, 2.0, 1e-12);
}

TEST(MetricsTest, LinearErrorIntegratesExactlyWithTrapezoids) {
  const std::vector<double> t = grid(10, 0.1);
  std::vector<double> e;
  for (double x : t) e.push_back(x);  // e = t
  const TrackingMetrics m = tracking_metrics(t, e, 2, 6, {}, 1.0);
  EXPECT_NEAR(m.IAE, (36.0 - 4.0) / 2, 1e-9);
  EXPECT_NEAR(m.ITAE, (216.0 - 8.0) / 3, 0.01);  // ∫ t² dt, trapezoid error O(dt²)
}

TEST(MetricsTest, AsseAveragesOnlyTheTailOfEachSegment) {
  const std::vector<double> t = grid(100, 0.01);
  std::vector<double> e;
  // A decaying error after each step at 0 and 50 s: large at first, 0.1 in the second half.
  for (double x : t) {
    const double since = std::fmod(x, 50.0);
    e.push_back(since < 25.0 ? 5.0 : 0.1);
  }
  const TrackingMetrics m = tracking_metrics(t, e, 0, 100, {0, 50}, 0.5);
  EXPECT_NEAR(m.ASSE, 0.1, 1e-3);  // the step at 25 s sits on a sample: half a sample's weight
  EXPECT_GT(m.AVE, 2.0);
}

TEST(MetricsTest, EmptyWindowGivesZeros) {
  const std::vector<double> t = grid(10, 0.1);
  const std::vector<double> e(t.size(), 1.0);
  const TrackingMetrics m = tracking_metrics(t, e, 20, 20, {}, 0.5);
  EXPECT_EQ(m.IAE, 0.0);
  EXPECT_EQ(m.AVE, 0.0);
}

TEST(MetricsTest, SquareWaveFinChattersAndSaturatedFinCounts) {
  const std::vector<double> t = grid(10, 0.01);
  std::vector<double> chatter, slow, saturated;
  for (std::size_t k = 0; k < t.size(); ++k) {
    chatter.push_back(k % 2 == 0 ? 0.01 : -0.01);                  // 50 Hz square wave
    slow.push_back(0.1 * std::sin(2 * 3.14159265 * 0.05 * t[k]));  // 0.05 Hz
    saturated.push_back(0.5);
  }
  const FinMetrics c = fin_metrics(t, chatter, 0.5);
  const FinMetrics s = fin_metrics(t, slow, 0.5);
  EXPECT_NEAR(c.total_variation_degps, 0.02 * 180 / 3.14159265358979 * 1000 / 10, 1.0);
  EXPECT_GT(c.high_frequency_share, 0.9);
  EXPECT_LT(s.high_frequency_share, 0.1);
  EXPECT_EQ(c.saturated_fraction, 0.0);
  EXPECT_NEAR(fin_metrics(t, saturated, 0.5).saturated_fraction, 1.0, 1e-9);
}

}  // namespace
}  // namespace auvsim

namespace auvsim {
namespace {

// A vehicle holding ψ = 0 while the reference steps 0 → 20° at 30 s: the error is exactly 0
// before the step and 20° after it. The step is a discontinuity, not a one-tick ramp, so IAE
// over 0–60 s is exactly 600 deg·s and the first segment's ASSE is exactly 0.
TEST(MetricsTest, ReferenceStepIsADiscontinuity) {
  Scenario s;
  s.guidance.heading =
      ReferenceSchedule(ReferenceSchedule::Kind::steps, {0, 30}, {0, 0.349065850398866});
  s.guidance.depth = ReferenceSchedule(ReferenceSchedule::Kind::steps, {0}, {0});
  s.metrics.heading_end_s = 60;
  s.metrics.depth_end_s = 60;
  s.metrics.asse_tail_fraction = 0.5;
  std::vector<LogRecord> trace;
  for (int k = 0; k <= 6000; ++k) {
    LogRecord& sample = trace.emplace_back();
    sample.time_s = k * 0.01;
    sample.tick = static_cast<std::size_t>(k);
    sample.psi_reference_rad = s.guidance.heading.sample(sample.time_s).value;
  }
  const RunMetrics m = compute_metrics(metrics_spec(s), trace);
  EXPECT_NEAR(m.heading_deg.IAE, 600.0, 1e-9);
  // Tails 15–30 s (error 0) and 45–60 s (error 20°): mean 10°.
  EXPECT_NEAR(m.heading_deg.ASSE, 10.0, 1e-9);
  EXPECT_EQ(m.depth_m.IAE, 0.0);
}

// Streaming and batch give the same numbers, bit for bit, whatever the feeding order of calls.
TEST(MetricsTest, StreamingAccumulatorEqualsTheBatchFunctions) {
  std::vector<double> t, e;
  for (int k = 0; k <= 500; ++k) {
    t.push_back(k * 0.1);
    e.push_back(std::sin(0.37 * k) * std::exp(-0.01 * k));
  }
  TrackingAccumulator streaming(2.0, 45.0, {10.0, 30.0}, 0.5);
  for (std::size_t k = 0; k < t.size(); ++k) streaming.add(t[k], e[k]);
  const TrackingMetrics a = streaming.result();
  const TrackingMetrics b = tracking_metrics(t, e, 2.0, 45.0, {10.0, 30.0}, 0.5);
  EXPECT_EQ(a.IAE, b.IAE);
  EXPECT_EQ(a.ITAE, b.ITAE);
  EXPECT_EQ(a.ASSE, b.ASSE);
  EXPECT_GT(a.IAE, 0);
  // Against an independent reference: trapezoid sums over the window [2, 45] (samples 20 …
  // 450) and over the three segments' tails [6, 10], [20, 30], [37.5, 45], which all fall on
  // sample times, so no interpolation is needed.
  const auto trapezoid = [&](std::size_t from, std::size_t to, bool weighted) {
    double sum = 0;
    for (std::size_t k = from + 1; k <= to; ++k) {
      const double f0 = std::abs(e[k - 1]) * (weighted ? t[k - 1] : 1.0);
      const double f1 = std::abs(e[k]) * (weighted ? t[k] : 1.0);
      sum += 0.5 * (f0 + f1) * (t[k] - t[k - 1]);
    }
    return sum;
  };
  EXPECT_NEAR(a.IAE, trapezoid(20, 450, false), 1e-12);
  EXPECT_NEAR(a.AVE, trapezoid(20, 450, false) / 43.0, 1e-12);
  EXPECT_NEAR(a.ITAE, trapezoid(20, 450, true), 1e-10);
  const double tails =
      trapezoid(60, 100, false) + trapezoid(200, 300, false) + trapezoid(375, 450, false);
  EXPECT_NEAR(a.ASSE, tails / (4.0 + 10.0 + 7.5), 1e-12);
}

}  // namespace
}  // namespace auvsim

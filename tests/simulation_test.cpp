// The simulation loop: determinism, re-entrancy, step convergence, divergence detection.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <thread>

#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/io/outputs.hpp"
#include "auvsim/sim/simulate.hpp"
#include "auvsim/sim/simulator.hpp"
#include "auvsim/sim/trace_recorder.hpp"
#include "file_edit_support.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

using test::paper_case;

bool same_vehicle(const VehicleLog& a, const VehicleLog& b) {
  return test::vehicle_log_values(a) == test::vehicle_log_values(b);
}

bool identical(const std::vector<LogRecord>& a, const std::vector<LogRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].time_s != b[k].time_s || !same_vehicle(a[k].vehicle, b[k].vehicle)) return false;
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
//
// The comparison runs over an ensemble: the paper case with its initial heading offset by
// whole µrad about its own (the middle member is the case itself). A continuous law (BC,
// BISMC) must meet the bound in every member. SMC's true sign() decides each tick's switching
// direction from the sign of s; where a sample of s falls within the integration error of zero,
// halving the step flips that decision and the run goes on along a neighbouring trajectory
// whose metrics differ by up to about 1 %, as a 1 µrad offset of the initial heading does
// (docs/performance.md, "Convergence of a switching law"). A single SMC run's metrics are
// therefore draws from a distribution, and the bound holds for its mean: halving the step moves
// the ensemble mean of every metric by less than 0.1 % plus three standard errors of the paired
// change (25 members).
/// The name of metric i of run_metric_values().
std::string_view metric_name(std::size_t i) { return run_metric_fields()[i].name; }

/// |coarse − fine| in units of the tolerance 1e-3·max(|fine|, 0.1) + 1e-4 (< 1 passes).
double change_in_tolerances(double fine, double coarse) {
  return std::abs(coarse - fine) / (1e-3 * std::max(std::abs(fine), 1e-1) + 1e-4);
}

class ConvergenceTest : public ::testing::TestWithParam<std::tuple<int, std::string>> {};

TEST_P(ConvergenceTest, HalvingThePlantStepChangesEveryMetricByLessThanPointOnePercent) {
  const auto [number, family] = GetParam();
  const bool switching_law = family == "smc";
  const int members = switching_law ? 25 : 9;
  // [metric][member]: the metric at the step (coarse) and at half of it (fine).
  std::vector<std::vector<double>> coarse_values(run_metric_fields().size()),
      fine_values(run_metric_fields().size());
  for (int member = 0; member < members; ++member) {
    Scenario coarse = paper_case(number, family);
    coarse.initial.psi_rad += (member - members / 2) * 1e-6;
    Scenario fine = coarse;
    fine.timing.plant_step_s = coarse.timing.plant_step_s / 2;
    const std::vector<double> a = run_metric_values(simulate(coarse).metrics),
                              b = run_metric_values(simulate(fine).metrics);
    for (std::size_t i = 0; i < a.size(); ++i) {
      coarse_values[i].push_back(a[i]);
      fine_values[i].push_back(b[i]);
      if (!switching_law) {
        EXPECT_LT(change_in_tolerances(b[i], a[i]), 1.0)
            << metric_name(i) << ", member " << member << ": " << a[i] << " at the step, " << b[i]
            << " at half the step";
      }
    }
  }
  if (!switching_law) return;
  for (std::size_t i = 0; i < run_metric_fields().size(); ++i) {
    double mean_coarse = 0, mean_fine = 0;
    for (int k = 0; k < members; ++k) {
      mean_coarse += coarse_values[i][k] / members;
      mean_fine += fine_values[i][k] / members;
    }
    double variance = 0;  // of the paired change coarse − fine
    for (int k = 0; k < members; ++k) {
      const double d = coarse_values[i][k] - fine_values[i][k] - (mean_coarse - mean_fine);
      variance += d * d / (members - 1);
    }
    const double three_standard_errors = 3 * std::sqrt(variance / members);
    const double tolerance = 1e-3 * std::max(std::abs(mean_fine), 1e-1) + 1e-4;
    EXPECT_LT(std::abs(mean_coarse - mean_fine), tolerance + three_standard_errors)
        << metric_name(i) << ": ensemble mean " << mean_coarse << " at the step, " << mean_fine
        << " at half the step (3 standard errors " << three_standard_errors << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(PaperCases, ConvergenceTest,
                         ::testing::Combine(::testing::Values(1, 4),
                                            ::testing::Values("bc", "smc", "bismc")));

TEST(SimulationTest, ControllerPeriodIsHonoured) {
  Scenario s = paper_case(1, "smc");
  s.timing.duration_s = 5;
  s.timing.control_period_s = 0.05;
  s.timing.log_period_s = 0.05;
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

TEST(SimulationTest, DivergenceNamesTheScenarioFile) {
  Scenario s = test::open_loop_scenario(60.0, 0.0, 30.0);
  s.vehicle.elevator.area_m2 *= 20;
  s.file = "dives.toml";
  try {
    simulate(s);
    FAIL() << "expected a SimulationError";
  } catch (const SimulationError& error) {
    EXPECT_EQ(error.file(), "dives.toml");
    EXPECT_EQ(std::string(error.what()).rfind("dives.toml: at t = ", 0), 0u) << error.what();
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
  filtered.guidance.heading_prefilter.time_constant_s = 2.0;
  // The prefilter is an option that changes the behaviour: slower heading response, larger IAE
  // against the raw reference.
  EXPECT_GT(simulate(filtered).metrics.heading_deg.IAE, simulate(raw).metrics.heading_deg.IAE + 20);
}

// --- the Simulator and its sinks ------------------------------------------------------------

TEST(SimulatorTest, SteppingByHandGivesTheSameRunAsSimulate) {
  const Scenario s = paper_case(4, "bismc");
  const SimulationResult whole = simulate(s);
  Simulator simulator = make_simulator(s);
  TraceRecorder trace(1);
  MetricsAccumulator metrics(metrics_spec(s), s.timing.duration_s);
  simulator.add_sink(trace);
  simulator.add_sink(metrics);
  simulator.advance_to(50.0);
  EXPECT_NEAR(simulator.time_s(), 50.0, 1e-9);
  EXPECT_EQ(trace.records().size(), 5000u);  // ticks 0 … 4999 logged, the state is at 50 s
  while (!simulator.done()) simulator.step();
  EXPECT_THROW(simulator.step(), std::logic_error);
  EXPECT_TRUE(identical(trace.records(), whole.trace));
  EXPECT_EQ(metrics.result().heading_deg.IAE, whole.metrics.heading_deg.IAE);
  EXPECT_EQ(metrics.result().depth_m.ITAE, whole.metrics.depth_m.ITAE);
  EXPECT_EQ(simulator.state()[kZ], whole.trace.back().vehicle.z_m);
}

TEST(SimulatorTest, MetricsOnlyRunsKeepNoTraceAndGiveTheSameMetrics) {
  const Scenario s = paper_case(2, "smc");
  SimulationOptions metrics_only;
  metrics_only.keep_trace = false;
  const SimulationResult lean = simulate(s, metrics_only);
  const SimulationResult full = simulate(s);
  EXPECT_TRUE(lean.trace.empty());
  EXPECT_EQ(lean.metrics.heading_deg.IAE, full.metrics.heading_deg.IAE);
  EXPECT_EQ(lean.metrics.depth_m.ASSE, full.metrics.depth_m.ASSE);
  EXPECT_EQ(lean.metrics.rudder.total_variation_degps, full.metrics.rudder.total_variation_degps);
}

TEST(SimulatorTest, TheTraceIsKeptAtTheLogPeriodOnly) {
  // Memory is bounded by what is logged: 200 s at a 1 s log period is 201 records, not 20 001.
  Scenario s = paper_case(1, "bc");
  s.timing.log_period_s = 1.0;
  const SimulationResult r = simulate(s);
  ASSERT_EQ(r.trace.size(), 201u);
  EXPECT_DOUBLE_EQ(r.trace[7].time_s, 7.0);
  const SimulationResult every_tick = simulate(paper_case(1, "bc"));
  EXPECT_EQ(r.trace[7].vehicle.x_m, every_tick.trace[700].vehicle.x_m);
  EXPECT_EQ(r.metrics.heading_deg.IAE, every_tick.metrics.heading_deg.IAE);  // metrics every tick
}

TEST(SimulatorTest, ScenariosBuiltInCodeAreValidatedBeforeTheRun) {
  Scenario s = paper_case(1, "bc");
  s.metrics.asse_tail_fraction = 1.5;
  EXPECT_THROW(simulate(s), InputError);
  s = paper_case(1, "bc");
  s.metrics.heading_end_s = -1;
  EXPECT_THROW(simulate(s), InputError);
  s = paper_case(4, "bc");
  s.current.sample_period_s = 0;
  EXPECT_THROW(simulate(s), InputError);
  // The current itself refuses a config its validate() refuses, for code that builds one.
  EXPECT_THROW(CurrentField(s.current, 1, 10), InvalidParameterError);
}

TEST(SimulatorTest, UserCallbacksSeeEveryTickInOrder) {
  Scenario s = paper_case(1, "bismc");
  s.timing.duration_s = 2.0;
  std::size_t calls = 0;
  bool in_order = true;
  CallbackSink callback([&](const LogRecord& r) {
    in_order = in_order && r.tick == calls;
    ++calls;
  });
  simulate(s, {}, {&callback});
  EXPECT_EQ(calls, 201u);
  EXPECT_TRUE(in_order);
}

TEST(SimulatorTest, CsvSinkStreamsTheSameFileAsTheRecordedTrace) {
  Scenario s = paper_case(3, "bismc");
  s.timing.duration_s = 20.0;
  const auto dir = std::filesystem::temp_directory_path() / "auvsim_csv_sink_test";
  std::filesystem::remove_all(dir);
  const std::string path = (dir / "trace.csv").string();
  {
    CsvTraceSink csv(path, 7);  // a stride that does not divide the run: the last row is added
    const SimulationResult r = simulate(s, {}, {&csv});
    EXPECT_EQ(test::read_text(path), trace_to_csv(r.trace, 7));
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  {
    // A run that stops early leaves no file behind.
    CsvTraceSink csv((dir / "unfinished.csv").string());
    Simulator simulator = make_simulator(s);
    simulator.add_sink(csv);
    simulator.advance_to(1.0);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "unfinished.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "unfinished.csv.partial"));
}

}  // namespace
}  // namespace auvsim

namespace auvsim {
namespace {

// Sensor errors reach the autopilot only. BISMC's integral drives the *measured* heading to the
// reference, so with a heading bias b the true heading settles at ψ_d − b; the log is the truth.
TEST(SensorNoise, AHeadingBiasShiftsTheTrueHeadingByMinusTheBias) {
  Scenario s = paper_case(1, "bismc");
  s.timing.duration_s = 55;  // 25 s after the 30 s step, before the next one
  const double bias = deg_to_rad(2.0);
  s.sensors.heading_bias_rad = bias;
  const SimulationResult r = simulate(s);
  const LogRecord& last = r.trace.back();
  EXPECT_NEAR(wrap_angle(last.vehicle.psi_rad - last.psi_reference_rad), -bias, 1e-4);
  Scenario clean = paper_case(1, "bismc");
  clean.timing.duration_s = 55;
  const SimulationResult clean_run = simulate(clean);
  const LogRecord& clean_last = clean_run.trace.back();
  EXPECT_NEAR(wrap_angle(clean_last.vehicle.psi_rad - clean_last.psi_reference_rad), 0.0, 1e-4);
}

TEST(SensorNoise, WhiteNoiseIsSeededAndZeroNoiseChangesNothing) {
  Scenario s = paper_case(2, "smc");
  s.timing.duration_s = 40;
  const SimulationResult clean = simulate(s);
  Scenario zero = s;
  zero.sensors = SensorNoise{};  // all zero: the measurement untouched, bit for bit
  EXPECT_TRUE(identical(simulate(zero).trace, clean.trace));
  s.sensors.depth_white_m = 0.05;
  s.sensors.rate_white_radps = deg_to_rad(0.5);
  const SimulationResult a = simulate(s), b = simulate(s);
  EXPECT_TRUE(identical(a.trace, b.trace));
  EXPECT_FALSE(identical(a.trace, clean.trace));
  Scenario other_seed = s;
  other_seed.seed += 1;
  EXPECT_FALSE(identical(simulate(other_seed).trace, a.trace));
}

TEST(SensorNoise, TheScenarioFileReadsAndChecksTheSensorsTable) {
  const std::string path = test::source_path("data/scenarios/case1.toml");
  std::string text =
      test::read_text(path) + "\n[sensors]\nheading_bias_deg = 1.5\ndepth_white_m = 0.02\n";
  const Scenario s = load_scenario_from_text(text, path);
  EXPECT_NEAR(s.sensors.heading_bias_rad, deg_to_rad(1.5), 1e-15);
  EXPECT_EQ(s.sensors.depth_white_m, 0.02);
  try {
    load_scenario_from_text(test::read_text(path) + "\n[sensors]\ndepth_white_m = -1\n", path);
    FAIL() << "a negative standard deviation was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "sensors.depth_white_m");
    EXPECT_GT(e.line(), 0);
  }
}

}  // namespace
}  // namespace auvsim

// Lockstep lanes (model/sprite200_lanes.hpp) and lockstep runs (sim/lockstep.hpp): the lanes do
// the scalar plant's arithmetic, so every result must equal the scalar path's bit for bit.
#include "auvsim/sim/lockstep.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "auvsim/control/bismc.hpp"
#include "auvsim/core/counter_random.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/model/sprite200_lanes.hpp"
#include "auvsim/sim/simulate.hpp"
#include "auvsim/sim/simulator.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

using test::paper_case;

void expect_same_bits(const RunMetrics& expected, const RunMetrics& actual,
                      const std::string& what) {
  const std::vector<double> a = run_metric_values(expected), b = run_metric_values(actual);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i]))
        << what << ": " << run_metric_fields()[i].name << " " << a[i] << " vs " << b[i];
  }
}

TEST(LockstepTest, EveryLaneIsTheScalarRk4StepBitForBit) {
  const Vehicle vehicle = load_vehicle(test::source_path("data/vehicles/sprite200.toml"));
  const Sprite200Model model(vehicle);
  // States spread over the envelope, fins at and beyond their stops, one lane turning more
  // than 1/32 rad in the step (its stage trigonometry falls back to std::sin/std::cos).
  CounterRandom random(2024, 7, 0);
  PlantLanes lanes{};
  std::vector<PlantState> states(kPlantLanes);
  std::vector<PlantInput> inputs(kPlantLanes);
  std::vector<std::array<Vector3, 3>> currents(kPlantLanes);
  const double limit = vehicle.servo.max_angle_rad;
  for (std::size_t l = 0; l < kPlantLanes; ++l) {
    const auto u = [&](double lo, double hi) { return lo + (hi - lo) * random.uniform(); };
    PlantState& s = states[l];
    s = {u(-50, 50),   u(-50, 50),   u(0, 60),         u(-1.2, 1.2),
         u(-10, 10),   u(-0.5, 3),   u(-0.4, 0.4),     u(-0.4, 0.4),
         u(-0.5, 0.5), u(-0.8, 0.8), u(-limit, limit), u(-limit, limit)};
    if (l == 1) s[kRudder] = limit;  // at the stop, pushed further out below
    if (l == 2) s[kElevator] = -limit;
    if (l == 3) s[kR] = 5.0;  // 0.05 rad per step of yaw
    inputs[l] = {u(-1, 1), u(-1, 1), u(0, 60)};
    if (l == 1) inputs[l].rudder_command_rad = 1.0;
    if (l == 2) inputs[l].elevator_command_rad = -1.0;
    for (Vector3& c : currents[l]) c = {u(-1, 1), u(-1, 1), u(-0.3, 0.3)};
    set_plant_lane(lanes, l, s, inputs[l], currents[l][0], currents[l][1], currents[l][2],
                   model.stage_base(s));
  }
  const double h = 0.01;
  for (LaneBody body : test::available_lane_bodies()) {
    SCOPED_TRACE(std::string(lane_body_name(body)));
    PlantLanes stepped = lanes;
    rk4_step_lanes(model.constants(), stepped, h, body);
    for (std::size_t l = 0; l < kPlantLanes; ++l) {
      const auto current_at = [&](double t) {
        return t == 0 ? currents[l][0] : t == 0.5 * h ? currents[l][1] : currents[l][2];
      };
      const PlantState expected = rk4_step(model, states[l], inputs[l], current_at, 0.0, h);
      const PlantState actual = plant_lane_state(stepped, l);
      for (int i = 0; i < kStateSize; ++i) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(expected[i]),
                  std::bit_cast<std::uint64_t>(actual[i]))
            << "lane " << l << ", " << Sprite200Model::state_layout()[i].name;
      }
    }
  }
}

/// Each block run alone (simulate(), metrics only) and in lockstep on every lane body, its
/// durations set to 60 s: every run's metrics the same bits; `check(block, i, run)` for the rest.
template <class Check>
void expect_blocks_give_simulate_bits(std::initializer_list<std::vector<Scenario>*> blocks,
                                      const Check& check) {
  SimulationOptions metrics_only;
  metrics_only.keep_trace = false;
  for (std::vector<Scenario>* block : blocks) {
    for (Scenario& s : *block) s.timing.duration_s = 60;
    std::vector<RunMetrics> alone;
    for (const Scenario& s : *block) alone.push_back(simulate(s, metrics_only).metrics);
    for (LaneBody body : test::available_lane_bodies()) {
      SCOPED_TRACE(std::string(lane_body_name(body)));
      const std::vector<LockstepRun> runs = simulate_lockstep(*block, body);
      ASSERT_EQ(runs.size(), block->size());
      for (std::size_t i = 0; i < block->size(); ++i) {
        ASSERT_TRUE(runs[i].metrics.has_value()) << i << ": " << runs[i].error->what();
        check(block, i, runs[i]);
        expect_same_bits(alone[i], *runs[i].metrics, (*block)[i].name + " " + std::to_string(i));
      }
    }
  }
}

/// `base` with a thousand times the thrust, from the file "runaway.toml": the same plant
/// constants as the other runs (thrust is an input), so it diverges inside the lanes, past
/// 20 m/s.
Scenario runaway(Scenario base) {
  base.vehicle.thruster.thrust_coefficient_N_per_rpm2 *= 1e3;
  base.vehicle.thruster.max_rpm = 1e5;
  base.propeller_rpm = 1e4;
  base.file = "runaway.toml";
  return base;
}

/// Run 1 of `runs` (of `scenarios`, 40 s each, the second file "runaway.toml") failed with the
/// error it gives alone, after as many ticks in lanes as it took alone; runs 0 and 2 went on
/// to their ends with simulate()'s bits.
void expect_the_runaway_fails_as_alone(const std::vector<Scenario>& scenarios,
                                       const std::vector<LockstepRun>& runs) {
  ASSERT_TRUE(runs[1].error.has_value());
  EXPECT_FALSE(runs[1].metrics.has_value());
  EXPECT_GT(runs[1].ticks_in_lanes, 0u);
  EXPECT_EQ(runs[1].error->file(), "runaway.toml");
  try {
    simulate(scenarios[1]);
    FAIL() << "expected a SimulationError";
  } catch (const SimulationError& error) {
    EXPECT_STREQ(error.what(), runs[1].error->what());
    EXPECT_EQ(error.time_s(), runs[1].error->time_s());
    // The lanes stepped every tick the run took alone, the one that left the bounds included.
    EXPECT_NEAR(static_cast<double>(runs[1].ticks_in_lanes) * 0.01, error.time_s(), 1e-9);
  }
  SimulationOptions metrics_only;
  metrics_only.keep_trace = false;
  for (std::size_t i : {0u, 2u}) {
    ASSERT_TRUE(runs[i].metrics.has_value());
    EXPECT_EQ(runs[i].ticks_in_lanes, 4000u);
    expect_same_bits(simulate(scenarios[i], metrics_only).metrics, *runs[i].metrics,
                     "scenario " + std::to_string(i));
  }
}

TEST(LockstepTest, RunsGiveSimulateMetricsBitForBit) {
  // Two blocks, the second partly filled; every family, every current model. A run with
  // another plant (a model error) in the first block, one whose current switches on inside a
  // step and one with two RK4 substeps per tick in the second take those ticks alone.
  std::vector<Scenario> scenarios;
  for (int seed = 1; seed <= 4; ++seed) {
    Scenario s = paper_case(4, "bismc");
    s.seed = static_cast<std::uint64_t>(seed);
    scenarios.push_back(s);
  }
  Scenario model_error = paper_case(4, "smc");
  model_error.vehicle.hydro.N_rr *= 1.2;
  scenarios.push_back(model_error);
  scenarios.push_back(paper_case(1, "bc"));
  scenarios.push_back(paper_case(2, "smc"));
  scenarios.push_back(paper_case(3, "bismc"));
  Scenario off_tick = paper_case(2, "bismc");
  off_tick.current.start_s = 30.004;
  scenarios.push_back(off_tick);
  Scenario substeps = paper_case(3, "bc");
  substeps.timing.plant_step_s = 0.005;
  scenarios.push_back(substeps);
  for (Scenario& s : scenarios) s.timing.duration_s = 60;
  scenarios[9].metrics.heading_end_s = 45;

  SimulationOptions metrics_only;
  metrics_only.keep_trace = false;
  std::vector<RunMetrics> alone;
  for (const Scenario& s : scenarios) alone.push_back(simulate(s, metrics_only).metrics);
  std::vector<LockstepRun> runs;
  for (LaneBody body : test::available_lane_bodies()) {
    SCOPED_TRACE(std::string(lane_body_name(body)));
    runs = simulate_lockstep(scenarios, body);
    ASSERT_EQ(runs.size(), scenarios.size());
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      ASSERT_TRUE(runs[i].metrics.has_value()) << i << ": " << runs[i].error->what();
      EXPECT_FALSE(runs[i].error.has_value());
      expect_same_bits(alone[i], *runs[i].metrics, "scenario " + std::to_string(i));
    }
  }
  // Which ticks took the lanes: every tick of a plain run (6000 in 60 s), all but the one
  // containing the switch-on, none with substeps or another plant than the block's first.
  for (std::size_t i : {0u, 1u, 2u, 3u, 5u, 6u, 7u}) EXPECT_EQ(runs[i].ticks_in_lanes, 6000u) << i;
  EXPECT_EQ(runs[4].ticks_in_lanes, 0u);  // another plant than its block's first
  EXPECT_EQ(runs[8].ticks_in_lanes, 5999u);
  EXPECT_EQ(runs[9].ticks_in_lanes, 0u);
  // The cases share their metrics' windows, segments and tick times: the first block takes its
  // metrics in lanes, whatever the families; the second has a run with its own heading window,
  // so each of its runs keeps its own accumulator.
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].metrics_in_lanes, i < 8) << i;
  // Mixed families: no block takes its whole tick in lanes.
  for (const LockstepRun& run : runs) EXPECT_FALSE(run.tick_in_lanes);
}

TEST(LockstepTest, AutopilotsInLanesGiveSimulateMetricsBitForBit) {
  // Blocks whose runs all use BISMC on both axes decide in lanes (control/autopilot_lanes.hpp),
  // each lane with its own gains, autopilot vehicle, sensors and guidance law; the metrics
  // equal simulate()'s on every lane body, and a mixed block keeps its autopilots alone.
  using control::BismcDepthGains;
  using control::BismcHeadingGains;
  CounterRandom random(2026, 12, 25);
  const auto scale = [&] { return 0.7 + 0.6 * random.uniform(); };
  const auto own_gains = [&](Scenario& s) {
    BismcHeadingGains& h = s.heading.gains.of<BismcHeadingGains>();
    h.k1 *= scale();
    h.E *= scale();
    h.P *= scale();
    BismcDepthGains& d = s.depth.gains.of<BismcDepthGains>();
    d.outer_P *= scale();
    d.outer_M *= scale();
    d.inner_k1 *= scale();
    d.inner_E *= scale();
  };
  // Block 1: Case 4 with each lane's own gains; a lane with sensor errors, one whose autopilot
  // assumes another vehicle than its plant (a model error: its plant steps alone), one with
  // a current from another seed.
  std::vector<Scenario> case4;
  for (int i = 0; i < 8; ++i) {
    Scenario s = paper_case(4, "bismc");
    s.seed = static_cast<std::uint64_t>(10 + i);
    own_gains(s);
    case4.push_back(s);
  }
  case4[2].sensors.heading_white_rad = 0.01;
  case4[2].sensors.depth_bias_m = 0.2;
  case4[2].sensors.rate_white_radps = 0.002;
  case4[5].autopilot_vehicle = case4[5].vehicle;
  case4[5].vehicle.hydro.N_rr *= 1.2;
  // A lane whose references keep their value at one of the block's common step times (at 30 s
  // for heading, 50 s for depth) while the others' step: its metrics take no left limit there.
  case4[6].guidance.heading = ReferenceSchedule(ReferenceSchedule::Kind::steps, {0, 30, 60, 90},
                                                {0, 0, deg_to_rad(25), deg_to_rad(5)});
  case4[6].guidance.depth =
      ReferenceSchedule(ReferenceSchedule::Kind::steps, {0, 50, 100, 150}, {0, 0, -20, -15});
  // Block 2 (5 runs): the lyapunov forms, conditional anti-windup, the filtered θ̇_d.
  std::vector<Scenario> forms;
  for (int i = 0; i < 5; ++i) {
    Scenario s = paper_case(2, "bismc");
    own_gains(s);
    s.heading.gains.of<BismcHeadingGains>().form = control::BismcForm::lyapunov;
    BismcDepthGains& d = s.depth.gains.of<BismcDepthGains>();
    d.inner_form = control::BismcForm::lyapunov;
    d.inner_anti_windup = control::AntiWindup::conditional;
    d.theta_d_rate = control::PitchRateMethod::filtered;
    forms.push_back(s);
  }
  // Block 3 (3 runs): path following (adaptive LOS) on the lawnmower, the zero θ̇_d.
  std::vector<Scenario> paths;
  for (int i = 0; i < 3; ++i) {
    Scenario s =
        load_scenario(test::source_path("data/scenarios/paths/sprite200-lawnmower-current.toml"));
    own_gains(s);
    s.depth.gains.of<BismcDepthGains>().theta_d_rate = control::PitchRateMethod::zero;
    paths.push_back(s);
  }
  // Block 4: BISMC and SMC mixed: the autopilots run alone (the metrics still in lanes).
  std::vector<Scenario> mixed{paper_case(4, "bismc"), paper_case(4, "smc")};

  expect_blocks_give_simulate_bits(
      {&case4, &forms, &paths, &mixed},
      [&](const std::vector<Scenario>* block, std::size_t i, const LockstepRun& run) {
        EXPECT_EQ(run.autopilot_in_lanes, block != &mixed) << i;
        EXPECT_TRUE(run.metrics_in_lanes) << i;
        // Only the forms' block takes its whole tick in lanes: the first has sensor errors and
        // another plant, the third path metrics, the fourth mixed families.
        EXPECT_EQ(run.tick_in_lanes, block == &forms) << i;
      });
}

TEST(LockstepTest, WholeTicksInLanesGiveSimulateMetricsBitForBit) {
  // Blocks whose every part runs in lanes (sim/lockstep_lanes.hpp): the plants' states stay in
  // the lanes from the first tick to the last. Each lane its own gains and propeller speed;
  // the current switching on at a tick (Case 4 at 30 s) or another tick, or never; a lane
  // whose references hold at a common step time; a partly filled block of other cases.
  using control::BismcDepthGains;
  using control::BismcHeadingGains;
  CounterRandom random(2026, 12, 26);
  const auto scale = [&] { return 0.8 + 0.4 * random.uniform(); };
  std::vector<Scenario> full;
  for (int i = 0; i < 8; ++i) {
    Scenario s = paper_case(4, "bismc");
    s.seed = static_cast<std::uint64_t>(100 + i);
    s.heading.gains.of<BismcHeadingGains>().k1 *= scale();
    s.depth.gains.of<BismcDepthGains>().inner_k1 *= scale();
    s.propeller_rpm *= scale();
    full.push_back(s);
  }
  full[3].current.start_s = 12.5;
  full[6].guidance.heading = ReferenceSchedule(ReferenceSchedule::Kind::steps, {0, 30, 60, 90},
                                               {0, 0, deg_to_rad(25), deg_to_rad(5)});
  std::vector<Scenario> partial{paper_case(1, "bismc"), paper_case(2, "bismc"),
                                paper_case(3, "bismc")};
  // Every run on the same schedules (a campaign over seeds): the block's guidance runs once.
  std::vector<Scenario> same_schedules;
  for (int i = 0; i < 8; ++i) {
    Scenario s = paper_case(4, "bismc");
    s.seed = static_cast<std::uint64_t>(200 + i);
    s.guidance.heading_prefilter.time_constant_s = 1.5;
    s.heading.gains.of<BismcHeadingGains>().E *= scale();
    same_schedules.push_back(s);
  }
  // A current whose speed and heading change during the run (the `changing` model): its parts
  // are taken whole every tick.
  std::vector<Scenario> changing;
  for (int i = 0; i < 3; ++i) {
    Scenario s = paper_case(2, "bismc");
    s.current.model = CurrentModel::changing;
    s.current.speed_mps = 0.2;
    s.current.final_speed_mps = 0.5 + 0.1 * i;
    s.current.speed_change_s = 15;
    s.current.speed_time_constant_s = 5 * i;
    s.current.final_heading_rad = deg_to_rad(120.0);
    s.current.heading_change_s = 25;
    s.current.heading_time_constant_s = 8;
    changing.push_back(s);
  }
  // A current switching on inside a step: that block takes its ticks as before.
  std::vector<Scenario> inside_a_step{paper_case(4, "bismc"), paper_case(4, "bismc")};
  inside_a_step[1].current.start_s = 30.004;

  expect_blocks_give_simulate_bits(
      {&full, &partial, &same_schedules, &changing, &inside_a_step},
      [&](const std::vector<Scenario>* block, std::size_t i, const LockstepRun& run) {
        EXPECT_EQ(run.tick_in_lanes, block != &inside_a_step) << i;
        EXPECT_EQ(run.ticks_in_lanes, block != &inside_a_step || i == 0 ? 6000u : 5999u) << i;
      });
}

TEST(LockstepTest, ARunDivergingInAWholeTickBlockFailsAsAloneAndTheOthersGoOn) {
  // BISMC on a runaway: its state leaves its bounds inside the whole tick's lanes.
  std::vector<Scenario> scenarios{paper_case(1, "bismc"), runaway(paper_case(1, "bismc")),
                                  paper_case(2, "bismc")};
  for (Scenario& s : scenarios) s.timing.duration_s = 40;
  for (LaneBody body : test::available_lane_bodies()) {
    SCOPED_TRACE(std::string(lane_body_name(body)));
    const std::vector<LockstepRun> runs = simulate_lockstep(scenarios, body);
    for (const LockstepRun& run : runs) EXPECT_TRUE(run.tick_in_lanes);
    expect_the_runaway_fails_as_alone(scenarios, runs);
  }
}

TEST(LockstepTest, ARateLimitedServoWithAFinLimitOfItsOwnRunsInLanesBitForBit) {
  std::vector<Scenario> scenarios;
  for (const char* family : {"smc", "bc", "bismc"}) {
    Scenario s = paper_case(1, family);
    s.vehicle.servo.rate_limit_rad_per_s = deg_to_rad(40.0);
    s.vehicle.servo.rudder_max_angle_rad = deg_to_rad(20.0);
    s.timing.duration_s = 60;
    scenarios.push_back(s);
  }
  const std::vector<LockstepRun> runs = simulate_lockstep(scenarios);
  SimulationOptions metrics_only;
  metrics_only.keep_trace = false;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    ASSERT_TRUE(runs[i].metrics.has_value()) << i;
    EXPECT_EQ(runs[i].ticks_in_lanes, 6000u) << i;
    expect_same_bits(simulate(scenarios[i], metrics_only).metrics, *runs[i].metrics,
                     "scenario " + std::to_string(i));
  }
  // And the limits act: SMC's rudder total variation falls against the plain servo.
  const double limited_tv = runs[0].metrics->rudder.total_variation_degps;
  const double plain_tv =
      simulate(paper_case(1, "smc"), metrics_only).metrics.rudder.total_variation_degps;
  EXPECT_LT(limited_tv, plain_tv);
}

TEST(LockstepTest, ADivergingRunIsReportedAndTheOthersGoOn) {
  // Fixed fins on a runaway: its plant diverges inside the per-run path's lanes.
  std::vector<Scenario> scenarios{paper_case(1, "bismc"), runaway(test::open_loop_scenario(40.0)),
                                  paper_case(2, "bc")};
  for (Scenario& s : scenarios) s.timing.duration_s = 40;
  expect_the_runaway_fails_as_alone(scenarios, simulate_lockstep(scenarios));
}

TEST(LockstepTest, TheStepPartsRefuseToRunOutOfOrder) {
  Simulator simulator = make_simulator(paper_case(1, "bc"));
  EXPECT_THROW(simulator.end_step(), std::logic_error);
  const auto plan = simulator.begin_step();
  ASSERT_TRUE(plan.has_value());
  EXPECT_THROW(simulator.begin_step(), std::logic_error);
  simulator.integrate_step(*plan);
  EXPECT_THROW(simulator.integrate_step(*plan), std::logic_error);
  EXPECT_THROW(simulator.end_step(simulator.state()), std::logic_error);
  simulator.end_step();
  EXPECT_EQ(simulator.tick(), 1u);
  EXPECT_THROW(simulator.end_step(), std::logic_error);
}

TEST(LockstepTest, AGivenStageBaseIsTakenOnlyForTheStateItWasGivenWith) {
  // A lockstep block hands each simulator the next tick's attitude trigonometry with its
  // integrated state; a base that does not belong to the state must never be used.
  const Scenario scenario = paper_case(4, "bismc");
  Simulator reference = make_simulator(scenario);
  reference.step();
  AttitudeTrig marked = reference.model().stage_base(reference.state());
  marked.theta.sin = 0.25;  // not the state's: shows which base a plan took

  Simulator given = make_simulator(scenario);
  ASSERT_TRUE(given.begin_step().has_value());
  given.end_step(reference.state(), marked);
  const auto taken = given.begin_step();
  ASSERT_TRUE(taken.has_value());
  EXPECT_EQ(taken->base.theta.sin, 0.25);  // the state is the one the base came with

  Simulator changed = make_simulator(scenario);
  ASSERT_TRUE(changed.begin_step().has_value());
  changed.end_step(reference.state(), marked);
  PlantState other = reference.state();
  other[kTheta] += 0.01;
  changed.plant().set_state(other);
  const auto computed = changed.begin_step();
  ASSERT_TRUE(computed.has_value());
  const AttitudeTrig expected = changed.model().stage_base(other);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(computed->base.theta.sin),
            std::bit_cast<std::uint64_t>(expected.theta.sin));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(computed->base.psi.cos),
            std::bit_cast<std::uint64_t>(expected.psi.cos));
}

TEST(LockstepTest, AnInvalidScenarioIsRefusedBeforeAnyRun) {
  std::vector<Scenario> scenarios{paper_case(1, "bc"), paper_case(1, "bc")};
  scenarios[1].timing.duration_s = -1;
  EXPECT_THROW(simulate_lockstep(scenarios), InputError);
  EXPECT_TRUE(simulate_lockstep(std::span<const Scenario>{}).empty());
}

}  // namespace
}  // namespace auvsim

// Speed of the plant derivative, one RK4 step, one controller update and whole runs.
// Run: build/release/bench/auvsim_bench  (figures recorded in docs/performance.md)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "auvsim/control/autopilot.hpp"
#include "auvsim/control/factory.hpp"
#include "auvsim/core/job_pool.hpp"
#include "auvsim/environment/current.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/io/vehicle_file.hpp"
#include "auvsim/model/sprite200.hpp"
#include "auvsim/model/sprite200_lanes.hpp"
#include "auvsim/paper/reproduce.hpp"
#include "auvsim/sim/lockstep.hpp"
#include "auvsim/sim/simulate.hpp"
#include "auvsim/sim/simulator.hpp"

namespace {

using namespace auvsim;

std::string source(const std::string& relative) {
  return (std::filesystem::path(AUVSIM_SOURCE_DIR) / relative).string();
}

PlantState cruising_state() {
  PlantState s{};
  s[kUr] = 2.5;
  s[kVr] = 0.05;
  s[kWr] = -0.1;
  s[kQ] = 0.02;
  s[kR] = 0.1;
  s[kTheta] = 0.1;
  s[kPsi] = 0.3;
  s[kRudder] = 0.05;
  return s;
}

void BM_PlantDerivative(benchmark::State& state) {
  const Vehicle vehicle = load_vehicle(source("data/vehicles/sprite200.toml"));
  PlantState s = cruising_state();
  const PlantInput input{0.1, -0.05, 38.0};
  const Vector3 current{0.15, 0.15, 0.2};
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(plant_derivative(vehicle, s, input, current));
  }
}
BENCHMARK(BM_PlantDerivative);

void BM_Rk4Step(benchmark::State& state) {
  const Vehicle vehicle = load_vehicle(source("data/vehicles/sprite200.toml"));
  CurrentConfig config;
  config.model = CurrentModel::varying_direction;
  config.speed_mps = 0.3;
  config.heading_rad = config.elevation_rad = 0.785;
  config.heading_amplitude_rad = config.elevation_amplitude_rad = 0.1745;
  config.angular_frequency_radps = 0.2;
  const CurrentField current(config, 1, 200);
  const Sprite200Model model(vehicle);
  PlantState s = cruising_state();
  const PlantInput input{0.1, -0.05, 38.0};
  double t = 0;
  for (auto _ : state) {
    s = rk4_step(model, s, input, current, t, 0.005);
    t += 0.005;
    if (t > 100) {
      s = cruising_state();
      t = 0;
    }
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_Rk4Step);

void BM_ControllerUpdate(benchmark::State& state, const char* family) {
  const Scenario scenario = load_scenario(source("data/scenarios/case1.toml"));
  HeadingControlConfig heading_config;
  DepthControlConfig depth_config;
  heading_config.type = depth_config.type = *parse_controller_type(family);
  auto heading = make_heading_controller(heading_config, scenario.vehicle);
  auto depth = make_depth_controller(depth_config, scenario.vehicle);
  Measurement m;
  m.u_mps = 2.5;
  m.psi_rad = 0.1;
  m.z_m = -2;
  ReferenceSample psi_ref{0.35, 0, 0}, z_ref{-10, 0, 0};
  for (auto _ : state) {
    m.time_s += 0.01;
    benchmark::DoNotOptimize(heading->update(m, psi_ref, 0.01));
    benchmark::DoNotOptimize(depth->update(m, z_ref, 0.01));
  }
}
BENCHMARK_CAPTURE(BM_ControllerUpdate, bc, "bc");
BENCHMARK_CAPTURE(BM_ControllerUpdate, smc, "smc");
BENCHMARK_CAPTURE(BM_ControllerUpdate, bismc, "bismc");

void BM_AutopilotUpdate(benchmark::State& state) {
  Scenario scenario = load_scenario(source("data/scenarios/case1.toml"));
  Autopilot autopilot(scenario.autopilot_config(), scenario.vehicle);
  Measurement m;
  m.u_mps = 2.5;
  m.psi_rad = 0.1;
  m.z_m = -2;
  for (auto _ : state) {
    m.time_s += 0.01;
    benchmark::DoNotOptimize(autopilot.update(m));
  }
}
BENCHMARK(BM_AutopilotUpdate);

Scenario paper_case(const char* file, const char* family) {
  Scenario scenario = load_scenario(source(file));
  const ControllerType type = *parse_controller_type(family);
  select_controller_family(scenario, type, type);
  return scenario;
}

// A whole 200 s run with the trace kept at every tick (20 001 records) and the metrics.
void BM_Case1Run(benchmark::State& state, const char* family) {
  const Scenario scenario = paper_case("data/scenarios/case1.toml", family);
  for (auto _ : state) {
    benchmark::DoNotOptimize(simulate(scenario));
  }
}
BENCHMARK_CAPTURE(BM_Case1Run, fixed_fins, "fixed")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Case1Run, bismc, "bismc")->Unit(benchmark::kMillisecond);

// A whole 200 s Case 4 run (random current), metrics only: what a campaign runs.
void BM_Case4MetricsOnly(benchmark::State& state) {
  const Scenario scenario = paper_case("data/scenarios/case4.toml", "bismc");
  SimulationOptions metrics_only;
  metrics_only.keep_trace = false;
  for (auto _ : state) {
    benchmark::DoNotOptimize(simulate(scenario, metrics_only));
  }
}
BENCHMARK(BM_Case4MetricsOnly)->Unit(benchmark::kMillisecond);

// The shipped Sprite 200 line under a cross current (450 s, 45 000 ticks), metrics only, under
// each path-following law and, as the baseline, on schedule guidance: the same plant, current,
// controllers and ticks, the heading and depth held by schedules (ψ_d = 0, z_d = 10 m) instead of
// the path. The target (docs/performance.md): a path run at most 15 % more per tick.
void BM_PathLineRun(benchmark::State& state, const char* law) {
  Scenario scenario =
      load_scenario(source("data/scenarios/paths/sprite200-line-cross-current.toml"));
  if (std::string(law) == "schedule") {
    scenario.guidance.path = Path{};
    scenario.guidance.depth = ReferenceSchedule(ReferenceSchedule::Kind::steps, {0.0}, {10.0});
  }
  scenario.guidance.law = law;
  SimulationOptions metrics_only;
  metrics_only.keep_trace = false;
  for (auto _ : state) {
    benchmark::DoNotOptimize(simulate(scenario, metrics_only));
  }
  state.counters["ns_per_tick"] = benchmark::Counter(
      static_cast<double>(scenario.timing.ticks()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_PathLineRun, schedule, "schedule")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PathLineRun, los, "los")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PathLineRun, ilos, "ilos")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PathLineRun, alos, "alos")->Unit(benchmark::kMillisecond);

// The plant's share of one RK4 step: the current and the step start's sines and cosines given,
// as BM_Rk4StepLanes takes them (BM_Rk4Step evaluates both).
void BM_Rk4StepPlantOnly(benchmark::State& state) {
  const Sprite200Model model(load_vehicle(source("data/vehicles/sprite200.toml")));
  const PlantState s = cruising_state();
  const AttitudeTrig base = model.stage_base(s);
  const PlantInput input{0.1, -0.05, 38.0};
  const Vector3 current{0.15, 0.15, 0.2};
  for (auto _ : state) {
    benchmark::DoNotOptimize(rk4_step(
        model, s, base, input, [&](double) { return current; }, 0.0, 0.01));
  }
}
BENCHMARK(BM_Rk4StepPlantOnly);

// One RK4 step of kPlantLanes plants in lockstep (model/sprite200_lanes.hpp); items are
// plant steps, to compare with BM_Rk4StepPlantOnly.
void BM_Rk4StepLanes(benchmark::State& state) {
  const Sprite200Model model(load_vehicle(source("data/vehicles/sprite200.toml")));
  PlantLanes lanes{};
  const PlantState s = cruising_state();
  for (std::size_t l = 0; l < kPlantLanes; ++l) {
    set_plant_lane(lanes, l, s, PlantInput{0.1, -0.05, 38.0}, {0.15, 0.15, 0.2}, {0.15, 0.15, 0.2},
                   {0.15, 0.15, 0.2}, model.stage_base(s));
  }
  const PlantLanes start = lanes;
  for (auto _ : state) {
    lanes = start;
    rk4_step_lanes(model.constants(), lanes, 0.01);
    benchmark::DoNotOptimize(lanes);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPlantLanes));
}
BENCHMARK(BM_Rk4StepLanes);

// Throughput: a batch of Case 4 runs (each its own seed), metrics only, spread over threads by
// parallel_for as a campaign would. Items are runs: the report's items_per_second is runs/s.
void BM_Case4Batch(benchmark::State& state) {
  const Scenario base = paper_case("data/scenarios/case4.toml", "bismc");
  const auto threads = static_cast<unsigned>(state.range(0));
  constexpr std::size_t kRuns = 100;
  SimulationOptions metrics_only;
  metrics_only.keep_trace = false;
  std::vector<RunMetrics> results(kRuns);
  for (auto _ : state) {
    parallel_for(kRuns, threads, [&](std::size_t i) {
      Scenario scenario = base;
      scenario.seed = base.seed + i;
      results[i] = simulate(scenario, metrics_only).metrics;
    });
    benchmark::DoNotOptimize(results.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kRuns));
}
BENCHMARK(BM_Case4Batch)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same 100 runs with their plants stepped in lockstep, kPlantLanes at a time
// (sim/lockstep.hpp), the blocks spread over the threads; the metrics are the scalar runs'.
void BM_Case4Lockstep(benchmark::State& state) {
  const Scenario base = paper_case("data/scenarios/case4.toml", "bismc");
  const auto threads = static_cast<unsigned>(state.range(0));
  constexpr std::size_t kRuns = 100;
  std::vector<Scenario> scenarios(kRuns, base);
  for (std::size_t i = 0; i < kRuns; ++i) scenarios[i].seed = base.seed + i;
  const std::size_t blocks = (kRuns + kPlantLanes - 1) / kPlantLanes;
  std::vector<std::vector<LockstepRun>> results(blocks);
  for (auto _ : state) {
    parallel_for(blocks, threads, [&](std::size_t b) {
      const std::size_t first = b * kPlantLanes;
      results[b] = simulate_lockstep(
          std::span(scenarios).subspan(first, std::min(kPlantLanes, kRuns - first)));
    });
    benchmark::DoNotOptimize(results.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kRuns));
}
BENCHMARK(BM_Case4Lockstep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

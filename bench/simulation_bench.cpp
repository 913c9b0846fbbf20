// Speed of the plant derivative, one RK4 step, one controller update and whole runs.
// Run: build/release/bench/auvsim_bench  (figures recorded in docs/performance.md)
#include <benchmark/benchmark.h>

#include <string>

#include "auvsim/control/controller.hpp"
#include "auvsim/current.hpp"
#include "auvsim/plant.hpp"
#include "auvsim/reproduce.hpp"
#include "auvsim/scenario.hpp"
#include "auvsim/simulation.hpp"

namespace {

using namespace auvsim;

std::string source(const std::string& relative) {
  return std::string(AUVSIM_SOURCE_DIR) + "/" + relative;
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
  PlantState s = cruising_state();
  const PlantInput input{0.1, -0.05, 38.0};
  double t = 0;
  for (auto _ : state) {
    s = rk4_step(vehicle, s, input, current, t, 0.005);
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
  ControllerSpec heading_spec, depth_spec;
  heading_spec.type = depth_spec.type = family;
  auto heading = make_heading_controller(heading_spec, scenario.vehicle);
  auto depth = make_depth_controller(depth_spec, scenario.vehicle);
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

void BM_Case1Run(benchmark::State& state, const char* family) {
  Scenario scenario = load_scenario(source("data/scenarios/case1.toml"));
  select_controller_family(scenario, family, family);
  for (auto _ : state) {
    benchmark::DoNotOptimize(simulate(scenario));
  }
}
BENCHMARK_CAPTURE(BM_Case1Run, fixed_fins, "fixed")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Case1Run, bismc, "bismc")->Unit(benchmark::kMillisecond);

}  // namespace

#include "auvsim/sim/lockstep.hpp"

#include <algorithm>
#include <memory>

#include "auvsim/model/sprite200_lanes.hpp"
#include "auvsim/sim/simulate.hpp"
#include "auvsim/sim/simulator.hpp"

namespace auvsim {

namespace {

/// One run of a block: its simulator and metrics, and where its outcome goes.
struct Lane {
  Simulator simulator;
  MetricsAccumulator metrics;
  std::optional<PathMetricsAccumulator> path;  ///< where the law follows a path
  const Scenario* scenario;
  LockstepRun* outcome;
  bool shares_block_plant = false;  ///< same plant constants and RK4 step as the block's first
};

/// Runs up to kPlantLanes scenarios to their ends.
void run_block(std::span<const Scenario> scenarios, std::span<LockstepRun> outcomes) {
  std::vector<std::unique_ptr<Lane>> lanes;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const Scenario& scenario = scenarios[i];
    Simulator simulator = make_simulator(scenario);
    MetricsAccumulator metrics = metrics_accumulator(scenario, simulator.autopilot().guidance());
    lanes.push_back(
        std::make_unique<Lane>(Lane{std::move(simulator), std::move(metrics),
                                    path_metrics_accumulator(scenario), &scenario, &outcomes[i]}));
    lanes.back()->simulator.add_sink(lanes.back()->metrics);
    if (lanes.back()->path) lanes.back()->simulator.add_sink(*lanes.back()->path);
  }
  const Sprite200Constants& constants = lanes.front()->simulator.model().constants();
  const double step_s = lanes.front()->simulator.plant().plant_step_s();
  for (auto& lane : lanes) {
    lane->shares_block_plant = lane->simulator.plant().plant_step_s() == step_s &&
                               lane->simulator.model().constants().same_bits(constants);
  }

  PlantLanes block{};
  std::vector<Lane*> in_block;
  std::vector<Lane*> running;
  for (auto& lane : lanes) running.push_back(lane.get());
  const auto fail = [](Lane& lane, const SimulationError& error) {
    lane.outcome->error = error.in_file_if_unnamed(lane.scenario->file);
  };
  while (!running.empty()) {
    in_block.clear();
    std::vector<Lane*> still_running;
    for (Lane* lane : running) {
      Simulator& sim = lane->simulator;
      try {
        const std::optional<Simulator::TickPlan> plan = sim.begin_step();
        if (!plan) {
          lane->outcome->metrics = lane->metrics.result();
          if (lane->path) lane->outcome->metrics->path = summary_of(lane->path->result());
          continue;
        }
        const std::optional<bool> on = sim.plant().plain_step_current_on();
        if (on && lane->shares_block_plant) {
          const double t = plan->start_s;
          const Vector3 c0 = sim.plant().current_in_step(t, *on);
          const Vector3 c1 = sim.plant().current_in_step(t + 0.5 * step_s, *on);
          const Vector3 c2 = sim.plant().current_in_step(t + step_s, *on);
          set_plant_lane(block, in_block.size(), sim.state(), plan->input, c0, c1, c2, plan->base);
          in_block.push_back(lane);
        } else {
          sim.integrate_step(*plan);
          sim.end_step();
        }
        still_running.push_back(lane);
      } catch (const SimulationError& error) {
        fail(*lane, error);
      }
    }
    if (!in_block.empty()) rk4_step_lanes(constants, block, step_s);
    for (std::size_t l = 0; l < in_block.size(); ++l) {
      Lane& lane = *in_block[l];
      try {
        ++lane.outcome->ticks_in_lanes;
        lane.simulator.end_step(plant_lane_state(block, l));
      } catch (const SimulationError& error) {
        fail(lane, error);
        std::erase(still_running, &lane);
      }
    }
    running = std::move(still_running);
  }
}

}  // namespace

std::vector<LockstepRun> simulate_lockstep(std::span<const Scenario> scenarios) {
  for (const Scenario& scenario : scenarios) validate_scenario(scenario);
  std::vector<LockstepRun> outcomes(scenarios.size());
  for (std::size_t first = 0; first < scenarios.size(); first += kPlantLanes) {
    const std::size_t count = std::min(kPlantLanes, scenarios.size() - first);
    run_block(scenarios.subspan(first, count), std::span(outcomes).subspan(first, count));
  }
  return outcomes;
}

}  // namespace auvsim

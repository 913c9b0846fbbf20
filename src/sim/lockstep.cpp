#include "auvsim/sim/lockstep.hpp"

#include <algorithm>
#include <memory>
#include <utility>

#include "auvsim/control/autopilot_lanes.hpp"
#include "auvsim/core/sincos.hpp"
#include "auvsim/environment/current_lanes.hpp"
#include "auvsim/model/sprite200_lanes.hpp"
#include "auvsim/sim/simulate.hpp"
#include "auvsim/sim/simulator.hpp"
#include "lockstep_lanes.hpp"

namespace auvsim {

namespace {

static_assert(kCurrentLanes == kPlantLanes);

/// One run of a block: its simulator and metrics, and where its outcome goes.
struct Lane {
  Simulator simulator;
  MetricsAccumulator metrics;
  std::optional<PathMetricsAccumulator> path;  ///< where the law follows a path
  const Scenario* scenario;
  LockstepRun* outcome;
  std::size_t index;                ///< in the block
  bool shares_block_plant = false;  ///< same plant constants and RK4 step as the block's first
};

/// Runs up to kPlantLanes scenarios to their ends.
void run_block(std::span<const Scenario> scenarios, std::span<LockstepRun> outcomes,
               LaneBody lane_body) {
  std::vector<std::unique_ptr<Lane>> lanes;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const Scenario& scenario = scenarios[i];
    Simulator simulator = make_simulator(scenario);
    MetricsAccumulator metrics = metrics_accumulator(scenario, simulator.autopilot().guidance());
    lanes.push_back(std::make_unique<Lane>(Lane{std::move(simulator), std::move(metrics),
                                                path_metrics_accumulator(scenario), &scenario,
                                                &outcomes[i], i}));
  }
  // The block's metrics in lanes (MetricsAccumulatorOf), where its runs share their metrics'
  // spec, run end and tick times; otherwise each run's accumulator is one of its sinks.
  static_assert(lane_count<trig::f64x8> == kPlantLanes);
  std::optional<MetricsAccumulatorOf<trig::f64x8>> metrics_lanes;
  const Lane& first = *lanes.front();
  const bool shared_metrics = std::all_of(lanes.begin(), lanes.end(), [&](const auto& lane) {
    return lane->metrics.spec() == first.metrics.spec() &&
           lane->metrics.run_end_s() == first.metrics.run_end_s() &&
           lane->simulator.timing().control_period_s == first.simulator.timing().control_period_s &&
           lane->simulator.ticks() == first.simulator.ticks();
  });
  if (shared_metrics) metrics_lanes.emplace(first.metrics.spec(), first.metrics.run_end_s());
  for (auto& lane : lanes) {
    lane->outcome->metrics_in_lanes = shared_metrics;
    if (!metrics_lanes) lane->simulator.add_sink(lane->metrics);
    if (lane->path) lane->simulator.add_sink(*lane->path);
  }
  MetricsSampleOf<trig::f64x8> sample{};
  std::vector<Lane*> finished;
  const Sprite200Constants& constants = lanes.front()->simulator.model().constants();
  const double step_s = lanes.front()->simulator.plant().plant_step_s();
  for (auto& lane : lanes) {
    lane->shares_block_plant = lane->simulator.plant().plant_step_s() == step_s &&
                               lane->simulator.model().constants().same_bits(constants);
  }

  // The block's autopilots in lanes, where they can run so (control/autopilot_lanes.hpp).
  std::vector<const Autopilot*> autopilots;
  for (auto& lane : lanes) autopilots.push_back(&lane->simulator.autopilot());
  std::optional<AutopilotLanes> autopilot_lanes = AutopilotLanes::of(autopilots, lane_body);
  for (auto& lane : lanes) lane->outcome->autopilot_in_lanes = autopilot_lanes.has_value();
  // The whole tick in lanes, where every part of it can run so (sim/lockstep_lanes.hpp).
  if (autopilot_lanes && metrics_lanes) {
    std::vector<WholeTickRun> whole;
    bool plain = true;
    for (auto& lane : lanes) {
      whole.push_back({&lane->simulator, lane->outcome, lane->scenario});
      plain = plain && lane->shares_block_plant && !lane->path;
    }
    if (plain && can_take_whole_ticks_in_lanes(whole)) {
      run_whole_ticks_in_lanes(whole, *autopilot_lanes, *metrics_lanes, lane_body);
      return;
    }
  }
  struct Sensed {
    Simulator::TickSensed tick;
    GuidanceOutput guidance;
  };
  std::vector<Sensed> sensed(lanes.size());

  PlantLanes block{};
  // The current at each step's middle and end, for every lane of the block at once.
  CurrentLanes middle{}, end{};
  struct Planned {
    Lane* lane;
    Simulator::TickPlan plan;
    bool on;
  };
  std::vector<Planned> planned;
  std::vector<Lane*> running, still_running;
  for (auto& lane : lanes) running.push_back(lane.get());
  alignas(64) double next_sin_theta[kPlantLanes], next_cos_theta[kPlantLanes];
  alignas(64) double next_sin_psi[kPlantLanes], next_cos_psi[kPlantLanes];
  const auto fail = [](Lane& lane, const SimulationError& error) {
    lane.outcome->error = error.in_file_if_unnamed(lane.scenario->file);
  };
  while (!running.empty()) {
    planned.clear();
    still_running.clear();
    finished.clear();
    std::optional<double> logged_s;  ///< the tick's time, where a run logged it
    if (autopilot_lanes) {
      // Measure and guide each run, then decide every run's controllers at once.
      std::erase_if(running, [&](Lane* lane) {
        Simulator& sim = lane->simulator;
        try {
          Sensed& s = sensed[lane->index];
          s.tick = sim.measure_step();
          s.guidance = sim.autopilot().guide(s.tick.sensed);
          autopilot_lanes->set_input(lane->index, s.tick.sensed, s.guidance);
          return false;
        } catch (const SimulationError& error) {
          fail(*lane, error);
          return true;
        }
      });
      autopilot_lanes->decide();
    }
    for (Lane* lane : running) {
      Simulator& sim = lane->simulator;
      try {
        std::optional<Simulator::TickPlan> plan;
        if (autopilot_lanes) {
          const Sensed& s = sensed[lane->index];
          plan = sim.plan_step(s.tick,
                               autopilot_lanes->output(lane->index, sim.autopilot(), s.guidance));
        } else {
          plan = sim.begin_step();
        }
        if (metrics_lanes) {
          const LogRecord& record = sim.last_record();
          set_lane(sample, lane->index, MetricsAccumulator::sample_of(record));
          logged_s = record.time_s;
        }
        if (!plan) {
          finished.push_back(lane);
          continue;
        }
        const std::optional<bool> on = sim.plant().plain_step_current_on();
        if (on && lane->shares_block_plant) {
          const std::size_t l = planned.size();
          const double t = plan->start_s;
          const CurrentField& field = sim.plant().current();
          if (*on) {
            set_current_lane(middle, l, field.parts(t + 0.5 * step_s));
            set_current_lane(end, l, field.parts(sim.plant().next_tick_s()));
          } else {
            clear_current_lane(middle, l);
            clear_current_lane(end, l);
          }
          planned.push_back({lane, *plan, *on});
        } else {
          sim.integrate_step(*plan);
          sim.end_step();
        }
        still_running.push_back(lane);
      } catch (const SimulationError& error) {
        fail(*lane, error);
      }
    }
    // The tick's metrics (every lane that logged it, at the same time), then the results of the
    // runs that ended with it.
    if (metrics_lanes && logged_s) add_in_lanes(*metrics_lanes, *logged_s, sample, lane_body);
    for (Lane* lane : finished) {
      lane->outcome->metrics =
          metrics_lanes ? metrics_lanes->result(lane->index) : lane->metrics.result();
      if (lane->path) lane->outcome->metrics->path = summary_of(lane->path->result());
    }
    if (!planned.empty()) {
      for (std::size_t l = planned.size(); l < kCurrentLanes; ++l) {
        clear_current_lane(middle, l);
        clear_current_lane(end, l);
      }
      evaluate_current_lanes(middle, lane_body);
      evaluate_current_lanes(end, lane_body);
    }
    for (std::size_t l = 0; l < planned.size(); ++l) {
      const Planned& p = planned[l];
      BasicPlant<Sprite200Model>& plant = p.lane->simulator.plant();
      const Vector3 c0 = plant.current_in_step(p.plan.start_s, p.on);
      const Vector3 c1{middle.x_mps[l], middle.y_mps[l], middle.z_mps[l]};
      const Vector3 c2{end.x_mps[l], end.y_mps[l], end.z_mps[l]};
      // The plant keeps the end's current as its last evaluation, as its own step would have:
      // the next tick's measurement reuses it (the same time, unless the current switches on
      // there).
      plant.remember_current_in_step(plant.next_tick_s(), p.on, c2);
      set_plant_lane(block, l, p.lane->simulator.state(), p.plan.input, c0, c1, c2, p.plan.base);
    }
    if (!planned.empty()) {
      rk4_step_lanes(constants, block, step_s, lane_body);
      // The next tick's attitude sines and cosines (its stage base), in lanes.
      trig::sin_cos_batch(lane_body, block.state[kTheta], next_sin_theta, next_cos_theta,
                          kPlantLanes);
      trig::sin_cos_batch(lane_body, block.state[kPsi], next_sin_psi, next_cos_psi, kPlantLanes);
    }
    for (std::size_t l = 0; l < planned.size(); ++l) {
      Lane& lane = *planned[l].lane;
      try {
        ++lane.outcome->ticks_in_lanes;
        const AttitudeTrig next_base{block.state[kTheta][l],
                                     block.state[kPsi][l],
                                     {next_sin_theta[l], next_cos_theta[l]},
                                     {next_sin_psi[l], next_cos_psi[l]}};
        lane.simulator.end_step(plant_lane_state(block, l), next_base);
      } catch (const SimulationError& error) {
        fail(lane, error);
        std::erase(still_running, &lane);
      }
    }
    std::swap(running, still_running);
  }
}

}  // namespace

std::vector<LockstepRun> simulate_lockstep(std::span<const Scenario> scenarios,
                                           LaneBody lane_body) {
  for (const Scenario& scenario : scenarios) validate_scenario(scenario);
  require_lane_body(lane_body, "simulate_lockstep");
  std::vector<LockstepRun> outcomes(scenarios.size());
  for (std::size_t first = 0; first < scenarios.size(); first += kPlantLanes) {
    const std::size_t count = std::min(kPlantLanes, scenarios.size() - first);
    run_block(scenarios.subspan(first, count), std::span(outcomes).subspan(first, count),
              lane_body);
  }
  return outcomes;
}

}  // namespace auvsim

// Whole runs of many scenarios with their plants stepped in lockstep: the throughput path of a
// campaign (campaign/), a gain search or a batch script. Each scenario runs on its own
// Simulator (its own current, autopilot, sensors and metrics, as simulate() builds them); at
// every control tick the plants of up to kPlantLanes runs take their RK4 step together in
// vector lanes (model/sprite200_lanes.hpp), and where every run of the block can, their
// autopilots' controllers decide together in lanes too (control/autopilot_lanes.hpp). The
// metrics are bit for bit those of simulate(scenario, metrics only): the lanes do the scalar
// plant's and controllers' arithmetic.
//
// A run whose tick is not one plain RK4 step (substeps, or the current switching on inside the
// step), or whose plant or step differs from the block's first run, takes that tick on its own
// with the same result; only the speed differs.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "auvsim/analysis/metrics.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/lane_body.hpp"
#include "auvsim/sim/scenario.hpp"

namespace auvsim {

/// The outcome of one run of a lockstep batch: its metrics, or the error that stopped it
/// (naming the scenario file, as simulate()'s does).
struct LockstepRun {
  std::optional<RunMetrics> metrics;
  std::optional<SimulationError> error;
  std::size_t ticks_in_lanes = 0;  ///< ticks whose RK4 step was taken in the vector lanes
  /// Whether its autopilot's controllers ran in the block's lanes (control/autopilot_lanes.hpp:
  /// every run of the block on BISMC with one form, anti-windup and pitch-rate method).
  bool autopilot_in_lanes = false;
  /// Whether its streaming metrics were taken in the block's lanes (MetricsAccumulatorOf:
  /// every run of the block with one metrics spec, run end and tick times).
  bool metrics_in_lanes = false;
  /// Whether its whole tick ran in the block's lanes, from the first to the last
  /// (sim/lockstep_lanes.hpp: the autopilots and the metrics in lanes, one plant, sensors
  /// without errors, a plain step every tick, no path metrics).
  bool tick_in_lanes = false;
};

/// Runs every scenario to its end, metrics only, kPlantLanes at a time in lockstep; entry i is
/// scenario i's. Throws InputError for an invalid scenario (before any run); a run that
/// diverges is reported in its entry and the others go on. Any other exception (a simulator
/// refusing a scenario that validated) leaves the call with no outcomes. `lane_body`: the
/// lanes' instruction set (core/lane_body.hpp), speed only: every body gives the same bits;
/// std::invalid_argument for one the processor cannot run.
std::vector<LockstepRun> simulate_lockstep(std::span<const Scenario> scenarios,
                                           LaneBody lane_body = preferred_lane_body());

}  // namespace auvsim

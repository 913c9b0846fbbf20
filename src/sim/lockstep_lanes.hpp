// The whole tick of a lockstep block in lanes (sim/lockstep.hpp): for a block whose every part
// can run so, the plants' states stay in the lanes from the first tick to the last, and each
// tick goes from them to the next without a per-run Simulator step:
//   measurement (sprite200_measure over the lanes, the current at the tick from the last
//   step's end) → guidance, run by run (Autopilot::guide; once for the block where every run
//   follows the same schedules, whose output depends on the time alone) → the controllers and the
//   fin allocation (AutopilotLanes) → the metrics' sample (MetricsAccumulatorOf) → the currents at
//   the step's middle and end (CurrentLanes) → RK4 (rk4_step_lanes) → the state's bounds
//   (Sprite200Bounds) → the next tick's attitude sines and cosines.
// Each of these is the code the single run executes, so every lane gives its run's bits. A
// lane whose run fails (a non-finite fin command, a state out of bounds, an error of its
// guidance) is reported with the single run's error, from the single run's own check, and
// left out from then on.
#pragma once

#include <span>

#include "auvsim/analysis/metrics.hpp"
#include "auvsim/control/autopilot_lanes.hpp"
#include "auvsim/core/lane_body.hpp"
#include "auvsim/sim/lockstep.hpp"
#include "auvsim/sim/simulator.hpp"

namespace auvsim {

/// One run of a block, as the whole tick in lanes takes it.
struct WholeTickRun {
  Simulator* simulator;  ///< made for the run and not yet stepped
  LockstepRun* outcome;
  const Scenario* scenario;  ///< for the file an error names
};

/// Whether the simulators, all of one block, can take their whole ticks in lanes, given that
/// their autopilots run in lanes (AutopilotLanes::of), their metrics too (one spec, run end and
/// tick times), their plants share the block's constants and step, and they have no sinks of
/// their own: each at its first tick, sensors without errors, and a plain step every tick (one
/// RK4 step, no switch-on of the current inside one: Plant::steps_plainly).
bool can_take_whole_ticks_in_lanes(std::span<const WholeTickRun> runs);

/// Runs the block to its end, every tick in lanes: each run's outcome gets its metrics (or its
/// error), ticks_in_lanes and tick_in_lanes. The simulators' autopilots advance their guidance;
/// their plants and controllers are not stepped (the lanes hold their states).
void run_whole_ticks_in_lanes(std::span<const WholeTickRun> runs, AutopilotLanes& autopilot,
                              MetricsAccumulatorOf<trig::f64x8>& metrics, LaneBody body);

}  // namespace auvsim

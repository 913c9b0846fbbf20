// The turning test of the paper (Section 4.2, Fig. 8): a fixed rudder angle from steady
// straight motion, logged at every control tick, and its manoeuvring measures.
#pragma once

#include "auvsim/analysis/turning.hpp"
#include "auvsim/sim/scenario.hpp"
#include "auvsim/sim/simulate.hpp"

namespace auvsim {

struct TurningRun {
  SimulationResult result;  ///< trace at every control tick
  TurningMeasures measures;
};

/// Runs the scenario with its heading controller replaced by a fixed rudder angle [deg]
/// (depth fins held at their scenario setting). Returns the run and its measures.
TurningRun run_turning_test(Scenario scenario, double rudder_deg);

}  // namespace auvsim

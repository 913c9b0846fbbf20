// The turning test of the paper (Section 4.2, Fig. 8): a fixed rudder angle from steady
// straight motion, and the classic manoeuvring measures of the circle it drives.
#pragma once

#include <vector>

#include "auvsim/simulation.hpp"

namespace auvsim {

struct TurningMeasures {
  double rudder_deg = 0;
  double steady_turn_rate_degps = 0;  ///< mean |ψ̇| over the last quarter of the run
  double turning_radius_m = 0;        ///< steady horizontal speed / steady turn rate
  /// Lateral offset when the heading has changed by 180° (NaN if it never does).
  double tactical_diameter_m = 0;
  double advance_m = 0;   ///< along the initial heading when the heading has changed by 90°
  double transfer_m = 0;  ///< across the initial heading at 90°
};

/// Measures of a turning trace (initial heading taken from the first sample).
TurningMeasures turning_measures(const std::vector<TraceSample>& trace, double rudder_deg);

/// Runs the scenario with its heading controller replaced by a fixed rudder angle [deg]
/// (depth fins held at their scenario setting). Returns the run and its measures.
struct TurningRun {
  SimulationResult result;
  TurningMeasures measures;
};
TurningRun run_turning_test(Scenario scenario, double rudder_deg);

}  // namespace auvsim

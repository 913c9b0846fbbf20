// The measures of a turning circle (paper Section 4.2, Fig. 8): the classic manoeuvring
// measures of the circle a fixed rudder drives. The run itself: sim/turning_test.hpp.
#pragma once

#include <vector>

#include "auvsim/sim/record.hpp"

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
TurningMeasures turning_measures(const std::vector<LogRecord>& trace, double rudder_deg);

}  // namespace auvsim

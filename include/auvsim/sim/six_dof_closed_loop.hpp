// Manoeuvres of a 6-DOF vehicle flown through the Simulator and the Autopilot (sim/simulate.hpp,
// simulate_six_dof) rather than sim/manoeuvre.hpp's own driver: the rudder held, the depth held
// by one of the project's depth controllers (BC, SMC, BISMC, the paper's gains by default) reading
// the vehicle's 5-DOF view (autopilot_view), the fins on their servos with their limit, the
// autopilot at 100 Hz. These are auvsim's realistic conditions with a depth loop in place of
// the reference pitch hold (docs/remus100.md).
#pragma once

#include "auvsim/control/factory.hpp"
#include "auvsim/sim/manoeuvre.hpp"

namespace auvsim {

/// Turning circle at `rudder_rad` (the vehicle's own sign convention, as run_turning_circle;
/// a command beyond the servo limit acts at the limit) from u = settings.initial_speed_mps at
/// settings.initial_depth_m, the depth held there by `depth` (its type and gains; the gains'
/// defaults are the paper's). The trace's fin angles are in the vehicle's convention. Throws
/// InvalidParameterError for a depth controller that is not bc, smc or bismc, and as
/// simulate_six_dof does.
ManoeuvreRun run_turning_circle_holding_depth(const SixDofVehicle& vehicle, double rudder_rad,
                                              double duration_s, const DepthControlConfig& depth,
                                              const ManoeuvreSettings& settings);

}  // namespace auvsim

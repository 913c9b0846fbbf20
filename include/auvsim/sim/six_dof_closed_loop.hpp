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

/// Horizontal zig-zag fin_rad/switch_angle_rad (as run_zigzag: fin_rad > 0 turns to starboard
/// first, ψ increasing; fin_rad < 0 runs the mirror image) with the depth held as above. The
/// rudder law is the autopilot's: at each control tick it compares the measured heading change
/// with ±switch_angle_rad and reverses the rudder on the tick it is reached, as a real
/// autopilot would (the reference driver locates the instant exactly instead). The run's
/// switch_times_s are those ticks. Throws as run_turning_circle_holding_depth, and
/// InvalidParameterError for a zero fin or a switch angle outside (0, π/2).
ManoeuvreRun run_zigzag_holding_depth(const SixDofVehicle& vehicle, double fin_rad,
                                      double switch_angle_rad, double duration_s,
                                      const DepthControlConfig& depth,
                                      const ManoeuvreSettings& settings);

/// The spiral test (as run_spiral: each rudder of `rudders_rad`, the vehicle's convention, held
/// for `hold_s` in turn, the state carried on; rates averaged over the last `average_s` of each
/// hold) with the depth held as above, in one Simulator run. `largest_depth_deviation_m`
/// receives the largest |z − z0| of the whole run. hold_s and average_s must be whole numbers of
/// 10 ms control ticks, 0 < average_s ≤ hold_s; throws InvalidParameterError otherwise and as
/// run_turning_circle_holding_depth.
std::vector<SpiralPoint> run_spiral_holding_depth(const SixDofVehicle& vehicle,
                                                  const std::vector<double>& rudders_rad,
                                                  double hold_s, double average_s,
                                                  const DepthControlConfig& depth,
                                                  const ManoeuvreSettings& settings,
                                                  double& largest_depth_deviation_m);

}  // namespace auvsim

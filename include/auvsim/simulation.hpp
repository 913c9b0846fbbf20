// The fixed-step simulation loop. One control tick:
//   measure(state, current) → controllers → moments → inverse fin relation → saturation →
//   servo + plant integrated over the tick by RK4 substeps (current evaluated at each stage
//   time) → sample logged.
// Re-entrant: no global state; the same scenario and seed give bit-identical traces.
#pragma once

#include <vector>

#include "auvsim/metrics.hpp"
#include "auvsim/plant.hpp"
#include "auvsim/scenario.hpp"

namespace auvsim {

/// One logged sample, taken at a control tick before the plant moves on.
struct TraceSample {
  double time_s = 0;
  PlantState state{};       ///< η, ν_r, fin angles (rad, SI)
  Vector3 body_velocity{};  ///< absolute body velocity u, v, w [m/s]
  double psi_reference_rad = 0;
  double z_reference_m = 0;
  double theta_reference_rad = 0;  ///< NaN when the depth controller has none
  double rudder_command_rad = 0;   ///< saturated δ_d
  double elevator_command_rad = 0;
  double thrust_N = 0;
  Vector3 current_I{};
  double current_speed_mps = 0;
};

struct SimulationResult {
  std::vector<TraceSample> trace;  ///< every control tick, 0 … duration
  RunMetrics metrics;
};

/// One RK4 step of length h from time t with inputs held and the current evaluated at t,
/// t + h/2 and t + h.
class CurrentField;
PlantState rk4_step(const Vehicle& vehicle, const PlantState& state, const PlantInput& input,
                    const CurrentField& current, double t_s, double h_s);

/// Runs a scenario. Throws SimulationError when the state becomes non-finite or leaves the
/// physical bounds (|θ| ≥ 85°, speed through water > 20 m/s, |z| > 10 km), naming the time and
/// the variable.
SimulationResult simulate(const Scenario& scenario);

}  // namespace auvsim

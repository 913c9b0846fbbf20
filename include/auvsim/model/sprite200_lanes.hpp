// Lanes of Sprite 200 plants stepped in lockstep: a structure of arrays (one row per state
// variable, one column per plant) advanced by one RK4 step for every plant at once, so that the
// compiler's vector instructions take several plants per instruction (an SSE2, AVX2 or AVX-512
// body, core/lane_body.hpp).
//
// Bit for bit rk4_step(Sprite200Model, ...) of each lane (sim/plant.hpp): the same
// arithmetic (model/sprite200_kernel.hpp) in the same order, no fused multiply-add, and the
// stage trigonometry of core/trig.hpp; the sines and cosines at the step's start are given by
// the caller (each plant's own sin_cos, core/sincos.hpp). docs/performance.md says what it gains.
#pragma once

#include <cstddef>

#include "auvsim/core/lane_body.hpp"
#include "auvsim/model/sprite200.hpp"

namespace auvsim {

/// Plants per lockstep block: 8 doubles fill two AVX2 registers (four SSE2 ones).
inline constexpr std::size_t kPlantLanes = 8;

/// One RK4 step's data for kPlantLanes plants; entry [..][lane] is that plant's.
struct PlantLanes {
  alignas(64) double state[kStateSize][kPlantLanes];  ///< PlantState of each plant, in and out
  double rudder_command_rad[kPlantLanes];             ///< the held inputs (PlantInput)
  double elevator_command_rad[kPlantLanes];
  double thrust_N[kPlantLanes];
  /// Current velocity in {I} at the step's start, middle and end: [stage][axis x,y,z][lane].
  double current_I_mps[3][3][kPlantLanes];
  /// The step start's attitude and its sines and cosines (attitude_trig of the state).
  double theta_rad[kPlantLanes], psi_rad[kPlantLanes];
  double sin_theta[kPlantLanes], cos_theta[kPlantLanes];
  double sin_psi[kPlantLanes], cos_psi[kPlantLanes];
};

/// Sets lane `lane` of `lanes` from one plant's state, input, currents (at t, t + h/2, t + h)
/// and attitude trigonometry.
void set_plant_lane(PlantLanes& lanes, std::size_t lane, const PlantState& state,
                    const PlantInput& input, const Vector3& current_start,
                    const Vector3& current_middle, const Vector3& current_end,
                    const AttitudeTrig& trig);
/// The state of lane `lane`.
PlantState plant_lane_state(const PlantLanes& lanes, std::size_t lane);

/// One RK4 step of length h_s for every lane, with the fin-stop projection of
/// Sprite200Model::project: lanes.state becomes the states at the step's end. All lanes share
/// the plant `constants`; an unused lane may hold anything (it costs the same and is ignored).
/// `body`: the instruction set (the same bits on each); throws std::invalid_argument for one
/// the processor cannot run.
void rk4_step_lanes(const Sprite200Constants& constants, PlantLanes& lanes, double h_s,
                    LaneBody body = preferred_lane_body());

}  // namespace auvsim

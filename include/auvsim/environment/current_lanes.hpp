// The current of the runs of a lockstep block evaluated together: each lane's parts
// (CurrentField::parts) in, the velocities out, by current_velocity over lanes
// (environment/current_kernel.hpp), so every lane is CurrentField::velocity_I of its run bit for
// bit, on every lane body (core/lane_body.hpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "auvsim/core/lane_body.hpp"
#include "auvsim/environment/current_kernel.hpp"

namespace auvsim {

/// Runs per evaluation (the lockstep block's width).
inline constexpr std::size_t kCurrentLanes = 8;

/// One evaluation for kCurrentLanes runs; entry [lane] is that run's. An unused lane (speed 0)
/// gives zero.
struct CurrentLanes {
  alignas(64) double t_s[kCurrentLanes]{};
  double speed_mps[kCurrentLanes]{};
  double heading_rad[kCurrentLanes]{};
  double elevation_rad[kCurrentLanes]{};
  double heading_amplitude_rad[kCurrentLanes]{};
  double elevation_amplitude_rad[kCurrentLanes]{};
  double angular_frequency_radps[kCurrentLanes]{};
  std::uint64_t varying[kCurrentLanes]{};  ///< all ones where the direction oscillates, else 0
  double x_mps[kCurrentLanes]{};           ///< out: v_I of each lane
  double y_mps[kCurrentLanes]{};
  double z_mps[kCurrentLanes]{};
};

/// Sets lane `lane` from one run's parts at its time.
void set_current_lane(CurrentLanes& lanes, std::size_t lane, const CurrentPartsOf<double>& parts);
/// Clears lane `lane` (zero speed: a zero velocity).
void clear_current_lane(CurrentLanes& lanes, std::size_t lane);
/// Fills x_mps, y_mps, z_mps of every lane, with the instruction set `body` (the same bits on
/// each); throws std::invalid_argument for one the processor cannot run.
void evaluate_current_lanes(CurrentLanes& lanes, LaneBody body = preferred_lane_body());

}  // namespace auvsim

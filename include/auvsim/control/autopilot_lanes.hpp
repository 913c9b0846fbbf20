// The autopilots of a lockstep block's runs (sim/lockstep.hpp) in lanes (core/value_type.hpp):
// the controllers' laws and the fin allocation of up to kAutopilotLanes runs at once, each lane
// giving the bits of its run's Autopilot::decide by construction (the laws are the same
// templates: BismcHeadingLawOf, BismcDepthLawOf, FinAllocationOf, fin_stage). Guidance stays
// one run at a time (Autopilot::guide). For blocks whose runs all use the paper's proposal,
// BISMC, on both axes with one form, anti-windup and pitch-rate method, and a guidance law that
// does not steer the pitch; other blocks run each autopilot alone (Autopilot::update).
//
// The lanes are the lane body's registers (core/lane_body.hpp): 2 doubles for SSE2, 4 for AVX2,
// 8 for AVX-512, so that every comparison and select is one vector instruction; a block of 8
// runs is 4, 2 or 1 groups of them.
//
// Per tick: set_input(lane, sensed, guidance) for each running lane → decide() → output(lane);
// or, with every lane measured at once, set_sensed → set_guidance(lane) → decide() → fins().
// The lanes take the controllers' state when they are made; from then on the lanes hold it
// (the autopilots' own controllers are not advanced).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <variant>

#include "auvsim/actuators/fin_allocation.hpp"
#include "auvsim/control/autopilot.hpp"
#include "auvsim/control/bismc.hpp"
#include "auvsim/core/lane_body.hpp"
#include "auvsim/core/value_type.hpp"
#include "auvsim/model/vehicle_model.hpp"

namespace auvsim {

inline constexpr std::size_t kAutopilotLanes = 8;

/// The laws, inputs and outputs of lane_count<V> autopilots.
template <class V>
struct alignas(sizeof(V)) AutopilotLaneGroup {
  control::BismcHeadingLawOf<V> heading;
  control::BismcDepthLawOf<V> depth;
  FinAllocationOf<V> allocation;
  V dt_s{};
  // Inputs.
  MeasurementOf<V> sensed;
  V psi_ref_rad{}, psi_ref_rate_radps{};
  V z_ref_m{}, z_ref_rate_mps{}, z_ref_accel_mps2{};
  // Outputs.
  V yaw_moment_Nm{}, pitch_moment_Nm{}, theta_reference_rad{};
  FinStageOf<V> fins;
};

class AutopilotLanes {
 public:
  /// Lanes for `autopilots` (lane i the i-th, at most kAutopilotLanes) on lane body `body`,
  /// their controllers' state taken as it is now; nullopt where they cannot run in lanes (a
  /// family other than BISMC on an axis, a user's controller, forms, anti-windup or pitch-rate
  /// methods that differ, a guidance law that steers the pitch). Throws std::invalid_argument
  /// for a body the processor cannot run.
  static std::optional<AutopilotLanes> of(std::span<const Autopilot* const> autopilots,
                                          LaneBody body = preferred_lane_body());

  /// Lane i's input for the next decide: what its autopilot sees and its guidance's output for
  /// it. Throws std::logic_error for a guidance output with a pitch reference.
  void set_input(std::size_t lane, const Measurement& sensed, const GuidanceOutput& guidance);
  /// set_input in two parts, for a driver that measures every lane at once
  /// (sim/lockstep_lanes.hpp): what every lane's autopilot sees, then each lane's guidance.
  void set_sensed(const MeasurementOf<trig::f64x8>& sensed);
  void set_guidance(std::size_t lane, const GuidanceOutput& guidance);
  /// Every lane's guidance output at once (a block whose runs share one: sim/lockstep_lanes.hpp).
  void set_guidance(const GuidanceOutput& guidance);
  /// One tick of every lane (speed only depends on the body: every body gives the same bits).
  /// A lane whose input was not set since the last decide repeats its last input; its outputs
  /// are to be ignored.
  void decide();
  /// Lane i's output of the last decide for `guidance`, its input's guidance output
  /// (Autopilot::output of lane i's autopilot: throws SimulationError for a non-finite fin
  /// command).
  AutopilotOutput output(std::size_t lane, const Autopilot& autopilot,
                         const GuidanceOutput& guidance) const;
  /// The fin stage of the last decide, every lane (output's commands before its check that
  /// they are finite).
  FinStageOf<trig::f64x8> fins() const;

 private:
  using Sse2 = std::array<AutopilotLaneGroup<trig::f64x2>, kAutopilotLanes / 2>;
  using Avx2 = std::array<AutopilotLaneGroup<trig::f64x4>, kAutopilotLanes / 4>;
  using Avx512 = std::array<AutopilotLaneGroup<trig::f64x8>, 1>;
  AutopilotLanes() = default;
  std::variant<Sse2, Avx2, Avx512> groups_;
};

}  // namespace auvsim

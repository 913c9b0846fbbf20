#include "auvsim/control/autopilot_lanes.hpp"

#include <cstring>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "auvsim/control/common.hpp"
#include "auvsim/guidance/guidance_registry.hpp"

namespace auvsim {

namespace {

using control::BismcDepthController;
using control::BismcHeadingController;

const BismcHeadingController* heading_of(const Autopilot& a) {
  return dynamic_cast<const BismcHeadingController*>(a.heading_controller());
}
const BismcDepthController* depth_of(const Autopilot& a) {
  return dynamic_cast<const BismcDepthController*>(a.depth_controller());
}

/// Autopilot::decide, every lane of a group at once; inlined into one body per instruction set.
template <class V>
inline AUVSIM_VALUE_INLINE void decide_group(AutopilotLaneGroup<V>& g) {
  g.yaw_moment_Nm = g.heading.update(g.sensed, g.psi_ref_rad, g.psi_ref_rate_radps, g.dt_s);
  g.pitch_moment_Nm =
      g.depth.update(g.sensed, g.z_ref_m, g.z_ref_rate_mps, g.z_ref_accel_mps2, g.dt_s);
  g.theta_reference_rad = g.depth.pitch_reference_rad();
  g.fins = fin_stage(g.allocation, control::measured_speed_mps(g.sensed), true, g.yaw_moment_Nm,
                     V{}, true, g.pitch_moment_Nm, V{});
}

void decide_sse2(AutopilotLaneGroup<trig::f64x2>& g) { decide_group(g); }
AUVSIM_LANE_TARGET("avx2") void decide_avx2(AutopilotLaneGroup<trig::f64x4>& g) { decide_group(g); }
AUVSIM_LANE_TARGET("avx512f") void decide_avx512(AutopilotLaneGroup<trig::f64x8>& g) {
  decide_group(g);
}

void decide_one(AutopilotLaneGroup<trig::f64x2>& g) { decide_sse2(g); }
void decide_one(AutopilotLaneGroup<trig::f64x4>& g) { decide_avx2(g); }
void decide_one(AutopilotLaneGroup<trig::f64x8>& g) { decide_avx512(g); }

/// The lanes of one group of `Groups` (an array of AutopilotLaneGroup): block lane i is lane
/// i % width of group i / width.
template <class Groups>
constexpr std::size_t width_of() {
  return lane_count<decltype(Groups::value_type::dt_s)>;
}

/// The lanes take no pitch reference (AutopilotLanes::of refuses laws that give one).
void refuse_pitch_reference(const GuidanceOutput& guidance) {
  if (guidance.pitch_tracked) {
    throw std::logic_error(
        "AutopilotLanes: a guidance law whose registration says it gives no "
        "pitch reference gave one");
  }
}

}  // namespace

std::optional<AutopilotLanes> AutopilotLanes::of(std::span<const Autopilot* const> autopilots,
                                                 LaneBody body) {
  require_lane_body(body, "AutopilotLanes");
  if (autopilots.empty() || autopilots.size() > kAutopilotLanes) return std::nullopt;
  for (const Autopilot* autopilot : autopilots) {
    const GuidanceLaw* law = find_guidance_law(autopilot->config().guidance.law);
    if (!heading_of(*autopilot) || !depth_of(*autopilot) || law == nullptr || law->gives_pitch) {
      return std::nullopt;
    }
  }
  const Autopilot& first = *autopilots.front();
  const control::BismcLoop& first_heading = heading_of(first)->law().loop();
  const control::BismcDepthLaw& first_depth = depth_of(first)->law();
  for (const Autopilot* autopilot : autopilots) {
    const control::BismcLoop& heading = heading_of(*autopilot)->law().loop();
    const control::BismcDepthLaw& depth = depth_of(*autopilot)->law();
    if (heading.gains().form != first_heading.gains().form ||
        depth.inner_loop().gains().form != first_depth.inner_loop().gains().form ||
        depth.inner_loop().gains().anti_windup != first_depth.inner_loop().gains().anti_windup ||
        depth.pitch_rate_method() != first_depth.pitch_rate_method()) {
      return std::nullopt;
    }
  }
  AutopilotLanes lanes;
  switch (body) {
    case LaneBody::scalar:
    case LaneBody::sse2:
      lanes.groups_.emplace<Sse2>();
      break;
    case LaneBody::avx2:
      lanes.groups_.emplace<Avx2>();
      break;
    case LaneBody::avx512:
      lanes.groups_.emplace<Avx512>();
      break;
  }
  std::visit(
      [&](auto& groups) {
        constexpr std::size_t width = width_of<std::remove_cvref_t<decltype(groups)>>();
        for (std::size_t i = 0; i < kAutopilotLanes; ++i) {
          // Lanes past the block's runs repeat its first, so that their arithmetic stays finite.
          const Autopilot& autopilot = *autopilots[i < autopilots.size() ? i : 0];
          auto& g = groups[i / width];
          const std::size_t l = i % width;
          set_lane(g.heading, l, heading_of(autopilot)->law());
          set_lane(g.depth, l, depth_of(autopilot)->law());
          set_lane(g.allocation, l, autopilot.allocation());
          set_lane_value(g.dt_s, l, autopilot.config().control_period_s);
        }
      },
      lanes.groups_);
  return lanes;
}

void AutopilotLanes::set_input(std::size_t lane, const Measurement& sensed,
                               const GuidanceOutput& guidance) {
  set_guidance(lane, guidance);
  std::visit(
      [&](auto& groups) {
        constexpr std::size_t width = width_of<std::remove_cvref_t<decltype(groups)>>();
        set_lane(groups.at(lane / width).sensed, lane % width, sensed);
      },
      groups_);
}

void AutopilotLanes::set_sensed(const MeasurementOf<trig::f64x8>& sensed) {
  std::visit(
      [&](auto& groups) {
        using V = decltype(groups[0].dt_s);
        constexpr std::size_t width = lane_count<V>;
        const auto from = MeasurementOf<trig::f64x8>::lane_fields(sensed);
        for (std::size_t group = 0; group < groups.size(); ++group) {
          auto to = MeasurementOf<V>::lane_fields(groups[group].sensed);
          [&]<std::size_t... k>(std::index_sequence<k...>) {
            (std::memcpy(
                 &std::get<k>(to),
                 reinterpret_cast<const char*>(&std::get<k>(from)) + group * width * sizeof(double),
                 sizeof(V)),
             ...);
          }
          (std::make_index_sequence<std::tuple_size_v<decltype(to)>>{});
        }
      },
      groups_);
}

void AutopilotLanes::set_guidance(std::size_t lane, const GuidanceOutput& guidance) {
  refuse_pitch_reference(guidance);
  std::visit(
      [&](auto& groups) {
        constexpr std::size_t width = width_of<std::remove_cvref_t<decltype(groups)>>();
        auto& g = groups.at(lane / width);
        const std::size_t l = lane % width;
        set_lane_value(g.psi_ref_rad, l, guidance.heading_tracked.value);
        set_lane_value(g.psi_ref_rate_radps, l, guidance.heading_tracked.rate);
        set_lane_value(g.z_ref_m, l, guidance.depth_tracked.value);
        set_lane_value(g.z_ref_rate_mps, l, guidance.depth_tracked.rate);
        set_lane_value(g.z_ref_accel_mps2, l, guidance.depth_tracked.accel);
      },
      groups_);
}

void AutopilotLanes::set_guidance(const GuidanceOutput& guidance) {
  refuse_pitch_reference(guidance);
  std::visit(
      [&](auto& groups) {
        using V = decltype(groups[0].dt_s);
        for (auto& g : groups) {
          g.psi_ref_rad = broadcast<V>(guidance.heading_tracked.value);
          g.psi_ref_rate_radps = broadcast<V>(guidance.heading_tracked.rate);
          g.z_ref_m = broadcast<V>(guidance.depth_tracked.value);
          g.z_ref_rate_mps = broadcast<V>(guidance.depth_tracked.rate);
          g.z_ref_accel_mps2 = broadcast<V>(guidance.depth_tracked.accel);
        }
      },
      groups_);
}

void AutopilotLanes::decide() {
  std::visit(
      [](auto& groups) {
        for (auto& g : groups) decide_one(g);
      },
      groups_);
}

AutopilotOutput AutopilotLanes::output(std::size_t lane, const Autopilot& autopilot,
                                       const GuidanceOutput& guidance) const {
  return std::visit(
      [&](const auto& groups) {
        constexpr std::size_t width = width_of<std::remove_cvref_t<decltype(groups)>>();
        const auto& g = groups.at(lane / width);
        const std::size_t l = lane % width;
        const FinStageOf<double> fins{
            lane_value(g.fins.rudder_rad, l), lane_value(g.fins.elevator_rad, l),
            lane_holds(g.fins.rudder_finite, l), lane_holds(g.fins.elevator_finite, l)};
        return autopilot.output(lane_value(g.sensed.time_s, l), guidance,
                                lane_value(g.yaw_moment_Nm, l), lane_value(g.pitch_moment_Nm, l),
                                lane_value(g.theta_reference_rad, l), fins);
      },
      groups_);
}

FinStageOf<trig::f64x8> AutopilotLanes::fins() const {
  FinStageOf<trig::f64x8> out;
  std::visit(
      [&](const auto& groups) {
        using V = decltype(groups[0].dt_s);
        constexpr std::size_t width = lane_count<V>;
        for (std::size_t group = 0; group < groups.size(); ++group) {
          const FinStageOf<V>& f = groups[group].fins;
          const std::size_t at = group * width * sizeof(double);
          std::memcpy(reinterpret_cast<char*>(&out.rudder_rad) + at, &f.rudder_rad, sizeof(V));
          std::memcpy(reinterpret_cast<char*>(&out.elevator_rad) + at, &f.elevator_rad, sizeof(V));
          std::memcpy(reinterpret_cast<char*>(&out.rudder_finite) + at, &f.rudder_finite,
                      sizeof(V));
          std::memcpy(reinterpret_cast<char*>(&out.elevator_finite) + at, &f.elevator_finite,
                      sizeof(V));
        }
      },
      groups_);
  return out;
}

}  // namespace auvsim

// Guidance on a clock: the heading and depth reference schedules (steps or breakpoints) with
// their optional first-order prefilters (guidance/reference.hpp), the paper's guidance. Each
// tick at time t:
//   reported:  ψ_d(t), z_d(t) from the schedules (rates from the breakpoints' slopes)
//   tracked:   the reported references through the prefilters (pass-through where τ = 0)
// It has no log fields of its own; its segments are the schedules' times.
#pragma once

#include "auvsim/guidance/guidance.hpp"
#include "auvsim/guidance/reference.hpp"

namespace auvsim {

class ScheduleGuidance final : public Guidance {
 public:
  explicit ScheduleGuidance(const ReferenceGuidance& config);
  void reset() override;
  GuidanceOutput update(const Measurement& m, double dt_s) override;
  ReferenceSegments reference_segments() const override;
  std::string_view name() const override { return "schedule"; }
  /// Whether `other` gives this law's outputs tick for tick: the same schedules and prefilters
  /// and both reset and updated as often since, with the same dt. Its output depends on the
  /// measurement's time alone, so runs whose ticks share their times share its outputs (a
  /// lockstep block, sim/lockstep_lanes.hpp).
  bool gives_the_same_as(const ScheduleGuidance& other) const;

 private:
  ReferenceGuidance config_;
  ReferenceFilter heading_prefilter_;
  ReferenceFilter depth_prefilter_;
  /// The schedules' segments of the last tick (ReferenceSchedule::sample's hints).
  std::size_t heading_segment_ = ReferenceSchedule::kNoSegment;
  std::size_t depth_segment_ = ReferenceSchedule::kNoSegment;
  std::size_t updates_ = 0;  ///< since the last reset
};

}  // namespace auvsim

#include "auvsim/guidance/schedule_guidance.hpp"

namespace auvsim {

ScheduleGuidance::ScheduleGuidance(const ReferenceGuidance& config)
    : config_(config),
      heading_prefilter_(config.heading_prefilter),
      depth_prefilter_(config.depth_prefilter) {}

void ScheduleGuidance::reset() {
  heading_prefilter_.reset();
  depth_prefilter_.reset();
  heading_segment_ = depth_segment_ = ReferenceSchedule::kNoSegment;
}

GuidanceOutput ScheduleGuidance::update(const Measurement& m, double dt_s) {
  GuidanceOutput out;
  out.heading_reported = config_.heading.sample(m.time_s, heading_segment_);
  out.depth_reported = config_.depth.sample(m.time_s, depth_segment_);
  out.heading_tracked = heading_prefilter_.apply(out.heading_reported, dt_s);
  out.depth_tracked = depth_prefilter_.apply(out.depth_reported, dt_s);
  return out;
}

ReferenceSegments ScheduleGuidance::reference_segments() const {
  return {config_.heading.times_s(), config_.depth.times_s(),
          config_.heading.kind() == ReferenceSchedule::Kind::steps,
          config_.depth.kind() == ReferenceSchedule::Kind::steps};
}

}  // namespace auvsim

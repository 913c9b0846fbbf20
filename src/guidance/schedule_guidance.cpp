#include "auvsim/guidance/schedule_guidance.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>

namespace auvsim {

ScheduleGuidance::ScheduleGuidance(const ReferenceGuidance& config)
    : config_(config),
      heading_prefilter_(config.heading_prefilter),
      depth_prefilter_(config.depth_prefilter) {}

void ScheduleGuidance::reset() {
  heading_prefilter_.reset();
  depth_prefilter_.reset();
  heading_segment_ = depth_segment_ = ReferenceSchedule::kNoSegment;
  updates_ = 0;
}

namespace {
bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool same_schedule(const ReferenceSchedule& a, const ReferenceSchedule& b) {
  const auto same_list = [](const std::vector<double>& x, const std::vector<double>& y) {
    return x.size() == y.size() && std::equal(x.begin(), x.end(), y.begin(), same_bits);
  };
  return a.kind() == b.kind() && same_list(a.times_s(), b.times_s()) &&
         same_list(a.values(), b.values());
}
}  // namespace

bool ScheduleGuidance::gives_the_same_as(const ScheduleGuidance& other) const {
  return updates_ == other.updates_ && same_schedule(config_.heading, other.config_.heading) &&
         same_schedule(config_.depth, other.config_.depth) &&
         same_bits(config_.heading_prefilter.time_constant_s,
                   other.config_.heading_prefilter.time_constant_s) &&
         same_bits(config_.depth_prefilter.time_constant_s,
                   other.config_.depth_prefilter.time_constant_s);
}

GuidanceOutput ScheduleGuidance::update(const Measurement& m, double dt_s) {
  ++updates_;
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

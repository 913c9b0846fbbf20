#include "auvsim/guidance/path_following.hpp"

#include <cmath>
#include <numbers>

#include "auvsim/core/numeric.hpp"
#include "auvsim/core/sincos.hpp"

namespace auvsim {

namespace {

const std::array<GuidanceLogField, kPathLogFieldCount>& shared_fields() {
  static const std::array<GuidanceLogField, kPathLogFieldCount> fields{
      GuidanceLogField{"cross_track_m", "m",
                       "y_e, the measured position's distance from the active leg, positive to "
                       "starboard of its direction"},
      GuidanceLogField{"along_track_m", "m", "s, along the active leg from its first waypoint"},
      GuidanceLogField{"leg", "-", "the active leg k (waypoints k → k+1), from 0"},
      GuidanceLogField{"path_angle_deg", "deg", "π_k, the active leg's direction from north"},
      GuidanceLogField{"vertical_track_m", "m",
                       "z − z_p(s), the depth below the path at the along-track position"},
      GuidanceLogField{"crab_angle_deg", "deg",
                       "the measured crab angle χ − ψ, course over ground less heading"},
  };
  return fields;
}

}  // namespace

PathFollowingGuidance::PathFollowingGuidance(const ReferenceGuidance& config, std::string_view name,
                                             std::vector<GuidanceLogField> own_fields)
    : path_(config.path),
      name_(name),
      heading_prefilter_(config.heading_prefilter),
      depth_prefilter_(config.depth_prefilter) {
  throw_if_invalid(with_key_prefix(check_path(path_), "guidance.path."));
  fields_.assign(shared_fields().begin(), shared_fields().end());
  fields_.insert(fields_.end(), own_fields.begin(), own_fields.end());
}

void PathFollowingGuidance::reset() {
  heading_prefilter_.reset();
  depth_prefilter_.reset();
  leg_ = 0;
  started_ = false;
  previous_psi_d_rad_ = 0;
  reset_law();
}

GuidanceOutput PathFollowingGuidance::update(const Measurement& m, double dt_s) {
  LegGeometry g = leg_geometry(path_, leg_, m.x_m, m.y_m, m.z_m);
  while (leg_ + 1 < path_.leg_count() && reached_leg_end(path_, leg_, g, m.x_m, m.y_m)) {
    ++leg_;
    g = leg_geometry(path_, leg_, m.x_m, m.y_m, m.z_m);
  }

  GuidanceOutput out;
  std::span<double> own_log(out.log.values.data() + kPathLogFieldCount,
                            fields_.size() - kPathLogFieldCount);
  const Steering steering = steer(g, m, dt_s, own_log);
  double psi_d = steering.heading_rad;
  // Continuous ψ_d: the branch nearest the previous one (the first near the measured heading).
  const double anchor = started_ ? previous_psi_d_rad_ : m.psi_rad;
  psi_d = anchor + wrap_angle(psi_d - anchor);
  previous_psi_d_rad_ = psi_d;
  started_ = true;

  out.heading_reported = {psi_d, 0, 0};
  out.depth_reported = {g.path_depth_m, 0, 0};
  out.heading_tracked = heading_prefilter_.apply(out.heading_reported, dt_s);
  out.depth_tracked = depth_prefilter_.apply(out.depth_reported, dt_s);
  if (!std::isnan(steering.pitch_rad))
    out.pitch_tracked = ReferenceSample{steering.pitch_rad, 0, 0};

  // Course over ground less heading, roll neglected: atan2(v, u cos θ + w sin θ).
  const SinCos theta = trig::sincos_of(m.theta_rad);
  const double crab_rad = std::atan2(m.v_mps, m.u_mps * theta.cos + m.w_mps * theta.sin);
  out.log.values[0] = g.cross_track_m;
  out.log.values[1] = g.along_track_m;
  out.log.values[2] = static_cast<double>(leg_);
  out.log.values[3] = rad_to_deg(g.path_angle_rad);
  out.log.values[4] = g.vertical_track_m;
  out.log.values[5] = rad_to_deg(crab_rad);
  out.log.count = fields_.size();
  return out;
}

ReferenceSegments PathFollowingGuidance::reference_segments() const {
  // One segment each, the references continuous: ASSE averages the tail of the window.
  return {{}, {}, false, false};
}

}  // namespace auvsim

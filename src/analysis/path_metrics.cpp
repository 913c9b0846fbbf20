#include "auvsim/analysis/path_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace auvsim {

PathSummary summary_of(const PathMetrics& m) {
  return {m.cross_track_rms_m, m.cross_track_max_m, m.vertical_track_rms_m,
          static_cast<double>(m.waypoints_reached), m.completion_time_s};
}

PathMetricsAccumulator::PathMetricsAccumulator(Path path) : path_(std::move(path)) {
  out_.waypoint_count = path_.waypoints.size();
  out_.completion_time_s = std::numeric_limits<double>::quiet_NaN();
}

void PathMetricsAccumulator::on_start(const RunStart& run) {
  for (std::size_t i = 0; i < run.guidance_fields.size(); ++i) {
    if (run.guidance_fields[i].name == "leg") leg_field_ = i;
  }
}

void PathMetricsAccumulator::close_leg(double end_s) {
  LegMetrics leg;
  leg.leg = leg_;
  leg.start_s = leg_start_s_;
  leg.end_s = end_s;
  const double half_s = 0.5 * (leg_start_s_ + end_s);
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < leg_times_s_.size(); ++i) {
    if (leg_times_s_[i] >= half_s) {
      sum += leg_errors_m_[i];
      ++n;
    }
  }
  leg.steady_cross_track_m = n > 0 ? sum / static_cast<double>(n) : 0.0;
  out_.legs.push_back(leg);
  leg_times_s_.clear();
  leg_errors_m_.clear();
}

void PathMetricsAccumulator::on_tick(const LogRecord& r) {
  if (!leg_field_ || path_.leg_count() == 0) return;
  const auto logged = static_cast<std::size_t>(r.guidance_log.values[*leg_field_]);
  const std::size_t leg = std::min(logged, path_.leg_count() - 1);
  if (!leg_open_) {
    leg_ = leg;
    leg_start_s_ = r.time_s;
    leg_open_ = true;
  }
  while (leg_ < leg) {
    close_leg(r.time_s);
    out_.switch_times_s.push_back(r.time_s);
    ++leg_;
    leg_start_s_ = r.time_s;
  }
  const LegGeometry g = leg_geometry(path_, leg_, r.vehicle.x_m, r.vehicle.y_m, r.vehicle.z_m);
  const double y_e = g.cross_track_m;
  sum_squares_ += y_e * y_e;
  sum_abs_ += std::abs(y_e);
  out_.cross_track_max_m = std::max(out_.cross_track_max_m, std::abs(y_e));
  vertical_sum_squares_ += g.vertical_track_m * g.vertical_track_m;
  out_.vertical_track_max_m = std::max(out_.vertical_track_max_m, std::abs(g.vertical_track_m));
  ++ticks_;
  leg_times_s_.push_back(r.time_s);
  leg_errors_m_.push_back(y_e);
  if (leg_ + 1 == path_.leg_count() && std::isnan(out_.completion_time_s) &&
      reached_leg_end(path_, leg_, g, r.vehicle.x_m, r.vehicle.y_m)) {
    out_.completion_time_s = r.time_s;
    out_.switch_times_s.push_back(r.time_s);
  }
  last_time_s_ = r.time_s;
}

void PathMetricsAccumulator::on_finish() {
  if (finished_) return;
  finished_ = true;
  if (leg_open_) close_leg(last_time_s_);
  if (ticks_ > 0) {
    out_.cross_track_rms_m = std::sqrt(sum_squares_ / static_cast<double>(ticks_));
    out_.cross_track_mae_m = sum_abs_ / static_cast<double>(ticks_);
    out_.vertical_track_rms_m = std::sqrt(vertical_sum_squares_ / static_cast<double>(ticks_));
  }
  out_.waypoints_reached = out_.switch_times_s.size();
}

PathMetrics PathMetricsAccumulator::result() const {
  if (!leg_field_) {
    throw std::logic_error("PathMetricsAccumulator: the run logged no 'leg' guidance field");
  }
  if (!finished_) throw std::logic_error("PathMetricsAccumulator: result() before on_finish()");
  return out_;
}

}  // namespace auvsim

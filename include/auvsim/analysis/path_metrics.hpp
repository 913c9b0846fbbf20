// Path-following metrics of a run (summary.json's metrics.path; docs/guidance.md). From each
// tick's true position against the leg the guidance law had active (its "leg" log field):
//   cross_track_rms_m, cross_track_mae_m, cross_track_max_m   over every tick of the run
//   (the ticks are evenly spaced, so these are time averages), y_e positive to starboard;
//   vertical_track_rms_m, vertical_track_max_m   the same of z − z_p(s), for 3-D paths;
//   switch_times_s          when the logged leg moved on, and when the last waypoint was reached
//                           (the path's switching rule on the true position);
//   waypoints_reached       how many of the waypoints after the first (the switches, plus the
//                           last once reached); completion_time_s: when the last was (else NaN);
//   per leg: its start and end time and its steady cross-track error, the mean y_e over the
//   second half of the time the leg was active (the first half is the settling after the
//   switch; the last leg's time ends with the run).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "auvsim/analysis/metrics.hpp"
#include "auvsim/guidance/path.hpp"
#include "auvsim/sim/record.hpp"

namespace auvsim {

struct LegMetrics {
  std::size_t leg = 0;
  double start_s = 0;
  double end_s = 0;
  double steady_cross_track_m = 0;  ///< mean y_e over the second half of [start, end]
};

struct PathMetrics {
  double cross_track_rms_m = 0;
  double cross_track_mae_m = 0;
  double cross_track_max_m = 0;  ///< max |y_e|
  /// The depth below the path at the along-track position, z − z_p(s): RMS and max |·|.
  double vertical_track_rms_m = 0;
  double vertical_track_max_m = 0;
  std::size_t waypoints_reached = 0;
  std::size_t waypoint_count = 0;
  double completion_time_s = 0;  ///< NaN when the last waypoint was not reached
  std::vector<double> switch_times_s;
  std::vector<LegMetrics> legs;  ///< the legs that were active, in order
};

/// The scalars a campaign stores (RunMetrics::path).
PathSummary summary_of(const PathMetrics& metrics);

/// A sink that measures a path-following run; needs the law's "leg" log field (every
/// path-following law writes it, guidance/path_following.hpp). result() after the run.
class PathMetricsAccumulator final : public TickSink {
 public:
  explicit PathMetricsAccumulator(Path path);
  void on_start(const RunStart& run) override;
  void on_tick(const LogRecord& record) override;
  void on_finish() override;
  /// Throws std::logic_error when the run logged no "leg" field.
  PathMetrics result() const;

 private:
  void close_leg(double end_s);

  Path path_;
  std::optional<std::size_t> leg_field_;
  PathMetrics out_;
  double sum_squares_ = 0, sum_abs_ = 0, vertical_sum_squares_ = 0;
  std::size_t ticks_ = 0;
  std::size_t leg_ = 0;
  bool leg_open_ = false;
  double leg_start_s_ = 0, last_time_s_ = 0;
  std::vector<double> leg_times_s_, leg_errors_m_;  ///< the active leg's samples
  bool finished_ = false;
};

}  // namespace auvsim

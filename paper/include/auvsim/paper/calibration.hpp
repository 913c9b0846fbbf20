// The calibration search: a grid over the parameters the paper leaves out, scored against the
// paper's Table 4 and 5 values. Written so anyone can rerun it (`auvsim calibrate`), and so the
// chosen profile (data/profiles/calibrated.toml) can be traced to a row of its output.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "auvsim/io/profile_file.hpp"
#include "auvsim/paper/study.hpp"

namespace auvsim::paper {

struct CalibrationGrid {
  std::vector<double> heading_prefilter_s{0.0, 1.0, 1.5, 2.0, 2.5, 3.0};
  std::vector<double> rudder_area_scale{1.0, 0.5, 0.25};
  std::vector<double> elevator_area_scale{1.0, 0.5};
  /// Pitch reference limit shared by the three depth controllers [deg] (gain theta_limit_deg).
  std::vector<double> theta_limit_deg{30.0};
};

struct CalibrationPoint {
  double heading_prefilter_s = 0;
  double rudder_area_scale = 1;
  double elevator_area_scale = 1;
  double theta_limit_deg = 30;
  /// RMS of log(ours / paper) over IAE and ITAE of heading and depth, Cases 1–4 × 3 families
  /// (48 numbers). 0 is a perfect match; 0.1 is about 10 % off on average.
  double score = 0;
  double heading_score = 0;  ///< the same over the heading numbers only
  double depth_score = 0;
};

/// Evaluates every grid point (12 runs each) starting from `base` (its prefilters, scales and
/// gains are replaced by the grid's values). Runs on options.threads threads.
std::vector<CalibrationPoint> run_calibration(const ReproduceOptions& options, const Profile& base,
                                              const CalibrationGrid& grid);

/// The grid and its scores as CSV text (one row per point, best first).
std::string calibration_to_csv(const std::vector<CalibrationPoint>& points);

}  // namespace auvsim::paper

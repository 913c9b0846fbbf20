#include "auvsim/paper/calibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include "auvsim/core/error.hpp"
#include "auvsim/core/job_pool.hpp"
#include "auvsim/paper/paper_tables.hpp"

namespace auvsim::paper {

std::vector<CalibrationPoint> run_calibration(const ReproduceOptions& options, const Profile& base,
                                              const CalibrationGrid& grid) {
  const PaperTables paper = PaperTables::load(options.paper_tables);

  std::vector<CalibrationPoint> points;
  for (double prefilter : grid.heading_prefilter_s) {
    for (double rudder : grid.rudder_area_scale) {
      for (double elevator : grid.elevator_area_scale) {
        for (double theta_limit : grid.theta_limit_deg) {
          points.push_back({prefilter, rudder, elevator, theta_limit, 0, 0, 0});
        }
      }
    }
  }
  // One job per (point, case, family); metrics land in a flat table, scored afterwards.
  const std::vector<std::string>& families = paper::families();
  const std::size_t per_point = 4 * families.size();
  std::vector<RunMetrics> metrics(points.size() * per_point);
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  parallel_for(metrics.size(), options.threads, [&](std::size_t job) {
    const CalibrationPoint& p = points[job / per_point];
    const std::size_t within = job % per_point;
    Profile profile = base;
    profile.heading_prefilter_s = p.heading_prefilter_s;
    profile.rudder_area_scale = p.rudder_area_scale;
    profile.elevator_area_scale = p.elevator_area_scale;
    for (const std::string& family : families) {
      GainTable limit;
      limit.family = *parse_controller_type(family);
      limit.table = "depth.gains." + family;
      limit.file = "calibration grid";
      limit.gains.push_back({"theta_limit_deg", p.theta_limit_deg, 0});
      profile.depth_gains.push_back(limit);
    }
    metrics[job] = run_case(options, profile, static_cast<int>(within / families.size()) + 1,
                            families[within % families.size()]);
    // A progress line at every tenth of the grid.
    const std::size_t finished = ++done;
    if (options.progress &&
        finished * 10 / metrics.size() != (finished - 1) * 10 / metrics.size()) {
      std::lock_guard lock(progress_mutex);
      options.progress(
          fmt::format("  {:3}% of {} runs", finished * 100 / metrics.size(), metrics.size()));
    }
  });

  for (std::size_t i = 0; i < points.size(); ++i) {
    double all = 0, heading = 0, depth = 0;
    int n_heading = 0, n_depth = 0;
    for (std::size_t within = 0; within < per_point; ++within) {
      const RunMetrics& m = metrics[i * per_point + within];
      const int c = static_cast<int>(within / families.size()) + 1;
      const std::string& family = families[within % families.size()];
      for (const char* metric : {"IAE", "ITAE"}) {
        const bool iae = std::string(metric) == "IAE";
        const double h = iae ? m.heading_deg.IAE : m.heading_deg.ITAE;
        const double d = iae ? m.depth_m.IAE : m.depth_m.ITAE;
        const double paper_h = paper.value(c, family, "heading", metric);
        const double paper_d = paper.value(c, family, "depth", metric);
        if (!std::isfinite(paper_h) || !std::isfinite(paper_d)) {
          throw InputError(options.paper_tables, 0, fmt::format("cases.case{}.{}", c, family),
                           std::string("the paper tables give no ") + metric +
                               " for this case and family; the calibration scores against it");
        }
        const double lh = std::log(h / paper_h);
        const double ld = std::log(d / paper_d);
        heading += lh * lh;
        depth += ld * ld;
        ++n_heading;
        ++n_depth;
      }
    }
    all = heading + depth;
    points[i].score = std::sqrt(all / (n_heading + n_depth));
    points[i].heading_score = std::sqrt(heading / n_heading);
    points[i].depth_score = std::sqrt(depth / n_depth);
  }
  std::stable_sort(
      points.begin(), points.end(),
      [](const CalibrationPoint& a, const CalibrationPoint& b) { return a.score < b.score; });
  return points;
}

std::string calibration_to_csv(const std::vector<CalibrationPoint>& points) {
  std::string out =
      "rank,heading_prefilter_s,rudder_area_scale,elevator_area_scale,theta_limit_deg,"
      "score_rms_log,"
      "heading_score_rms_log,depth_score_rms_log\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const CalibrationPoint& p = points[i];
    out += fmt::format("{},{:g},{:g},{:g},{:g},{:.4f},{:.4f},{:.4f}\n", i + 1,
                       p.heading_prefilter_s, p.rudder_area_scale, p.elevator_area_scale,
                       p.theta_limit_deg, p.score, p.heading_score, p.depth_score);
  }
  return out;
}

}  // namespace auvsim::paper

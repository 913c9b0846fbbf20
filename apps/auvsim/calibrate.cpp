// auvsim calibrate: the grid search behind data/profiles/calibrated.toml.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <sstream>

#include "auvsim/io/outputs.hpp"
#include "auvsim/paper/calibration.hpp"
#include "command.hpp"

namespace auvsim::cli {

int calibrate_command(CalibrateOptions o) {
  check_output_folder("--out", o.study.out_dir, {"calibration.csv"});
  const Profile base = load_profile(paper::profile_file(o.study));
  const auto start = std::chrono::steady_clock::now();
  print_line(fmt::format("calibration grid: {} x {} x {} x {} points, 12 runs each",
                         o.grid.heading_prefilter_s.size(), o.grid.rudder_area_scale.size(),
                         o.grid.elevator_area_scale.size(), o.grid.theta_limit_deg.size()));
  o.study.progress = print_line;
  const std::vector<paper::CalibrationPoint> points = paper::run_calibration(o.study, base, o.grid);
  const std::string csv = paper::calibration_to_csv(points);
  const std::string csv_path =
      (std::filesystem::path(o.study.out_dir) / "calibration.csv").string();
  write_file_atomically(csv_path, csv);
  fmt::print("{} points in {:.1f} s; best five (score = RMS of log(ours/paper), IAE and ITAE):\n",
             points.size(),
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  std::istringstream lines(csv);
  std::string line;
  for (int k = 0; k < 6 && std::getline(lines, line); ++k) fmt::print("  {}\n", line);
  fmt::print("wrote {}\n", csv_path);
  return 0;
}

}  // namespace auvsim::cli

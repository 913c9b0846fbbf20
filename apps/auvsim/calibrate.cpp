// auvsim calibrate: the grid search behind data/profiles/calibrated.toml.
#include <fmt/format.h>

#include <chrono>
#include <memory>
#include <sstream>

#include "auvsim/io/outputs.hpp"
#include "auvsim/paper/calibration.hpp"
#include "command.hpp"

namespace auvsim::cli {

namespace {
struct CalibrateOptions {
  paper::ReproduceOptions study;
  paper::CalibrationGrid grid;
};

int calibrate(CalibrateOptions& o) {
  const Profile base = load_profile(paper::profile_file(o.study));
  const auto start = std::chrono::steady_clock::now();
  print_line(fmt::format("calibration grid: {} x {} x {} x {} points, 12 runs each",
                         o.grid.heading_prefilter_s.size(), o.grid.rudder_area_scale.size(),
                         o.grid.elevator_area_scale.size(), o.grid.theta_limit_deg.size()));
  o.study.progress = print_line;
  const std::vector<paper::CalibrationPoint> points = paper::run_calibration(o.study, base, o.grid);
  const std::string csv = paper::calibration_to_csv(points);
  write_file_atomically(o.study.out_dir + "/calibration.csv", csv);
  fmt::print("{} points in {:.1f} s; best five (score = RMS of log(ours/paper), IAE and ITAE):\n",
             points.size(),
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  std::istringstream lines(csv);
  std::string line;
  for (int k = 0; k < 6 && std::getline(lines, line); ++k) fmt::print("  {}\n", line);
  fmt::print("wrote {}/calibration.csv\n", o.study.out_dir);
  return 0;
}
}  // namespace

Command add_calibrate_command(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  o->study.scenario_dir = data_path("data/scenarios");
  o->study.paper_tables = data_path("data/paper/paper_tables.json");
  o->study.out_dir = "results/calibration";
  o->study.profile = "paper-literal";
  CLI::App* sub = app.add_subcommand(
      "calibrate", "Grid search over what the paper leaves out, scored against Tables 4-5");
  sub->add_option("--out", o->study.out_dir, "Folder for calibration.csv")->capture_default_str();
  sub->add_option("--base-profile", o->study.profile, "Profile the grid starts from")
      ->capture_default_str();
  sub->add_option("--prefilter", o->grid.heading_prefilter_s,
                  "Heading reference prefilter time constants [s]")
      ->delimiter(',');
  sub->add_option("--rudder-scale", o->grid.rudder_area_scale, "Rudder area scales [-]")
      ->delimiter(',');
  sub->add_option("--elevator-scale", o->grid.elevator_area_scale, "Elevator area scales [-]")
      ->delimiter(',');
  sub->add_option("--theta-limit", o->grid.theta_limit_deg,
                  "Pitch reference limits of the depth controllers [deg]")
      ->delimiter(',');
  return {sub, [o] { return calibrate(*o); }};
}

}  // namespace auvsim::cli

#include "auvsim/output.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "auvsim/util.hpp"

namespace auvsim {

void write_file_atomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec)
      throw std::runtime_error("cannot create folder " + target.parent_path().string() + ": " +
                               ec.message());
  }
  const fs::path temporary = target.string() + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open " + temporary.string() + " for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(temporary, ec);
      throw std::runtime_error("failed writing " + temporary.string());
    }
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + path);
  }
}

namespace {

/// Appends numbers to a row with std::to_chars (the shortest exact code path of the standard
/// library; several times faster than stream or fmt formatting at a fixed precision).
class RowWriter {
 public:
  explicit RowWriter(std::string& out) : out_(out) {}
  void general(double value, bool comma = true) {  // like printf("%.6g")
    char* end =
        std::to_chars(buffer_, buffer_ + sizeof buffer_, value, std::chars_format::general, 6).ptr;
    put(end, comma);
  }
  void fixed4(double value, bool comma = true) {  // like printf("%.4f")
    char* end =
        std::to_chars(buffer_, buffer_ + sizeof buffer_, value, std::chars_format::fixed, 4).ptr;
    put(end, comma);
  }
  void empty(bool comma = true) {
    if (comma) out_.push_back(',');
  }

 private:
  void put(char* end, bool comma) {
    out_.append(buffer_, end);
    if (comma) out_.push_back(',');
  }
  std::string& out_;
  char buffer_[64];
};

}  // namespace

std::string trace_to_csv(const std::vector<TraceSample>& trace, std::size_t stride) {
  std::string out =
      "time_s,x_m,y_m,z_m,theta_deg,psi_deg,u_mps,v_mps,w_mps,q_degps,r_degps,u_r_mps,v_r_mps,"
      "w_r_mps,psi_ref_deg,z_ref_m,theta_ref_deg,rudder_cmd_deg,rudder_deg,elevator_cmd_deg,"
      "elevator_deg,thrust_N,current_north_mps,current_east_mps,current_down_mps,"
      "current_speed_mps\n";
  stride = std::max<std::size_t>(stride, 1);
  out.reserve(out.size() + (trace.size() / stride + 1) * 300);
  RowWriter row(out);
  for (std::size_t k = 0; k < trace.size(); ++k) {
    if (k % stride != 0 && k + 1 != trace.size()) continue;
    const TraceSample& s = trace[k];
    const PlantState& x = s.state;
    row.fixed4(s.time_s);
    for (double value : {x[kX], x[kY], x[kZ], rad_to_deg(x[kTheta]),
                         rad_to_deg(wrap_angle(x[kPsi])), s.body_velocity.x, s.body_velocity.y,
                         s.body_velocity.z, rad_to_deg(x[kQ]), rad_to_deg(x[kR]), x[kUr], x[kVr],
                         x[kWr], rad_to_deg(wrap_angle(s.psi_reference_rad)), s.z_reference_m}) {
      row.general(value);
    }
    if (std::isfinite(s.theta_reference_rad)) {
      row.general(rad_to_deg(s.theta_reference_rad));
    } else {
      row.empty();
    }
    for (double value : {rad_to_deg(s.rudder_command_rad), rad_to_deg(x[kRudder]),
                         rad_to_deg(s.elevator_command_rad), rad_to_deg(x[kElevator]), s.thrust_N,
                         s.current_I.x, s.current_I.y, s.current_I.z}) {
      row.general(value);
    }
    row.general(s.current_speed_mps, false);
    out.push_back('\n');
  }
  return out;
}

namespace {
nlohmann::json tracking_json(const TrackingMetrics& m) {
  return {{"IAE", m.IAE}, {"AVE", m.AVE}, {"ITAE", m.ITAE}, {"ASSE", m.ASSE}};
}
nlohmann::json fin_json(const FinMetrics& m) {
  return {{"total_variation_degps", m.total_variation_degps},
          {"high_frequency_share", m.high_frequency_share},
          {"saturated_fraction", m.saturated_fraction}};
}
}  // namespace

std::string summary_to_json(const Scenario& s, const SimulationResult& result) {
  nlohmann::json j;
  j["scenario"] = s.name;
  j["scenario_file"] = s.file;
  j["vehicle"] = s.vehicle.name;
  j["vehicle_file"] = s.vehicle.source_file;
  j["seed"] = s.seed;
  j["current_model"] = to_string(s.current.model);
  j["heading_controller"] = s.heading_controller.type;
  j["depth_controller"] = s.depth_controller.type;
  j["timing"] = {{"plant_step_s", s.timing.plant_step_s},
                 {"control_period_s", s.timing.control_period_s},
                 {"duration_s", s.timing.duration_s}};
  j["metric_windows_s"] = {{"heading", {s.metrics.heading_start_s, s.metrics.heading_end_s}},
                           {"depth", {s.metrics.depth_start_s, s.metrics.depth_end_s}},
                           {"asse_tail_fraction", s.metrics.asse_tail_fraction}};
  j["metrics"] = {{"heading", tracking_json(result.metrics.heading_deg)},
                  {"depth", tracking_json(result.metrics.depth_m)},
                  {"fins",
                   {{"rudder", fin_json(result.metrics.rudder)},
                    {"elevator", fin_json(result.metrics.elevator)}}}};
  j["units"] = {{"heading", "deg, deg*s, deg*s^2"}, {"depth", "m, m*s, m*s^2"}};
  return j.dump(2) + "\n";
}

void write_run_outputs(const std::string& directory, const Scenario& scenario,
                       const SimulationResult& result) {
  const auto stride = static_cast<std::size_t>(
      std::lround(scenario.timing.log_period_s / scenario.timing.control_period_s));
  write_file_atomically(directory + "/trace.csv",
                        trace_to_csv(result.trace, std::max<std::size_t>(stride, 1)));
  write_file_atomically(directory + "/summary.json", summary_to_json(scenario, result));
}

}  // namespace auvsim

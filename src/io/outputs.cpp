#include "auvsim/io/outputs.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "auvsim/core/numeric.hpp"
#include "auvsim/io/decimal_text.hpp"
#include "auvsim/io/json.hpp"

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

/// Appends numbers to a row at fixed precisions (decimal_text.hpp: printf's text, exactly).
class RowWriter {
 public:
  explicit RowWriter(std::string& out) : out_(out) {}
  void general(double value, bool comma = true) {  // like printf("%.6g")
    put(write_general(buffer_, buffer_ + sizeof buffer_, value, 6), comma);
  }
  void fixed4(double value, bool comma = true) {  // like printf("%.4f")
    put(write_fixed(buffer_, buffer_ + sizeof buffer_, value, 4), comma);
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

const std::string& trace_csv_header() {
  static const std::string header =
      "time_s,x_m,y_m,z_m,theta_deg,psi_deg,u_mps,v_mps,w_mps,q_degps,r_degps,u_r_mps,v_r_mps,"
      "w_r_mps,psi_ref_deg,z_ref_m,theta_ref_deg,rudder_cmd_deg,rudder_deg,elevator_cmd_deg,"
      "elevator_deg,thrust_N,current_north_mps,current_east_mps,current_down_mps,"
      "current_speed_mps\n";
  return header;
}

void append_trace_csv_row(std::string& out, const LogRecord& s) {
  RowWriter row(out);
  const VehicleLog& x = s.vehicle;
  row.fixed4(s.time_s);
  for (double value :
       {x.x_m, x.y_m, x.z_m, rad_to_deg(x.theta_rad), rad_to_deg(wrap_angle(x.psi_rad)), x.u_mps,
        x.v_mps, x.w_mps, rad_to_deg(x.q_radps), rad_to_deg(x.r_radps), x.u_r_mps, x.v_r_mps,
        x.w_r_mps, rad_to_deg(wrap_angle(s.psi_reference_rad)), s.z_reference_m}) {
    row.general(value);
  }
  if (std::isfinite(s.theta_reference_rad)) {
    row.general(rad_to_deg(s.theta_reference_rad));
  } else {
    row.empty();
  }
  for (double value : {rad_to_deg(s.rudder_command_rad), rad_to_deg(x.rudder_rad),
                       rad_to_deg(s.elevator_command_rad), rad_to_deg(x.elevator_rad), s.thrust_N,
                       s.current_I.x, s.current_I.y, s.current_I.z}) {
    row.general(value);
  }
  row.general(s.current_speed_mps, false);
  out.push_back('\n');
}

std::string trace_to_csv(const std::vector<LogRecord>& trace, std::size_t stride) {
  std::string out = trace_csv_header();
  stride = std::max<std::size_t>(stride, 1);
  out.reserve(out.size() + (trace.size() / stride + 1) * 300);
  for (std::size_t k = 0; k < trace.size(); ++k) {
    if (k % stride != 0 && k + 1 != trace.size()) continue;
    append_trace_csv_row(out, trace[k]);
  }
  return out;
}

std::string summary_to_json(const Scenario& s, const RunMetrics& metrics) {
  nlohmann::json j;
  j["scenario"] = s.name;
  j["scenario_file"] = s.file;
  j["vehicle"] = s.vehicle.name;
  j["vehicle_file"] = s.vehicle.source_file;
  j["seed"] = s.seed;
  j["current_model"] = to_string(s.current.model);
  j["heading_controller"] = to_string(s.heading.type);
  j["depth_controller"] = to_string(s.depth.type);
  j["heading_gains"] = gains_json(s.heading.type, s.heading.gains);
  j["depth_gains"] = gains_json(s.depth.type, s.depth.gains);
  j["timing"] = {{"plant_step_s", s.timing.plant_step_s},
                 {"control_period_s", s.timing.control_period_s},
                 {"duration_s", s.timing.duration_s}};
  j["metric_windows_s"] = {{"heading", {s.metrics.heading_start_s, s.metrics.heading_end_s}},
                           {"depth", {s.metrics.depth_start_s, s.metrics.depth_end_s}},
                           {"asse_tail_fraction", s.metrics.asse_tail_fraction}};
  j["metrics"] = to_json(metrics);
  j["units"] = {{"heading", "deg, deg*s, deg*s^2"}, {"depth", "m, m*s, m*s^2"}};
  return j.dump(2) + "\n";
}

void write_run_outputs(const std::string& directory, const Scenario& scenario,
                       const SimulationResult& result) {
  write_file_atomically(directory + "/trace.csv", trace_to_csv(result.trace));
  write_file_atomically(directory + "/summary.json", summary_to_json(scenario, result.metrics));
}

CsvTraceSink::CsvTraceSink(std::string path, std::size_t stride)
    : path_(std::move(path)),
      partial_path_(path_ + ".partial"),
      stride_(std::max<std::size_t>(stride, 1)) {
  namespace fs = std::filesystem;
  const fs::path target(path_);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  out_.open(partial_path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot open " + partial_path_ + " for writing");
  buffer_ = trace_csv_header();
}

CsvTraceSink::~CsvTraceSink() {
  if (finished_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(partial_path_, ec);
}

void CsvTraceSink::flush_buffer() {
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
  if (!out_) throw std::runtime_error("failed writing " + partial_path_);
}

void CsvTraceSink::on_tick(const LogRecord& record) {
  if (record.tick % stride_ == 0) {
    append_trace_csv_row(buffer_, record);
    last_pending_ = false;
  } else {
    last_ = record;
    last_pending_ = true;
  }
  if (buffer_.size() > (1u << 16)) flush_buffer();
}

void CsvTraceSink::on_finish() {
  if (last_pending_) append_trace_csv_row(buffer_, last_);
  flush_buffer();
  out_.close();
  std::error_code ec;
  std::filesystem::rename(partial_path_, path_, ec);
  if (ec) throw std::runtime_error("cannot rename " + partial_path_ + " to " + path_);
  finished_ = true;
}

}  // namespace auvsim

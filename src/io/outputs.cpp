#include "auvsim/io/outputs.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <shared_mutex>
#include <stdexcept>
#include <string_view>

#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/io/decimal_text.hpp"
#include "auvsim/io/json.hpp"

namespace auvsim {

namespace fs = std::filesystem;

namespace {

/// What the writers of this process share, so that stop_output_writes can find a moment when
/// no file is half written: each write of a group holds `writing` shared while its temporary
/// files exist; stop_output_writes takes it exclusively and keeps the `stopped` mark.
struct OutputState {
  std::shared_mutex writing;
  bool stopped = false;  ///< guarded by `writing`
  std::mutex sinks_mutex;
  std::set<std::string> sink_files;  ///< the .partial files of open CsvTraceSinks
};

OutputState& output_state() {
  // Never destroyed: a signal-handling thread may stop the writes while the program exits.
  static OutputState* const state = new OutputState;
  return *state;
}

std::error_code last_error() { return {errno != 0 ? errno : EIO, std::system_category()}; }

OutputError output_error(const std::string& doing, const std::string& path,
                         std::error_code reason) {
  return OutputError(path, reason, doing + " " + path + ": " + reason.message());
}

OutputError stopped_error(const std::string& path) {
  return OutputError(
      path, std::make_error_code(std::errc::operation_canceled),
      "not writing " + path + ": output writes were stopped (the program is ending)");
}

/// Every byte of [data, data + size) to `fd`; false with errno set on failure.
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t written = ::write(fd, data, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += written;
    size -= static_cast<std::size_t>(written);
  }
  return true;
}

/// Creates the folder a file goes into; throws OutputError naming it.
void create_parent(const fs::path& target) {
  if (!target.has_parent_path()) return;
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) throw output_error("cannot create folder", target.parent_path().string(), ec);
}

/// `path` holding `content`, created or truncated; on failure removes it and throws
/// OutputError (`shown` is the name the message gives: the destination, not the temporary).
void write_whole_file(const std::string& path, const std::string& content,
                      const std::string& shown) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    const std::error_code reason = last_error();
    throw output_error("cannot create", shown, reason);
  }
  const bool written = write_all(fd, content.data(), content.size());
  std::error_code reason = written ? std::error_code() : last_error();
  // A full disk or a quota may only show when the data leave the cache.
  if (::close(fd) != 0 && !reason) reason = last_error();
  if (reason) {
    ::unlink(path.c_str());
    throw output_error("cannot write", shown, reason);
  }
}

std::string names_of(const std::vector<OutputFile>& files) {
  std::string out;
  for (const OutputFile& file : files) out.append(out.empty() ? "" : ", ").append(file.path);
  return out;
}

}  // namespace

void write_files_together(const std::vector<OutputFile>& files) {
  if (files.empty()) return;
  std::shared_lock lock(output_state().writing);
  if (output_state().stopped) throw stopped_error(files.front().path);
  std::vector<std::string> temporaries;  // created so far, in the order of `files`
  std::size_t renamed = 0;               // the first `renamed` files are in place
  const auto undo = [&] {
    std::error_code ignored;
    for (std::size_t k = 0; k < renamed; ++k) fs::remove(files[k].path, ignored);
    for (std::size_t k = renamed; k < temporaries.size(); ++k) fs::remove(temporaries[k], ignored);
  };
  const auto fail = [&](const OutputError& error) -> OutputError {
    undo();
    if (files.size() == 1) return error;
    return OutputError(error.path(), error.reason(),
                       std::string(error.what()) + "; none of " + names_of(files) + " was written");
  };
  for (const OutputFile& file : files) {
    if (file.path.empty()) {
      throw fail(OutputError("", std::make_error_code(std::errc::invalid_argument),
                             "cannot write a file with an empty name"));
    }
    std::error_code ec;
    // A folder in the way would make the rename fail after the others were in place.
    if (fs::is_directory(file.path, ec)) {
      throw fail(output_error("cannot replace", file.path,
                              std::make_error_code(std::errc::is_a_directory)));
    }
    try {
      create_parent(file.path);
      const std::string temporary = file.path + ".partial";
      write_whole_file(temporary, file.content, file.path);
      temporaries.push_back(temporary);
    } catch (const OutputError& error) {
      throw fail(error);
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (::rename(temporaries[i].c_str(), files[i].path.c_str()) != 0) {
      const std::error_code reason = last_error();
      throw fail(output_error("cannot rename " + temporaries[i] + " to", files[i].path, reason));
    }
    ++renamed;
  }
}

void write_file_atomically(const std::string& path, const std::string& content) {
  write_files_together({{path, content}});
}

namespace {
/// Whether `path` is a file that starts as an SQLite database does ("SQLite format 3\0").
bool is_sqlite_database(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char header[16] = {};
  return in.read(header, sizeof header) &&
         std::string_view(header, sizeof header) == std::string_view("SQLite format 3\0", 16);
}
}  // namespace

std::string output_folder_problem(const std::string& directory,
                                  const std::vector<std::string>& names) {
  if (directory.empty()) return "the folder name is empty; give a folder ('.' for the current one)";
  // Built by append: GCC 12 warns falsely (-Wrestrict) on `"'" + path.string() + "'"`.
  const auto quoted = [](const fs::path& path) {
    return std::string("'").append(path.string()).append("'");
  };
  const auto writable = [&](const fs::path& folder, const std::string& what) -> std::string {
    if (::access(folder.c_str(), W_OK | X_OK) == 0) return "";
    const std::error_code reason = last_error();
    return "cannot " + what + " in " + quoted(folder) + ": " + reason.message();
  };
  std::error_code ec;
  const fs::path dir(directory);
  const fs::file_status status = fs::status(dir, ec);
  if (ec && status.type() != fs::file_type::not_found) {
    return "cannot use " + quoted(dir) + ": " + ec.message();
  }
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) return quoted(dir) + " exists and is not a folder";
    for (const std::string& name : names) {
      if (fs::is_directory(dir / name, ec)) {
        return quoted(dir / name) + " is a folder, where a file of that name is to be written";
      }
      if (is_sqlite_database(dir / name)) {
        return quoted(dir / name) +
               " is an SQLite database (a campaign store?), which no output replaces; name "
               "another file";
      }
    }
    return writable(dir, "write");
  }
  // The folder will be made: the nearest existing path above it must be a writable folder.
  for (fs::path above = dir.parent_path();; above = above.parent_path()) {
    const fs::path probe = above.empty() ? fs::path(".") : above;
    const fs::file_status above_status = fs::status(probe, ec);
    if (fs::exists(above_status)) {
      if (!fs::is_directory(above_status)) {
        return quoted(probe) + " is a file, so the folder " + quoted(dir) + " cannot be made";
      }
      return writable(probe, "create " + quoted(dir));
    }
    if (ec && above_status.type() != fs::file_type::not_found) {
      return "cannot use " + quoted(probe) + ": " + ec.message();
    }
    if (above.empty() || above == above.root_path()) return "";
  }
}

std::string output_file_problem(const std::string& path) {
  if (path.empty()) return "the file name is empty";
  const fs::path file(path);
  std::error_code ec;
  if (fs::is_directory(file, ec)) return "'" + path + "' is a folder, expected a file name";
  const fs::path folder = file.parent_path();
  return output_folder_problem(folder.empty() ? "." : folder.string(), {file.filename().string()});
}

void stop_output_writes() {
  OutputState& state = output_state();
  std::unique_lock lock(state.writing);  // waits for every group in flight
  state.stopped = true;
  const std::lock_guard sinks(state.sinks_mutex);
  std::error_code ignored;
  for (const std::string& path : state.sink_files) fs::remove(path, ignored);
  state.sink_files.clear();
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

std::string trace_csv_header(std::span<const GuidanceLogField> guidance_fields, bool roll) {
  static const std::string header =
      "time_s,x_m,y_m,z_m,theta_deg,psi_deg,u_mps,v_mps,w_mps,q_degps,r_degps,u_r_mps,v_r_mps,"
      "w_r_mps,psi_ref_deg,z_ref_m,theta_ref_deg,rudder_cmd_deg,rudder_deg,elevator_cmd_deg,"
      "elevator_deg,thrust_N,current_north_mps,current_east_mps,current_down_mps,"
      "current_speed_mps";
  std::string out = header;
  if (roll) out += ",phi_deg,p_degps";
  for (const GuidanceLogField& field : guidance_fields) {
    const std::string column = "," + field.name + ",";
    if (("," + header + ",phi_deg,p_degps,").find(column) != std::string::npos) {
      throw InvalidParameterError({field.name,
                                   "a guidance log field may not take the name of a "
                                   "trace column of the loop's own"});
    }
    out += "," + field.name;
  }
  out.push_back('\n');
  return out;
}

void append_trace_csv_row(std::string& out, const LogRecord& s, bool roll) {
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
  if (roll) {
    for (double value : {rad_to_deg(x.phi_rad), rad_to_deg(x.p_radps)}) {
      out.push_back(',');
      row.general(value, false);
    }
  }
  for (double value : s.guidance_log.view()) {
    out.push_back(',');
    row.general(value, false);
  }
  out.push_back('\n');
}

std::string trace_to_csv(const std::vector<LogRecord>& trace, std::size_t stride,
                         std::span<const GuidanceLogField> guidance_fields, bool roll) {
  std::string out = trace_csv_header(guidance_fields, roll);
  stride = std::max<std::size_t>(stride, 1);
  out.reserve(out.size() + (trace.size() / stride + 1) * 300);
  for (std::size_t k = 0; k < trace.size(); ++k) {
    if (k % stride != 0 && k + 1 != trace.size()) continue;
    append_trace_csv_row(out, trace[k], roll);
  }
  return out;
}

std::string summary_to_json(const Scenario& s, const RunMetrics& metrics,
                            const std::vector<std::string>& changes, const PathMetrics* path) {
  nlohmann::json j;
  j["scenario"] = s.name;
  j["scenario_file"] = s.file;
  if (!changes.empty()) j["changes"] = changes;
  j["vehicle"] = s.vehicle.name;
  j["vehicle_file"] = s.vehicle.source_file;
  j["fin_limit_deg"] = rad_to_deg(s.vehicle.servo.max_angle_rad);
  j["seed"] = s.seed;
  j["current_model"] = to_string(s.current.model);
  j["heading_controller"] = to_string(s.heading.type);
  j["depth_controller"] = to_string(s.depth.type);
  j["heading_gains"] = gains_json(s.heading.type, s.heading.gains);
  j["depth_gains"] = gains_json(s.depth.type, s.depth.gains);
  j["guidance"] = {{"law", s.guidance.law},
                   {"parameters", parameters_json(s.guidance.law_parameters.kind(s.guidance.law),
                                                  s.guidance.law_parameters.at(s.guidance.law))}};
  if (!s.guidance.path.empty()) j["guidance"]["path"] = to_json(s.guidance.path);
  j["timing"] = {{"plant_step_s", s.timing.plant_step_s},
                 {"control_period_s", s.timing.control_period_s},
                 {"duration_s", s.timing.duration_s}};
  j["metric_windows_s"] = {{"heading", {s.metrics.heading_start_s, s.metrics.heading_end_s}},
                           {"depth", {s.metrics.depth_start_s, s.metrics.depth_end_s}},
                           {"asse_tail_fraction", s.metrics.asse_tail_fraction}};
  j["metrics"] = to_json(metrics);
  if (path != nullptr) j["metrics"]["path"] = to_json(*path);
  j["units"] = {{"heading", "deg, deg*s, deg*s^2"}, {"depth", "m, m*s, m*s^2"}};
  return j.dump(2) + "\n";
}

void write_run_outputs(const std::string& directory, const Scenario& scenario,
                       const SimulationResult& result, const std::vector<std::string>& changes) {
  if (directory.empty()) {
    throw std::invalid_argument(
        "write_run_outputs: the folder name is empty ('.' is the current folder)");
  }
  const fs::path dir(directory);
  write_files_together(
      {{(dir / "trace.csv").string(),
        trace_to_csv(result.trace, 1, result.guidance_fields, scenario.six_dof_plant.has_value())},
       {(dir / "summary.json").string(), summary_to_json(scenario, result.metrics, changes,
                                                         result.path ? &*result.path : nullptr)}});
}

CsvTraceSink::CsvTraceSink(std::string path, std::size_t stride)
    : path_(std::move(path)),
      partial_path_(path_ + ".partial"),
      stride_(std::max<std::size_t>(stride, 1)) {
  OutputState& state = output_state();
  std::shared_lock lock(state.writing);
  if (state.stopped) throw stopped_error(path_);
  create_parent(path_);
  const std::lock_guard sinks(state.sinks_mutex);
  fd_ = ::open(partial_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    const std::error_code reason = last_error();
    throw output_error("cannot create", partial_path_, reason);
  }
  state.sink_files.insert(partial_path_);
}

void CsvTraceSink::on_start(const RunStart& run) {
  if (header_written_) return;  // every row is written after the header: the buffer is empty
  buffer_ = trace_csv_header(run.guidance_fields, run.roll);
  roll_ = run.roll;
  header_written_ = true;
}

CsvTraceSink::~CsvTraceSink() {
  if (fd_ >= 0) ::close(fd_);
  if (finished_) return;
  OutputState& state = output_state();
  const std::lock_guard sinks(state.sinks_mutex);
  std::error_code ec;
  fs::remove(partial_path_, ec);
  state.sink_files.erase(partial_path_);
}

void CsvTraceSink::flush_buffer() {
  if (!write_all(fd_, buffer_.data(), buffer_.size())) {
    const std::error_code reason = last_error();
    throw output_error("cannot write", partial_path_, reason);
  }
  buffer_.clear();
}

void CsvTraceSink::on_tick(const LogRecord& record) {
  if (!header_written_) on_start({});
  if (record.tick % stride_ == 0) {
    append_trace_csv_row(buffer_, record, roll_);
    last_pending_ = false;
  } else {
    last_ = record;
    last_pending_ = true;
  }
  if (buffer_.size() > (1u << 16)) flush_buffer();
}

void CsvTraceSink::on_finish() {
  if (!header_written_) on_start({});
  if (last_pending_) append_trace_csv_row(buffer_, last_, roll_);
  flush_buffer();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const std::error_code reason = last_error();
    throw output_error("cannot write", partial_path_, reason);
  }
  OutputState& state = output_state();
  std::shared_lock lock(state.writing);
  if (state.stopped) throw stopped_error(path_);
  const std::lock_guard sinks(state.sinks_mutex);
  if (::rename(partial_path_.c_str(), path_.c_str()) != 0) {
    const std::error_code reason = last_error();
    throw output_error("cannot rename " + partial_path_ + " to", path_, reason);
  }
  state.sink_files.erase(partial_path_);
  finished_ = true;
}

}  // namespace auvsim

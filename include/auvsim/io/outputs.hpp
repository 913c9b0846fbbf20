// Writers for traces (CSV) and summaries (JSON, with nlohmann-json). Files are written to a
// temporary name in the same folder and renamed into place, so a failed or interrupted run
// never leaves a truncated file behind. Formats: docs/output-format.md.
#pragma once

#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

#include "auvsim/sim/record.hpp"
#include "auvsim/sim/scenario.hpp"
#include "auvsim/sim/simulate.hpp"

namespace auvsim {

/// Writes `content` to `path` atomically (temporary file + rename). Creates parent folders.
/// Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

/// The CSV header row (names with units).
const std::string& trace_csv_header();
/// Appends one record as a CSV row (with its newline).
void append_trace_csv_row(std::string& out, const LogRecord& record);

/// The trace as CSV text: the header, then every `stride`-th record plus the last.
std::string trace_to_csv(const std::vector<LogRecord>& trace, std::size_t stride = 1);

/// A JSON object (as text) with the scenario's identity, timing, gains and the run's metrics.
std::string summary_to_json(const Scenario& scenario, const RunMetrics& metrics);

/// Writes DIR/trace.csv (the trace as recorded) and DIR/summary.json.
void write_run_outputs(const std::string& directory, const Scenario& scenario,
                       const SimulationResult& result);

/// A sink that streams the trace to a CSV file as the run goes (every `stride`-th tick and
/// the last), for runs too long to keep in memory. It writes PATH.partial and renames it to
/// PATH in on_finish; if the run stops first, the destructor removes the partial file.
class CsvTraceSink final : public TickSink {
 public:
  CsvTraceSink(std::string path, std::size_t stride = 1);
  ~CsvTraceSink() override;
  CsvTraceSink(const CsvTraceSink&) = delete;
  CsvTraceSink& operator=(const CsvTraceSink&) = delete;
  void on_tick(const LogRecord& record) override;
  void on_finish() override;

 private:
  void flush_buffer();
  std::string path_;
  std::string partial_path_;
  std::size_t stride_;
  std::ofstream out_;
  std::string buffer_;
  LogRecord last_{};
  bool last_pending_ = false;
  bool finished_ = false;
};

}  // namespace auvsim

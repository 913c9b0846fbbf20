// Writers for traces (CSV) and summaries (JSON, with nlohmann-json). Files are written to a
// temporary name in the same folder and renamed into place, so a failed or interrupted run
// never leaves a truncated file behind; files that belong together (a run's trace and
// summary) appear together or not at all. Formats: docs/output-format.md.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "auvsim/sim/record.hpp"
#include "auvsim/sim/scenario.hpp"
#include "auvsim/sim/simulate.hpp"

namespace auvsim {

/// One output file: where it goes and what it holds.
struct OutputFile {
  std::string path;
  std::string content;
};

/// Writes every file of `files` or none of them. Each is written to PATH.partial (parent
/// folders are created); only when all are written are they renamed into place. On any
/// failure the temporary files are removed, and so are the files of the group already
/// renamed, so a failed group leaves none of its new files (an older file of the same name is
/// replaced only when the whole group succeeds). Throws OutputError naming the file and the
/// system's reason ("No space left on device").
void write_files_together(const std::vector<OutputFile>& files);

/// Writes `content` to `path` atomically (temporary file + rename); write_files_together of one.
void write_file_atomically(const std::string& path, const std::string& content);

/// Why `directory` cannot receive the files `names` (e.g. "trace.csv"), or "" when it can,
/// as far as can be told before writing: the name is empty, it or a folder above it is a
/// file, a folder it needs cannot be made there (no write permission), or one of the names
/// is a folder in it. Creates nothing: for checking a destination before a long run.
std::string output_folder_problem(const std::string& directory,
                                  const std::vector<std::string>& names = {});
/// The same for one file `path` (its folder, and the file is not a folder).
std::string output_file_problem(const std::string& path);

/// For a program that ends on a signal, called from the thread that handles it before the
/// program exits: waits until the files being written are renamed into place or removed,
/// removes the temporary files of every CsvTraceSink still open, and makes every later
/// write throw OutputError. When it returns no `.partial` file of this process remains and no
/// group of files is half written.
void stop_output_writes();

/// The CSV header row (names with units), then `phi_deg,p_degps` for a plant that rolls
/// (`roll`: a 6-DOF one), then the guidance law's own columns, where it has any (their names
/// carry their units: "cross_track_m").
std::string trace_csv_header(std::span<const GuidanceLogField> guidance_fields = {},
                             bool roll = false);
/// Appends one record as a CSV row (with its newline), its roll columns where `roll`, its
/// guidance log values last.
void append_trace_csv_row(std::string& out, const LogRecord& record, bool roll = false);

/// The trace as CSV text: the header, then every `stride`-th record plus the last.
std::string trace_to_csv(const std::vector<LogRecord>& trace, std::size_t stride = 1,
                         std::span<const GuidanceLogField> guidance_fields = {}, bool roll = false);

/// A JSON object (as text) with the scenario's identity, timing, gains and the run's metrics;
/// `changes` (e.g. `auvsim run --set` arguments), where given, as "changes"; `path`, where
/// given, as metrics.path (and the scenario's path under guidance.path).
std::string summary_to_json(const Scenario& scenario, const RunMetrics& metrics,
                            const std::vector<std::string>& changes = {},
                            const PathMetrics* path = nullptr);

/// Writes DIR/trace.csv (the trace as recorded) and DIR/summary.json, together or not at
/// all (write_files_together). `directory` must not be empty ("." is the current folder).
void write_run_outputs(const std::string& directory, const Scenario& scenario,
                       const SimulationResult& result,
                       const std::vector<std::string>& changes = {});

/// A sink that streams the trace to a CSV file as the run goes (every `stride`-th tick and
/// the last), for runs too long to keep in memory; the header, with the guidance law's
/// columns, is written at on_start (or, fed without it, at the first tick without them). It
/// writes PATH.partial and renames it to PATH in on_finish; if the run stops first, the
/// destructor removes the partial file, and stop_output_writes removes it at once. Throws
/// OutputError when a write fails.
class CsvTraceSink final : public TickSink {
 public:
  CsvTraceSink(std::string path, std::size_t stride = 1);
  ~CsvTraceSink() override;
  CsvTraceSink(const CsvTraceSink&) = delete;
  CsvTraceSink& operator=(const CsvTraceSink&) = delete;
  void on_start(const RunStart& run) override;
  void on_tick(const LogRecord& record) override;
  void on_finish() override;

 private:
  void flush_buffer();
  bool header_written_ = false;
  bool roll_ = false;  ///< the run's plant rolls: roll columns (RunStart::roll)
  std::string path_;
  std::string partial_path_;
  std::size_t stride_;
  int fd_ = -1;
  std::string buffer_;
  LogRecord last_{};
  bool last_pending_ = false;
  bool finished_ = false;
};

}  // namespace auvsim

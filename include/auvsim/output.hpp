// Writers for traces (CSV) and summaries (JSON). Every file is written to a temporary name in
// the same folder and renamed into place, so a failed or interrupted run never leaves a
// truncated file behind. Formats: docs/output-format.md.
#pragma once

#include <string>
#include <vector>

#include "auvsim/simulation.hpp"

namespace auvsim {

/// Writes `content` to `path` atomically (temporary file + rename). Creates parent folders.
/// Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

/// The trace as CSV text (header row with units), every `stride`-th sample plus the last.
std::string trace_to_csv(const std::vector<TraceSample>& trace, std::size_t stride = 1);

/// A JSON object (as text) with the scenario's identity, timing and the run's metrics.
std::string summary_to_json(const Scenario& scenario, const SimulationResult& result);

/// Writes DIR/trace.csv and DIR/summary.json.
void write_run_outputs(const std::string& directory, const Scenario& scenario,
                       const SimulationResult& result);

}  // namespace auvsim

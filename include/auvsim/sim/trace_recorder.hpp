// A sink that keeps the records of a run in memory at the log period: every `stride`-th tick
// and the last one. Memory is bounded by what is logged, not by the duration of the run.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "auvsim/sim/record.hpp"

namespace auvsim {

class TraceRecorder final : public TickSink {
 public:
  /// stride ≥ 1 ticks between kept records; `expected_ticks` reserves memory up front so the
  /// run does not allocate (0: grow as needed).
  explicit TraceRecorder(std::size_t stride = 1, std::size_t expected_ticks = 0);
  void on_tick(const LogRecord& record) override;
  void on_finish() override;

  const std::vector<LogRecord>& records() const { return records_; }
  std::vector<LogRecord> take() { return std::move(records_); }

 private:
  std::size_t stride_;
  std::vector<LogRecord> records_;
  std::optional<LogRecord> last_;  ///< the latest record, kept if it was not already
};

}  // namespace auvsim

// The tuning store (internal to the tuning driver, tuning.cpp): one SQLite file (WAL journal)
// holding the tuning (its file's, base scenario's and vehicle's texts), every evaluation (the
// point asked for, J, every statistic; bit for bit) and every run of it (status and metrics).
// Each evaluation is committed with its runs in one transaction, so a process killed at any
// moment leaves every finished evaluation and no part of another. One process writes a store
// at a time (the campaign store's writer lock); a store of another tuning is refused, naming
// the first line that changed, unless started anew.
#pragma once

#include <string>
#include <vector>

#include "auvsim/campaign/tuning.hpp"

struct sqlite3;

namespace auvsim::campaign::detail {

class TuningStore {
 public:
  TuningStore(const std::string& path, const TuningSpec& spec, bool start_new,
              const std::string& version);
  ~TuningStore();
  TuningStore(const TuningStore&) = delete;
  TuningStore& operator=(const TuningStore&) = delete;

  const std::string& path() const { return path_; }
  /// Every stored evaluation in order, without runs.
  std::vector<TuningEvaluation> evaluations() const;
  /// Commits one evaluation and its runs.
  void append(const TuningEvaluation& evaluation);
  /// Records the end: the time and NLopt's reasons to stop.
  void finish(const std::string& stop_reason, const std::string& polish_stop_reason);

 private:
  void execute(const std::string& sql) const;
  void put(const std::string& key, const std::string& value);
  void close();
  sqlite3* db_ = nullptr;
  int lock_fd_ = -1;
  std::string path_;
  const TuningSpec* spec_;
};

}  // namespace auvsim::campaign::detail

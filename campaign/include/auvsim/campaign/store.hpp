// The campaign store: one SQLite file (WAL journal) holding the campaign, its samples (every
// drawn parameter as a column) and its runs (sample × arm: status, the kept metrics, wall time,
// the error of a diverged run). Results are committed in batches, each one transaction, so a
// process killed at any moment leaves every committed run and no partial one; opening the store
// again with the same campaign resumes with the runs it lacks (missing_runs). A store made by
// another campaign (another fingerprint: the content of the campaign, base scenario and
// vehicle files, not their paths) is refused unless it is started anew. One process writes a
// store at a time (a kernel lock on the file, which a killed process releases); readers need
// no write access. A damaged store (PRAGMA quick_check) is refused by writers and readers.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "auvsim/campaign/campaign.hpp"

struct sqlite3;

namespace auvsim::campaign {

/// A store that cannot be opened, is not an auvsim campaign store, belongs to another
/// campaign, or failed to write (the message says which, with SQLite's words).
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A hash of text (FNV-1a, 64 bit) as 16 hex digits: identifies a campaign's fingerprint.
std::string text_hash(std::string_view text);

/// One stored run, as read back.
struct StoredRun {
  std::uint64_t sample = 0;
  std::string arm;
  std::string status;
  std::vector<double> metrics;  ///< in the order of the store's metric columns
  std::string error_variable;
  double error_time_s = 0;
};

class CampaignStore final : public CampaignSink {
 public:
  /// Opens `path` for `spec`, creating it (and its folder) if absent. An existing store must
  /// hold the same campaign (fingerprint); with `start_new` an existing store is emptied
  /// first. Throws StoreError for an empty path, a store that cannot be written, one another
  /// process is writing (named), a damaged one, or one of another campaign.
  CampaignStore(const std::string& path, const CampaignSpec& spec, bool start_new,
                std::string version);
  ~CampaignStore() override;
  CampaignStore(const CampaignStore&) = delete;
  CampaignStore& operator=(const CampaignStore&) = delete;

  /// The runs of the spec not stored yet, sample-major.
  std::vector<RunKey> missing_runs() const;
  /// Buffers a result; commits when `batch_size` results are waiting.
  void on_result(const SampleDraw& draw, const RunRecord& record) override;
  /// Commits the buffered results in one transaction.
  void commit();
  /// Commits and records the end time if every run is stored.
  void finish();
  std::size_t batch_size = 64;

  /// The campaign file a store was made from (absolute path) and its fingerprint hash.
  static std::pair<std::string, std::string> campaign_identity(const std::string& path);
  /// Every stored run, ordered by sample and arm (for tests, exports and reports).
  static std::vector<StoredRun> read_runs(const std::string& path,
                                          std::vector<std::string>* metric_columns = nullptr);

 private:
  void execute(const std::string& sql) const;
  /// Records this process as the writer (campaign row 'writer', removed on close).
  void mark_writer();
  void close();
  sqlite3* db_ = nullptr;
  int lock_fd_ = -1;  ///< holds the writer's lock (store.cpp, kWriterLockByte)
  std::string path_;
  const CampaignSpec* spec_;
  struct Pending {
    SampleDraw draw;
    RunRecord record;
  };
  std::vector<Pending> pending_;
};

}  // namespace auvsim::campaign

#include "auvsim/campaign/store.hpp"

#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <set>
#include <system_error>
#include <utility>

#include "sqlite_support.hpp"

namespace auvsim::campaign {

namespace {

using detail::column_real;
using detail::column_text;
using detail::quoted;
using detail::Statement;
using detail::utc_now;
using detail::writer_text;

/// A campaign store: PRAGMA application_id "AUVC", its writer named in the campaign table.
constexpr detail::StoreKind kCampaignStore{
    "campaign",
    0x41555643,
    "running a campaign needs write access to the store and its folder; campaign report and "
    "export only read it",
    "SELECT value FROM campaign WHERE key = 'writer'",
    "one campaign run writes a store at a time",
    "DELETE FROM campaign WHERE key = 'writer'"};

/// How the fingerprint is made: 2 hashes the content of the campaign, base scenario and
/// vehicle files under fixed labels (campaign_file.cpp); stores without the row hashed the
/// paths as typed too.
constexpr const char* kFingerprintVersion = "2";

std::vector<std::string> sample_columns(const CampaignSpec& spec) {
  std::vector<std::string> out;
  for (const Variation& v : spec.variations) out.push_back(v.parameter);
  return out;
}

}  // namespace

std::string text_hash(std::string_view text) {
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(detail::fnv1a64(text)));
  return out;
}

void CampaignStore::execute(const std::string& sql) const { detail::execute(db_, sql, path_); }

CampaignStore::CampaignStore(const std::string& path, const CampaignSpec& spec, bool start_new,
                             std::string version)
    : path_(path), spec_(&spec) {
  detail::WriterConnection connection = detail::open_store_for_writing(path, kCampaignStore);
  db_ = connection.db;
  lock_fd_ = connection.lock_fd;
  const int tables = connection.has_tables ? 1 : 0;
  try {
    const std::string hash = text_hash(spec.fingerprint_text);
    const bool empty_first = tables > 0 && start_new;
    if (tables > 0 && !start_new) {
      std::string stored, stored_version;
      {
        Statement read(db_, "SELECT key, value FROM campaign", path);
        while (sqlite3_step(read.get()) == SQLITE_ROW) {
          const std::string key = column_text(read.get(), 0);
          if (key == "fingerprint_hash") stored = column_text(read.get(), 1);
          if (key == "fingerprint_version") stored_version = column_text(read.get(), 1);
        }
      }
      if (stored_version != kFingerprintVersion) {
        throw StoreError(path +
                         ": was made by an earlier auvsim, whose fingerprint also held the "
                         "files' paths as typed, so this campaign cannot be matched to it. "
                         "Rerun with --new to start the store anew, or name another store");
      }
      if (stored != hash) {
        throw StoreError(path + ": holds another campaign (fingerprint " + stored + ", this one " +
                         hash +
                         "): the campaign file, its base scenario or vehicle changed. Rerun "
                         "with --new to start the store anew, or name another store");
      }
      mark_writer();
      return;
    }
    execute("PRAGMA application_id = " + std::to_string(kCampaignStore.application_id));
    // Emptied and made anew in one transaction: a kill in between leaves the old store.
    execute("BEGIN IMMEDIATE");
    if (empty_first) {
      execute(
          "DROP TABLE IF EXISTS runs; DROP TABLE IF EXISTS samples; "
          "DROP TABLE IF EXISTS campaign;");
    }
    execute("CREATE TABLE campaign (key TEXT PRIMARY KEY, value TEXT)");
    std::string samples = "CREATE TABLE samples (sample INTEGER PRIMARY KEY";
    for (const std::string& c : sample_columns(spec)) samples += ", " + quoted(c) + " REAL";
    execute(samples + ")");
    std::string runs =
        "CREATE TABLE runs (sample INTEGER NOT NULL, arm TEXT NOT NULL, "
        "status TEXT NOT NULL";
    for (const std::string& m : spec.metrics) runs += ", " + quoted(m) + " REAL";
    execute(runs +
            ", wall_s REAL, error_time_s REAL, error_variable TEXT, message TEXT, "
            "PRIMARY KEY (sample, arm))");
    Statement put(db_, "INSERT INTO campaign (key, value) VALUES (?1, ?2)", path);
    std::string arms;
    for (const Arm& a : spec.arms) arms += (arms.empty() ? "" : ",") + a.name;
    std::string metrics;
    for (const std::string& m : spec.metrics) metrics += (metrics.empty() ? "" : ",") + m;
    const std::vector<std::pair<std::string, std::string>> rows{
        {"name", spec.name},
        {"file", spec.file.empty() ? "" : std::filesystem::absolute(spec.file).string()},
        {"fingerprint_hash", hash},
        {"fingerprint_version", kFingerprintVersion},
        {"fingerprint_text", spec.fingerprint_text},
        {"auvsim_version", std::move(version)},
        {"started_utc", utc_now()},
        {"samples", std::to_string(spec.samples)},
        {"seed", std::to_string(spec.seed)},
        {"arms", arms},
        {"metrics", metrics}};
    for (const auto& [key, value] : rows) {
      put.bind(1, key);
      put.bind(2, value);
      if (put.run() != SQLITE_DONE) throw StoreError(path + ": " + sqlite3_errmsg(db_));
    }
    execute("COMMIT");
    mark_writer();
  } catch (...) {
    close();
    throw;
  }
}

void CampaignStore::mark_writer() {
  Statement put(db_, "INSERT OR REPLACE INTO campaign (key, value) VALUES ('writer', ?1)", path_);
  put.bind(1, writer_text());
  if (put.run() != SQLITE_DONE) throw StoreError(path_ + ": " + sqlite3_errmsg(db_));
}

void CampaignStore::close() {
  detail::WriterConnection connection{db_, lock_fd_, false};
  detail::close_store_for_writing(connection, kCampaignStore);
  db_ = nullptr;
  lock_fd_ = -1;
}

CampaignStore::~CampaignStore() { close(); }

std::vector<RunKey> CampaignStore::missing_runs() const {
  std::set<std::pair<std::uint64_t, std::string>> done;
  Statement read(db_, "SELECT sample, arm FROM runs", path_);
  while (sqlite3_step(read.get()) == SQLITE_ROW) {
    done.insert({static_cast<std::uint64_t>(sqlite3_column_int64(read.get(), 0)),
                 column_text(read.get(), 1)});
  }
  std::vector<RunKey> out;
  for (const RunKey& key : all_runs(*spec_)) {
    if (!done.contains({key.sample, spec_->arms[key.arm].name})) out.push_back(key);
  }
  return out;
}

void CampaignStore::on_result(const SampleDraw& draw, const RunRecord& record) {
  pending_.push_back({draw, record});
  if (pending_.size() >= batch_size) commit();
}

void CampaignStore::commit() {
  if (pending_.empty()) return;
  const CampaignSpec& spec = *spec_;
  const std::vector<std::string> columns = sample_columns(spec);
  std::string insert_sample = "INSERT OR IGNORE INTO samples (sample";
  std::string values = "?1";
  for (std::size_t i = 0; i < columns.size(); ++i) {
    insert_sample += ", " + quoted(columns[i]);
    values += ", ?" + std::to_string(i + 2);
  }
  insert_sample += ") VALUES (" + values + ")";
  std::string insert_run = "INSERT INTO runs (sample, arm, status";
  values = "?1, ?2, ?3";
  int index = 4;
  for (const std::string& m : spec.metrics) {
    insert_run += ", " + quoted(m);
    values += ", ?" + std::to_string(index++);
  }
  insert_run += ", wall_s, error_time_s, error_variable, message) VALUES (" + values;
  for (int k = 0; k < 4; ++k) insert_run += ", ?" + std::to_string(index++);
  insert_run += ")";

  const std::vector<std::string>& all_metrics = metric_names();
  std::vector<std::size_t> kept;
  for (const std::string& m : spec.metrics) {
    kept.push_back(static_cast<std::size_t>(std::find(all_metrics.begin(), all_metrics.end(), m) -
                                            all_metrics.begin()));
  }
  execute("BEGIN IMMEDIATE");
  try {
    Statement sample(db_, insert_sample, path_);
    Statement run(db_, insert_run, path_);
    for (const Pending& p : pending_) {
      sample.bind(1, static_cast<std::int64_t>(p.draw.index));
      for (std::size_t i = 0; i < p.draw.values.size(); ++i) {
        sample.bind(static_cast<int>(i + 2), p.draw.values[i]);
      }
      if (sample.run() != SQLITE_DONE) throw StoreError(path_ + ": " + sqlite3_errmsg(db_));
      const RunRecord& r = p.record;
      run.bind(1, static_cast<std::int64_t>(r.sample));
      run.bind(2, spec.arms[r.arm].name);
      run.bind(3, std::string(to_string(r.status)));
      const std::vector<double> metrics = metric_values(r.metrics);
      int i = 4;
      for (std::size_t k : kept) {
        run.bind(i++, r.status == RunStatus::ok ? metrics[k] : std::nan(""));
      }
      run.bind(i++, r.wall_s);
      run.bind(i++, r.error_time_s);
      run.bind(i++, r.error_variable);
      run.bind(i++, r.message);
      if (run.run() != SQLITE_DONE) throw StoreError(path_ + ": " + sqlite3_errmsg(db_));
    }
    execute("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  pending_.clear();
}

void CampaignStore::finish() {
  commit();
  if (!missing_runs().empty()) return;
  Statement put(db_, "INSERT OR REPLACE INTO campaign (key, value) VALUES ('finished_utc', ?1)",
                path_);
  put.bind(1, utc_now());
  if (put.run() != SQLITE_DONE) throw StoreError(path_ + ": " + sqlite3_errmsg(db_));
}

std::pair<std::string, std::string> CampaignStore::campaign_identity(const std::string& path) {
  const detail::ReadOnlyDatabase db(path);
  std::string file, hash;
  db.query("SELECT key, value FROM campaign", [&](sqlite3_stmt* read) {
    const std::string key = column_text(read, 0);
    if (key == "file") file = column_text(read, 1);
    if (key == "fingerprint_hash") hash = column_text(read, 1);
  });
  if (hash.empty()) throw StoreError(path + ": is not an auvsim campaign store");
  return {file, hash};
}

std::vector<StoredRun> CampaignStore::read_runs(const std::string& path,
                                                std::vector<std::string>* metric_columns) {
  const detail::ReadOnlyDatabase db(path);
  bool found = false;
  std::vector<std::string> metrics;
  db.query("SELECT value FROM campaign WHERE key = 'metrics'", [&](sqlite3_stmt* read) {
    found = true;
    metrics = detail::split_list(column_text(read, 0));
  });
  if (!found) throw StoreError(path + ": is not an auvsim campaign store");
  std::string sql = "SELECT sample, arm, status, error_variable, error_time_s";
  for (const std::string& m : metrics) sql += ", " + quoted(m);
  std::vector<StoredRun> out;
  db.query(sql + " FROM runs ORDER BY sample, arm", [&](sqlite3_stmt* read) {
    StoredRun run;
    run.sample = static_cast<std::uint64_t>(sqlite3_column_int64(read, 0));
    run.arm = column_text(read, 1);
    run.status = column_text(read, 2);
    run.error_variable = column_text(read, 3);
    run.error_time_s = column_real(read, 4);
    for (std::size_t k = 0; k < metrics.size(); ++k) {
      run.metrics.push_back(column_real(read, static_cast<int>(k) + 5));
    }
    out.push_back(std::move(run));
  });
  if (metric_columns) *metric_columns = metrics;
  return out;
}

}  // namespace auvsim::campaign

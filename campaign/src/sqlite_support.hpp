// SQLite pieces shared by the store (store.cpp) and its readers (report.cpp); internal.
#pragma once

#include <sqlite3.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/campaign/store.hpp"

namespace auvsim::campaign::detail {

/// An SQL identifier in double quotes (a quote inside doubled).
inline std::string quoted(const std::string& identifier) {
  std::string out = "\"";
  for (char c : identifier) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

/// "a,b,c" → {a, b, c}; "" → {}.
inline std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (!list.empty()) {
    const std::size_t comma = list.find(',', start);
    out.push_back(list.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

inline std::string column_text(sqlite3_stmt* s, int column) {
  const unsigned char* text = sqlite3_column_text(s, column);
  return text ? reinterpret_cast<const char*>(text) : "";
}

/// A REAL column, NaN for NULL (the store writes non-finite numbers as NULL).
inline double column_real(sqlite3_stmt* s, int column) {
  return sqlite3_column_type(s, column) == SQLITE_NULL ? std::nan("")
                                                       : sqlite3_column_double(s, column);
}

/// FNV-1a, 64 bit: the store's fingerprint hash and the report's bootstrap keys.
inline std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

/// A prepared statement, finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
      throw StoreError(path + ": " + sqlite3_errmsg(db) + " (in: " + sql + ")");
    }
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() const { return statement_; }
  void bind(int index, double value) {
    if (std::isfinite(value)) {
      sqlite3_bind_double(statement_, index, value);
    } else {
      sqlite3_bind_null(statement_, index);
    }
  }
  void bind(int index, std::int64_t value) { sqlite3_bind_int64(statement_, index, value); }
  void bind(int index, const std::string& text) {
    sqlite3_bind_text(statement_, index, text.c_str(), static_cast<int>(text.size()),
                      SQLITE_TRANSIENT);
  }
  /// Runs to completion (no rows expected) and resets for the next use.
  int run() {
    const int rc = sqlite3_step(statement_);
    sqlite3_reset(statement_);
    sqlite3_clear_bindings(statement_);
    return rc;
  }

 private:
  sqlite3_stmt* statement_ = nullptr;
};

/// The time now in UTC, "2026-12-25T04:30:00Z".
std::string utc_now();
/// Who writes: "process PID on HOST since UTC".
std::string writer_text();

/// Readies `path` for a store that will be written: refuses an empty name, makes a missing
/// folder, and refuses a store or folder this process cannot write (`needs` says why it must;
/// throws StoreError).
void prepare_store_file(const std::string& path, const std::string& needs);

/// Takes the one-writer lock of the store at `path`, whose connection is `db`: an
/// open-file-description lock (fcntl F_OFD_SETLK) on a byte of the file far from those SQLite
/// locks, the kernel's, so it goes with the process, also when the process is killed. Returns
/// the descriptor that holds it (close it after the connection). Where another process holds
/// it, throws StoreError naming that writer as `writer_sql` reads it (one row, one text), with
/// `rule` ("one campaign run writes a store at a time").
int take_writer_lock(sqlite3* db, const std::string& path, const char* writer_sql,
                     const std::string& rule);

/// A store's connection for writing and the descriptor holding its writer's lock.
struct WriterConnection {
  sqlite3* db = nullptr;
  int lock_fd = -1;
  bool has_tables = false;  ///< an existing store (false: a new, empty file)
};

/// How a kind of store is opened for writing: its name in messages ("campaign"), its PRAGMA
/// application_id, why writing needs access (prepare_store_file), the query of its writer's
/// row and the rule (take_writer_lock), and the statement that deletes that row on close.
struct StoreKind {
  const char* name;
  int application_id;
  const char* needs;
  const char* writer_sql;
  const char* rule;
  const char* forget_writer_sql;
};

/// Opens `path` for writing as a store of `kind`: prepare_store_file, the connection, the
/// writer's lock, then refuses an SQLite file of another kind or damaged (its integrity
/// checked), and sets the WAL journal. Throws StoreError with everything closed.
WriterConnection open_store_for_writing(const std::string& path, const StoreKind& kind);
/// Deletes the writer's row (where the lock is held), closes the connection, then the lock:
/// closing a descriptor of the file first would drop the POSIX locks SQLite holds on it (the
/// OFD lock itself goes only with its own descriptor).
void close_store_for_writing(WriterConnection& connection, const StoreKind& kind);
/// Runs SQL with no rows; throws StoreError naming `path` with SQLite's words.
void execute(sqlite3* db, const std::string& sql, const std::string& path);

/// "ok", or what `PRAGMA quick_check` found wrong (its first lines, joined), or why it could not
/// run. The check reads every page once (docs/campaign-format.md gives its cost) and finds
/// torn or overwritten pages, which a query could otherwise skip without an error.
std::string integrity_problem(sqlite3* db);

/// The message of a store found damaged by `integrity_problem`.
std::string damaged_message(const std::string& path, const std::string& problem);

/// A store opened read-only, closed on scope exit, its integrity checked on open. Throws
/// StoreError naming the file. It needs no write access: a store in a folder the user cannot
/// write (a shared results folder) is read as it is, unless a writer was killed before it
/// closed the store and left its journal (-wal) behind, which only a writer can fold in.
class ReadOnlyDatabase {
 public:
  /// `kind` names the store in messages: "campaign", "tuning".
  explicit ReadOnlyDatabase(const std::string& path, std::string kind = "campaign");
  ~ReadOnlyDatabase() { sqlite3_close(db_); }
  ReadOnlyDatabase(const ReadOnlyDatabase&) = delete;
  ReadOnlyDatabase& operator=(const ReadOnlyDatabase&) = delete;

  /// Runs `sql` and calls `row(statement)` for every row. A statement that does not prepare
  /// (a table or column missing) means the file is not a store of its kind; a step that fails
  /// part way (a damaged page) is an error, never the end of the rows.
  template <class Row>
  void query(const std::string& sql, Row row) const {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
      const std::string message = sqlite3_errmsg(db_);
      throw StoreError(path_ + ": is not an auvsim " + kind_ + " store (" + message + ")");
    }
    int rc = SQLITE_ROW;
    try {
      while ((rc = sqlite3_step(statement)) == SQLITE_ROW) row(statement);
    } catch (...) {
      sqlite3_finalize(statement);
      throw;
    }
    sqlite3_finalize(statement);
    if (rc != SQLITE_DONE) throw StoreError(damaged_message(path_, sqlite3_errstr(rc)));
  }

 private:
  std::string path_;
  std::string kind_;
  sqlite3* db_ = nullptr;
};

}  // namespace auvsim::campaign::detail

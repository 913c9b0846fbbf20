#include "sqlite_support.hpp"

#include <filesystem>
#include <system_error>

namespace auvsim::campaign::detail {

namespace {

/// `path` as an SQLite URI ("file:" and the path with %, ? and # escaped).
std::string file_uri(const std::string& path) {
  std::string out = "file:";
  for (char c : std::filesystem::absolute(path).string()) {
    if (c == '%' || c == '?' || c == '#') {
      static constexpr char kHex[] = "0123456789ABCDEF";
      const auto byte = static_cast<unsigned char>(c);
      out += '%';
      out += kHex[byte >> 4];
      out += kHex[byte & 0xF];
    } else {
      out += c;
    }
  }
  return out;
}

/// Whether a journal of a writer that did not close the store lies beside it.
bool journal_left_behind(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path + "-wal", ec);
  return !ec && size > 0;
}

/// Whether the store cannot be read for want of write access: a WAL database needs its
/// shared-memory file (-shm), which a reader who cannot write the folder cannot create.
bool needs_write_access(sqlite3* db) {
  const int rc = sqlite3_exec(db, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr);
  const int primary = sqlite3_extended_errcode(db) & 0xff;
  return rc != SQLITE_OK && (primary == SQLITE_CANTOPEN || primary == SQLITE_READONLY);
}

}  // namespace

std::string integrity_problem(sqlite3* db) {
  sqlite3_stmt* check = nullptr;
  if (sqlite3_prepare_v2(db, "PRAGMA quick_check(4)", -1, &check, nullptr) != SQLITE_OK) {
    return sqlite3_errmsg(db);
  }
  std::string found;
  int rc = SQLITE_ROW;
  while ((rc = sqlite3_step(check)) == SQLITE_ROW) {
    const std::string line = column_text(check, 0);
    if (line == "ok") continue;
    found += (found.empty() ? "" : "; ") + line;
  }
  sqlite3_finalize(check);
  if (rc != SQLITE_DONE) {
    return found.empty() ? std::string(sqlite3_errstr(rc)) : found + "; " + sqlite3_errstr(rc);
  }
  return found.empty() ? "ok" : found;
}

std::string damaged_message(const std::string& path, const std::string& problem) {
  return path + ": is damaged (" + problem +
         "); nothing is read from a damaged store, and nothing written to it. Keep it for "
         "inspection (sqlite3 " +
         path + " .recover) and run the campaign into a new store";
}

ReadOnlyDatabase::ReadOnlyDatabase(const std::string& path) : path_(path) {
  const auto open = [&](const std::string& name, int flags) {
    sqlite3_close(db_);
    db_ = nullptr;
    if (sqlite3_open_v2(name.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
      const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      db_ = nullptr;
      throw StoreError(path + ": could not be opened: " + message);
    }
    sqlite3_busy_timeout(db_, 5000);
  };
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw StoreError(path + ": could not be opened: no such file");
  }
  open(path, SQLITE_OPEN_READONLY);
  if (needs_write_access(db_)) {
    if (journal_left_behind(path)) {
      const std::string message = sqlite3_errmsg(db_);
      sqlite3_close(db_);
      db_ = nullptr;
      throw StoreError(path + ": cannot be read without write access (" + message +
                       "): its last writer was stopped before it closed the store and left its "
                       "journal (" +
                       path +
                       "-wal), which only a user who can write the folder "
                       "folds in (any campaign report there does)");
    }
    // No writer's journal: the file alone is the whole store and no writer is active (one
    // would have its journal beside it), so it is read as an immutable file.
    open(file_uri(path) + "?immutable=1", SQLITE_OPEN_READONLY | SQLITE_OPEN_URI);
  }
  const std::string problem = integrity_problem(db_);
  if (problem != "ok") {
    const bool database = problem.find(sqlite3_errstr(SQLITE_NOTADB)) == std::string::npos;
    sqlite3_close(db_);
    db_ = nullptr;
    if (!database) {
      throw StoreError(path + ": is not an auvsim campaign store (not an SQLite database)");
    }
    throw StoreError(damaged_message(path, problem));
  }
}

}  // namespace auvsim::campaign::detail

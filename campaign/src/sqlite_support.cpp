#include "sqlite_support.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>
#include <filesystem>
#include <system_error>

namespace auvsim::campaign::detail {

namespace {

/// The byte of the store file whose open-file-description lock (fcntl F_OFD_SETLK) marks its
/// one writer. SQLite locks bytes from 2^30 to 2^30 + 511 of the database file (and the
/// -shm file in WAL mode); this byte is far from them, so the two never meet. The lock is
/// the kernel's: it goes with the process, also when the process is killed.
constexpr off_t kWriterLockByte = off_t{1} << 40;

/// Why this process cannot write `path` ("" if it can): the store, or for a new store its
/// folder, must be writable (SQLite also writes its journal beside the store).
std::string write_access_problem(const std::filesystem::path& path) {
  const std::filesystem::path folder =
      path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  if (exists && ::access(path.c_str(), W_OK) != 0) return "the store file is read-only";
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    return "its folder " + folder.string() + " is read-only";
  }
  return "";
}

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

ReadOnlyDatabase::ReadOnlyDatabase(const std::string& path, std::string kind)
    : path_(path), kind_(std::move(kind)) {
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
                       "folds in (any " +
                       kind_ + " report there does)");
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
      throw StoreError(path + ": is not an auvsim " + kind_ + " store (not an SQLite database)");
    }
    throw StoreError(damaged_message(path, problem));
  }
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

/// Who writes: "process PID on HOST since UTC".
std::string writer_text() {
  char host[256] = "?";
  gethostname(host, sizeof host - 1);
  return "process " + std::to_string(::getpid()) + " on " + host + " since " + utc_now();
}

void prepare_store_file(const std::string& path, const std::string& needs) {
  if (path.empty()) {
    throw StoreError(
        "the store's file name is empty (SQLite would use a temporary database "
        "that vanishes): name a file, e.g. results/campaign.sqlite");
  }
  {
    // A missing parent folder is made, as for every output.
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    std::error_code ec;
    if (!folder.empty()) std::filesystem::create_directories(folder, ec);
    if (ec) throw StoreError(path + ": could not make its folder: " + ec.message());
  }
  if (const std::string problem = write_access_problem(path); !problem.empty()) {
    throw StoreError(path + ": cannot be written (" + problem + "): " + needs);
  }
}

int take_writer_lock(sqlite3* db, const std::string& path, const char* writer_sql,
                     const std::string& rule) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) {
    throw StoreError(path + ": could not be opened for writing: " +
                     std::error_code(errno, std::generic_category()).message());
  }
  struct flock lock {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  lock.l_start = kWriterLockByte;
  lock.l_len = 1;
  if (::fcntl(fd, F_OFD_SETLK, &lock) == 0) return fd;
  const int error = errno;
  ::close(fd);
  if (error != EAGAIN && error != EACCES) {
    throw StoreError(path + ": could not take the writer's lock: " +
                     std::error_code(error, std::generic_category()).message());
  }
  // The writer names itself in the store (mark_writer); read it if it is there.
  std::string writer = "another process";
  sqlite3_stmt* read = nullptr;
  if (sqlite3_prepare_v2(db, writer_sql, -1, &read, nullptr) == SQLITE_OK &&
      sqlite3_step(read) == SQLITE_ROW) {
    writer = column_text(read, 0);
  }
  sqlite3_finalize(read);
  throw StoreError(path + ": is being written by " + writer + "; " + rule +
                   ". Wait for it to end (or stop it), then run again: the store resumes where "
                   "it stopped");
}

void execute(sqlite3* db, const std::string& sql, const std::string& path) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    std::string text = message ? message : sqlite3_errmsg(db);
    sqlite3_free(message);
    throw StoreError(path + ": " + text);
  }
}

WriterConnection open_store_for_writing(const std::string& path, const StoreKind& kind) {
  prepare_store_file(path, kind.needs);
  WriterConnection c;
  if (sqlite3_open_v2(path.c_str(), &c.db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string message = c.db ? sqlite3_errmsg(c.db) : "out of memory";
    sqlite3_close(c.db);
    throw StoreError(path + ": could not be opened as a store: " + message);
  }
  try {
    sqlite3_busy_timeout(c.db, 5000);
    c.lock_fd = take_writer_lock(c.db, path, kind.writer_sql, kind.rule);
    // Is it empty, an auvsim store of this kind, or something else?
    int tables = 0, application = 0;
    {
      Statement count(c.db, "SELECT count(*) FROM sqlite_master", path);
      if (sqlite3_step(count.get()) != SQLITE_ROW) {
        throw StoreError(path + ": is not an auvsim " + kind.name +
                         " store (not an SQLite database: " + sqlite3_errmsg(c.db) + ")");
      }
      tables = sqlite3_column_int(count.get(), 0);
      Statement id(c.db, "PRAGMA application_id", path);
      if (sqlite3_step(id.get()) == SQLITE_ROW) application = sqlite3_column_int(id.get(), 0);
    }
    if (tables > 0 && application != kind.application_id) {
      throw StoreError(path + ": is not an auvsim " + kind.name +
                       " store (an SQLite database with other tables); name a new file for the "
                       "store");
    }
    if (tables > 0) {
      if (const std::string problem = integrity_problem(c.db); problem != "ok") {
        throw StoreError(damaged_message(path, problem));
      }
    }
    execute(c.db, "PRAGMA journal_mode=WAL", path);
    execute(c.db, "PRAGMA synchronous=NORMAL", path);
    c.has_tables = tables > 0;
  } catch (...) {
    sqlite3_close(c.db);
    if (c.lock_fd >= 0) ::close(c.lock_fd);
    throw;
  }
  return c;
}

void close_store_for_writing(WriterConnection& c, const StoreKind& kind) {
  if (c.db != nullptr) {
    if (c.lock_fd >= 0) sqlite3_exec(c.db, kind.forget_writer_sql, nullptr, nullptr, nullptr);
    sqlite3_close(c.db);
    c.db = nullptr;
  }
  if (c.lock_fd >= 0) ::close(c.lock_fd);
  c.lock_fd = -1;
}

}  // namespace auvsim::campaign::detail

#include "tuning_store.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>

#include "sqlite_support.hpp"

namespace auvsim::campaign {

namespace {

using detail::column_real;
using detail::column_text;
using detail::quoted;
using detail::Statement;

/// A tuning store: PRAGMA application_id "AUVT", its writer named in the tuning table.
constexpr detail::StoreKind kTuningStore{
    "tuning",
    0x41555654,
    "tuning needs write access to the store and its folder; tune report only reads it",
    "SELECT value FROM tuning WHERE key = 'writer'",
    "one tuning writes a store at a time",
    "DELETE FROM tuning WHERE key = 'writer'"};

std::string x_column(const std::string& key) { return "x:" + key; }
std::string z_column(const std::string& key) { return "z:" + key; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t a = 0;
  for (;;) {
    const std::size_t end = text.find('\n', a);
    out.push_back(text.substr(a, end - a));
    if (end == std::string::npos) return out;
    a = end + 1;
  }
}

/// Where two texts first differ: "line 12 was 'a = 1', is now 'a = 2'".
std::string first_change(const std::string& was, const std::string& now) {
  const std::vector<std::string> a = lines_of(was), b = lines_of(now);
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string la = i < a.size() ? "'" + a[i] + "'" : "absent";
    const std::string lb = i < b.size() ? "'" + b[i] + "'" : "absent";
    if (la != lb) return "line " + std::to_string(i + 1) + " was " + la + ", is now " + lb;
  }
  return "no line differs";
}

/// The doubles of an evaluation in one blob, bit for bit: J, x, z, statistics.
std::vector<double> packed(const TuningEvaluation& e) {
  std::vector<double> out{e.objective};
  out.insert(out.end(), e.x.begin(), e.x.end());
  out.insert(out.end(), e.z.begin(), e.z.end());
  out.insert(out.end(), e.statistics.begin(), e.statistics.end());
  return out;
}

void unpack(const void* blob, int bytes, std::size_t variables, std::size_t statistics,
            TuningEvaluation& e, const std::string& path) {
  const std::size_t n = 1 + 2 * variables + statistics;
  if (blob == nullptr || static_cast<std::size_t>(bytes) != n * sizeof(double)) {
    throw StoreError(path + ": evaluation " + std::to_string(e.index) +
                     " has a damaged record (its values' blob has the wrong size)");
  }
  std::vector<double> v(n);
  std::memcpy(v.data(), blob, n * sizeof(double));
  e.objective = v[0];
  e.x.assign(v.begin() + 1, v.begin() + 1 + static_cast<std::ptrdiff_t>(variables));
  e.z.assign(v.begin() + 1 + static_cast<std::ptrdiff_t>(variables),
             v.begin() + 1 + 2 * static_cast<std::ptrdiff_t>(variables));
  e.statistics.assign(v.begin() + 1 + 2 * static_cast<std::ptrdiff_t>(variables), v.end());
}

std::string number_bits_text(double x) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, x).ptr);
}

/// Each constraint's max, one per line, round-trip exact.
std::string constraint_max_text(const Objective& objective) {
  std::string out;
  for (const ObjectiveConstraint& c : objective.constraints) out += number_bits_text(c.max) + "\n";
  return out;
}

/// One line per variable: "min max scale start", the numbers round-trip exact.
std::string bounds_text(const std::vector<TuningVariable>& variables) {
  std::string out;
  for (const TuningVariable& v : variables) {
    out += number_bits_text(v.min) + " " + number_bits_text(v.max) + " " +
           (v.scale == VariableScale::log ? "log" : "linear") + " " + number_bits_text(v.start) +
           "\n";
  }
  return out;
}

std::vector<TuningVariable> bounds_of(const std::string& text, const std::vector<std::string>& keys,
                                      const std::string& path) {
  std::vector<TuningVariable> out;
  std::size_t a = 0;
  for (const std::string& key : keys) {
    const std::size_t end = text.find('\n', a);
    if (end == std::string::npos) throw StoreError(path + ": the variables' bounds are missing");
    const std::string line = text.substr(a, end - a);
    a = end + 1;
    TuningVariable v;
    v.key = key;
    char scale[16] = "";
    const char* p = line.c_str();
    const char* last = p + line.size();
    auto number = [&](double& x) {
      while (p < last && *p == ' ') ++p;
      const auto r = std::from_chars(p, last, x);
      if (r.ec != std::errc{}) throw StoreError(path + ": the variables' bounds are damaged");
      p = r.ptr;
    };
    number(v.min);
    number(v.max);
    while (p < last && *p == ' ') ++p;
    std::size_t n = 0;
    while (p < last && *p != ' ' && n + 1 < sizeof scale) scale[n++] = *p++;
    v.scale = std::string(scale) == "log" ? VariableScale::log : VariableScale::linear;
    number(v.start);
    out.push_back(v);
  }
  return out;
}

EvaluationPhase phase_of(const std::string& text, const std::string& path) {
  const std::optional<EvaluationPhase> phase = parse_evaluation_phase(text);
  if (!phase) throw StoreError(path + ": an evaluation of unknown phase '" + text + "'");
  return *phase;
}

}  // namespace

namespace detail {

TuningStore::TuningStore(const std::string& path, const TuningSpec& spec, bool start_new,
                         const std::string& version)
    : path_(path), spec_(&spec) {
  WriterConnection connection = open_store_for_writing(path, kTuningStore);
  db_ = connection.db;
  lock_fd_ = connection.lock_fd;
  const int tables = connection.has_tables ? 1 : 0;
  try {
    if (tables > 0 && !start_new) {
      std::map<std::string, std::string> stored;
      {
        Statement read(db_, "SELECT key, value FROM tuning", path);
        while (sqlite3_step(read.get()) == SQLITE_ROW) {
          stored[column_text(read.get(), 0)] = column_text(read.get(), 1);
        }
      }
      for (const auto& [key, text] : stored) {
        // A part the store has and this tuning lacks (a Python objective) is a change too.
        if (!key.starts_with("text:")) continue;
        const std::string label = key.substr(5);
        if (std::none_of(spec.fingerprint_parts.begin(), spec.fingerprint_parts.end(),
                         [&](const auto& part) { return part.first == label; })) {
          throw StoreError(path + ": holds another tuning: it was made with a " + label +
                           ", which this tuning lacks. Rerun with --new to start the store anew, "
                           "or name another store");
        }
      }
      for (const auto& [label, text] : spec.fingerprint_parts) {
        const auto it = stored.find("text:" + label);
        const std::string was = it == stored.end() ? "" : it->second;
        if (was != text) {
          throw StoreError(path + ": holds another tuning: its " + label +
                           " changed since the "
                           "store was made (" +
                           first_change(was, text) +
                           "). Rerun with --new to start the store anew, or name another store");
        }
      }
      put("writer", writer_text());
      return;
    }
    execute("PRAGMA application_id = " + std::to_string(kTuningStore.application_id));
    execute("BEGIN IMMEDIATE");
    execute(
        "DROP TABLE IF EXISTS runs; DROP TABLE IF EXISTS evaluations; "
        "DROP TABLE IF EXISTS tuning;");
    execute("CREATE TABLE tuning (key TEXT PRIMARY KEY, value TEXT)");
    std::string evaluations =
        "CREATE TABLE evaluations (evaluation INTEGER PRIMARY KEY, phase TEXT NOT NULL, "
        "same_as INTEGER, objective REAL, diverged INTEGER, wall_s REAL, bits BLOB NOT NULL";
    for (const TuningVariable& v : spec.variables) {
      evaluations += ", " + quoted(x_column(v.key)) + " REAL";
    }
    for (const TuningVariable& v : spec.variables) {
      evaluations += ", " + quoted(z_column(v.key)) + " REAL";
    }
    for (const std::string& s : statistic_labels(spec.objective)) {
      evaluations += ", " + quoted(s) + " REAL";
    }
    execute(evaluations + ")");
    std::string runs =
        "CREATE TABLE runs (evaluation INTEGER NOT NULL, sample INTEGER NOT NULL, status TEXT "
        "NOT NULL, error_time_s REAL, error_variable TEXT, message TEXT";
    for (const std::string& m : metric_names()) runs += ", " + quoted(m) + " REAL";
    execute(runs + ", PRIMARY KEY (evaluation, sample))");
    std::string variables, statistics, metrics;
    for (const TuningVariable& v : spec.variables) {
      variables += (variables.empty() ? "" : ",") + v.key;
    }
    for (const std::string& s : statistic_labels(spec.objective)) {
      statistics += (statistics.empty() ? "" : "\n") + s;
    }
    for (const std::string& m : metric_names()) metrics += (metrics.empty() ? "" : ",") + m;
    std::vector<std::pair<std::string, std::string>> rows{
        {"name", spec.name},
        {"file", spec.file.empty() ? "" : std::filesystem::absolute(spec.file).string()},
        {"auvsim_version", version},
        {"started_utc", utc_now()},
        {"algorithm", spec.optimiser.algorithm +
                          (spec.optimiser.polish.empty() ? "" : "+" + spec.optimiser.polish)},
        {"variables", variables},
        {"statistics", statistics},
        {"metrics", metrics},
        {"bounds", bounds_text(spec.variables)},
        {"constraint_max", constraint_max_text(spec.objective)},
        {"budget", std::to_string(spec.optimiser.evaluations + spec.optimiser.polish_evaluations)},
        {"training_samples", std::to_string(spec.training.samples)},
        {"test_samples", std::to_string(spec.test.samples)},
        {"writer", writer_text()}};
    for (const auto& [label, text] : spec.fingerprint_parts)
      rows.emplace_back("text:" + label, text);
    for (const auto& [key, value] : rows) put(key, value);
    execute("COMMIT");
  } catch (...) {
    close();
    throw;
  }
}

void TuningStore::execute(const std::string& sql) const { detail::execute(db_, sql, path_); }

void TuningStore::put(const std::string& key, const std::string& value) {
  Statement put(db_, "INSERT OR REPLACE INTO tuning (key, value) VALUES (?1, ?2)", path_);
  put.bind(1, key);
  put.bind(2, value);
  if (put.run() != SQLITE_DONE) throw StoreError(path_ + ": " + sqlite3_errmsg(db_));
}

void TuningStore::close() {
  WriterConnection connection{db_, lock_fd_, false};
  close_store_for_writing(connection, kTuningStore);
  db_ = nullptr;
  lock_fd_ = -1;
}

TuningStore::~TuningStore() { close(); }

std::vector<TuningEvaluation> TuningStore::evaluations() const {
  std::vector<TuningEvaluation> out;
  Statement read(db_,
                 "SELECT evaluation, phase, same_as, diverged, wall_s, bits FROM "
                 "evaluations ORDER BY evaluation",
                 path_);
  const std::size_t statistics = statistic_labels(spec_->objective).size();
  while (sqlite3_step(read.get()) == SQLITE_ROW) {
    TuningEvaluation e;
    e.index = static_cast<std::uint64_t>(sqlite3_column_int64(read.get(), 0));
    if (e.index != out.size()) {
      throw StoreError(path_ + ": evaluation " + std::to_string(out.size()) +
                       " is missing from the store (damaged)");
    }
    e.phase = phase_of(column_text(read.get(), 1), path_);
    if (sqlite3_column_type(read.get(), 2) != SQLITE_NULL) {
      e.same_as = static_cast<std::uint64_t>(sqlite3_column_int64(read.get(), 2));
    }
    e.diverged = static_cast<std::uint64_t>(sqlite3_column_int64(read.get(), 3));
    e.wall_s = column_real(read.get(), 4);
    unpack(sqlite3_column_blob(read.get(), 5), sqlite3_column_bytes(read.get(), 5),
           spec_->variables.size(), statistics, e, path_);
    out.push_back(std::move(e));
  }
  return out;
}

void TuningStore::append(const TuningEvaluation& e) {
  std::string insert =
      "INSERT INTO evaluations (evaluation, phase, same_as, objective, diverged, "
      "wall_s, bits";
  std::string values = "?1, ?2, ?3, ?4, ?5, ?6, ?7";
  int index = 8;
  const std::vector<std::string> labels = statistic_labels(spec_->objective);
  std::vector<std::string> columns;
  for (const TuningVariable& v : spec_->variables) columns.push_back(x_column(v.key));
  for (const TuningVariable& v : spec_->variables) columns.push_back(z_column(v.key));
  columns.insert(columns.end(), labels.begin(), labels.end());
  for (const std::string& c : columns) {
    insert += ", " + quoted(c);
    values += ", ?" + std::to_string(index++);
  }
  insert += ") VALUES (" + values + ")";
  std::string insert_run =
      "INSERT INTO runs (evaluation, sample, status, error_time_s, error_variable, message";
  values = "?1, ?2, ?3, ?4, ?5, ?6";
  index = 7;
  for (const std::string& m : metric_names()) {
    insert_run += ", " + quoted(m);
    values += ", ?" + std::to_string(index++);
  }
  insert_run += ") VALUES (" + values + ")";

  execute("BEGIN IMMEDIATE");
  try {
    Statement row(db_, insert, path_);
    row.bind(1, static_cast<std::int64_t>(e.index));
    row.bind(2, std::string(to_string(e.phase)));
    if (e.same_as) row.bind(3, static_cast<std::int64_t>(*e.same_as));
    row.bind(4, e.objective);
    row.bind(5, static_cast<std::int64_t>(e.diverged));
    row.bind(6, e.wall_s);
    const std::vector<double> bits = packed(e);
    sqlite3_bind_blob(row.get(), 7, bits.data(), static_cast<int>(bits.size() * sizeof(double)),
                      SQLITE_TRANSIENT);
    int i = 8;
    for (double v : e.x) row.bind(i++, v);
    for (double v : e.z) row.bind(i++, v);
    for (double v : e.statistics) row.bind(i++, v);
    if (row.run() != SQLITE_DONE) throw StoreError(path_ + ": " + sqlite3_errmsg(db_));
    Statement run(db_, insert_run, path_);
    for (const RunRecord& r : e.runs) {
      run.bind(1, static_cast<std::int64_t>(e.index));
      run.bind(2, static_cast<std::int64_t>(r.sample));
      run.bind(3, std::string(to_string(r.status)));
      run.bind(4, r.error_time_s);
      run.bind(5, r.error_variable);
      run.bind(6, r.message);
      const std::vector<double> metrics = metric_values(r.metrics);
      int k = 7;
      for (double m : metrics) run.bind(k++, r.status == RunStatus::ok ? m : std::nan(""));
      if (run.run() != SQLITE_DONE) throw StoreError(path_ + ": " + sqlite3_errmsg(db_));
    }
    execute("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void TuningStore::finish(const std::string& stop_reason, const std::string& polish_stop_reason) {
  execute("BEGIN IMMEDIATE");
  put("finished_utc", utc_now());
  put("stop_reason", stop_reason);
  put("polish_stop_reason", polish_stop_reason);
  execute("COMMIT");
}

}  // namespace detail

TuningStoreContents read_tuning_store(const std::string& path) {
  const detail::ReadOnlyDatabase db(path, "tuning");
  TuningStoreContents out;
  std::map<std::string, std::string> keys;
  db.query("SELECT key, value FROM tuning",
           [&](sqlite3_stmt* s) { keys[column_text(s, 0)] = column_text(s, 1); });
  if (!keys.contains("name")) throw StoreError(path + ": is not an auvsim tuning store");
  out.name = keys["name"];
  out.file = keys["file"];
  out.version = keys["auvsim_version"];
  out.algorithm = keys["algorithm"];
  out.variables = detail::split_list(keys["variables"]);
  out.metrics = detail::split_list(keys["metrics"]);
  for (std::size_t a = 0; !keys["statistics"].empty();) {
    const std::size_t b = keys["statistics"].find('\n', a);
    out.statistics.push_back(keys["statistics"].substr(a, b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  out.bounds = bounds_of(keys["bounds"], out.variables, path);
  for (std::size_t a = 0; a < keys["constraint_max"].size();) {
    const std::size_t end = keys["constraint_max"].find('\n', a);
    double max = 0;
    std::from_chars(keys["constraint_max"].data() + a, keys["constraint_max"].data() + end, max);
    out.constraint_max.push_back(max);
    a = end + 1;
  }
  out.stop_reason = keys["stop_reason"];
  out.polish_stop_reason = keys["polish_stop_reason"];
  out.budget = std::stoull(keys["budget"]);
  out.training_samples = std::stoull(keys["training_samples"]);
  out.test_samples = std::stoull(keys["test_samples"]);
  out.finished_utc = keys["finished_utc"];
  db.query(
      "SELECT evaluation, phase, same_as, diverged, wall_s, bits FROM evaluations ORDER BY "
      "evaluation",
      [&](sqlite3_stmt* s) {
        TuningEvaluation e;
        e.index = static_cast<std::uint64_t>(sqlite3_column_int64(s, 0));
        if (e.index != out.evaluations.size()) {
          throw StoreError(path + ": evaluation " + std::to_string(out.evaluations.size()) +
                           " is missing from the store (damaged)");
        }
        e.phase = phase_of(column_text(s, 1), path);
        if (sqlite3_column_type(s, 2) != SQLITE_NULL) {
          e.same_as = static_cast<std::uint64_t>(sqlite3_column_int64(s, 2));
        }
        e.diverged = static_cast<std::uint64_t>(sqlite3_column_int64(s, 3));
        e.wall_s = column_real(s, 4);
        unpack(sqlite3_column_blob(s, 5), sqlite3_column_bytes(s, 5), out.variables.size(),
               out.statistics.size(), e, path);
        out.evaluations.push_back(std::move(e));
      });
  std::string select = "SELECT evaluation, sample, status, error_time_s, error_variable, message";
  for (const std::string& m : out.metrics) select += ", " + quoted(m);
  std::map<std::uint64_t, std::size_t> at;
  for (std::size_t i = 0; i < out.evaluations.size(); ++i) at[out.evaluations[i].index] = i;
  db.query(select + " FROM runs ORDER BY evaluation, sample", [&](sqlite3_stmt* s) {
    const auto evaluation = static_cast<std::uint64_t>(sqlite3_column_int64(s, 0));
    const auto it = at.find(evaluation);
    if (it == at.end()) return;
    RunRecord r;
    r.sample = static_cast<std::uint64_t>(sqlite3_column_int64(s, 1));
    const std::string status = column_text(s, 2);
    r.status = status == "ok"         ? RunStatus::ok
               : status == "diverged" ? RunStatus::diverged
                                      : RunStatus::failed;
    r.error_time_s = column_real(s, 3);
    r.error_variable = column_text(s, 4);
    r.message = column_text(s, 5);
    std::vector<double> values(metric_names().size(), std::nan(""));
    for (std::size_t k = 0; k < out.metrics.size(); ++k) {
      if (const std::optional<std::size_t> m = metric_index(out.metrics[k])) {
        values[*m] = column_real(s, static_cast<int>(6 + k));
      }
    }
    r.metrics = metrics_from_values(values);
    out.evaluations[it->second].runs.push_back(std::move(r));
  });
  return out;
}

}  // namespace auvsim::campaign

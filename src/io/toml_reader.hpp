// Strict reading of TOML tables (internal to the library). Every key a loader asks for is
// remembered, so finish() can reject unknown keys with a "did you mean". Every error names the
// file, the line and the dotted key, and says what would be valid.
#pragma once

#include <toml++/toml.h>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/core/parameters.hpp"

namespace auvsim {
class InputError;
}

namespace auvsim::detail {

/// The whole file as text. A file that is there but cannot be read says why (the system's
/// words: "Permission denied", "Input/output error", ...), never that its TOML is bad.
std::string read_text_file(const std::string& path);
/// Parses a TOML file; throws InputError for a missing file or a syntax error (with line).
toml::table parse_toml_file(const std::string& path);
/// Parses TOML text as if it were the content of the file `path`, which only names it in
/// messages (nothing is read from it); throws InputError for a syntax error (with line).
toml::table parse_toml_text(std::string_view text, const std::string& path);

/// Line of the node at a dotted path ("timing.plant_step_s"); where that key is absent, the line
/// of the nearest table above it that is present; 0 when none is.
int line_of_path(const toml::table& root, std::string_view dotted);

/// Re-throws `error` with the line of its key in `root` filled in, if it had none. For checks
/// that run on the loaded values (validate_scenario, validate_vehicle) and so know no lines.
[[noreturn]] void rethrow_with_line(const InputError& error, const toml::table& root);

class TableReader {
 public:
  TableReader(const toml::table& table, std::string file, std::string prefix);

  bool has(std::string_view key) const { return table_->contains(key); }
  int line_of(std::string_view key) const;
  int line() const;  ///< line of the table itself
  const std::string& file() const { return file_; }
  std::string dotted(std::string_view key) const;

  /// A finite number (integer or float). Required.
  double number(std::string_view key);
  double number_or(std::string_view key, double fallback);
  /// A finite number that must be > 0.
  double positive(std::string_view key);
  double positive_or(std::string_view key, double fallback);
  std::vector<double> number_array(std::string_view key);
  /// An array of points, each an array of three finite numbers ([[x, y, z], …]); `lines`, if
  /// given, receives each point's line.
  std::vector<std::array<double, 3>> point_array(std::string_view key,
                                                 std::vector<int>* lines = nullptr);
  /// One point: an array of three finite numbers.
  std::array<double, 3> point(std::string_view key);
  std::string string(std::string_view key);
  std::string string_or(std::string_view key, std::string fallback);
  /// A string that must be one of `choices`.
  std::string choice(std::string_view key, const std::vector<std::string>& choices,
                     std::string fallback);
  bool boolean_or(std::string_view key, bool fallback);
  std::int64_t integer_or(std::string_view key, std::int64_t fallback);
  TableReader table(std::string_view key);
  std::optional<TableReader> optional_table(std::string_view key);
  /// Registers a key as known without reading it (for keys read by someone else).
  void allow(std::string_view key) { known_.emplace_back(key); }
  /// Declares every key the loader will ask for, before it asks. A missing key is then never
  /// blamed on a similar valid key not read yet (Iyy_kg_m2 for a missing Ixx_kg_m2).
  void expect(std::vector<std::string> keys) { expected_ = std::move(keys); }
  /// Every key of the table other than those registered so far, in file order.
  std::vector<std::string> unread_keys() const;

  /// Throws for the first key that no one asked for.
  void finish() const;

  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  /// Fails with a ParameterError whose key is relative to this table (e.g. "k1" or "bc.k1"),
  /// at the line of the deepest part of that key written in the file.
  [[noreturn]] void fail(const ParameterError& error) const;
  const toml::table& node() const { return *table_; }

 private:
  /// The node of a required key; a missing key throws, naming `expected` (e.g. "a number") and
  /// any unknown key of the table that looks like a misspelling of it.
  const toml::node& required_node(std::string_view key, std::string_view expected);
  /// Whether the table lacks `key` (an optional key left out); the key counts as read either way.
  bool absent(std::string_view key);
  const toml::table* table_;
  std::string file_;
  std::string prefix_;
  std::vector<std::string> known_;
  std::vector<std::string> expected_;
};

}  // namespace auvsim::detail

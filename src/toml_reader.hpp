// Strict reading of TOML tables (internal to the library). Every key a loader asks for is
// remembered, so finish() can reject unknown keys with a "did you mean". Every error names the
// file, the line and the dotted key, and says what would be valid.
#pragma once

#include <toml++/toml.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace auvsim::detail {

/// Parses a TOML file; throws InputError for a missing file or a syntax error (with line).
toml::table parse_toml_file(const std::string& path);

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
  /// Every key of the table other than those registered so far (in file order not guaranteed).
  std::vector<std::string> unread_keys() const;

  /// Throws for the first key that no one asked for.
  void finish() const;

  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

 private:
  const toml::node& required_node(std::string_view key);
  const toml::table* table_;
  std::string file_;
  std::string prefix_;
  std::vector<std::string> known_;
};

}  // namespace auvsim::detail

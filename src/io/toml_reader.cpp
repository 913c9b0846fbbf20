#include "toml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "auvsim/core/error.hpp"
#include "auvsim/core/text.hpp"

namespace auvsim::detail {

namespace {
std::string type_name(const toml::node& node) {
  if (node.is_table()) return "a table";
  if (node.is_array()) return "an array";
  if (node.is_string()) return "a string";
  if (node.is_integer()) return "an integer";
  if (node.is_floating_point()) return "a number";
  if (node.is_boolean()) return "a boolean";
  return "a date or time";
}
int node_line(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

/// The number a node holds (an integer or a float), nothing for a node of another type.
std::optional<double> number_in(const toml::node& node) {
  if (auto integer = node.value_exact<std::int64_t>()) return static_cast<double>(*integer);
  if (auto floating = node.value_exact<double>()) return *floating;
  return std::nullopt;
}

/// An array's element as a finite number, or an InputError naming `key` (with the element's
/// index) at the element's line.
double finite_element(const toml::node& element, const std::string& file, const std::string& key) {
  const std::optional<double> value = number_in(element);
  if (!value) {
    throw InputError(file, node_line(element), key, "expected a number, got " + type_name(element));
  }
  if (!std::isfinite(*value)) {
    throw InputError(file, node_line(element), key,
                     "must be a finite number, got " + number_text(*value));
  }
  return *value;
}

[[noreturn]] void throw_syntax_error(const std::string& path, const toml::parse_error& error) {
  const auto& where = error.source().begin;
  throw InputError(path, static_cast<int>(where.line), "",
                   "TOML syntax error (column " + std::to_string(where.column) +
                       "): " + std::string(error.description()));
}

}  // namespace

int line_of_path(const toml::table& root, std::string_view dotted) {
  std::string path(dotted);
  while (!path.empty()) {
    if (const toml::node* node = toml::at_path(root, path).node()) return node_line(*node);
    const std::size_t dot = path.rfind('.');
    if (dot == std::string::npos) break;
    path.resize(dot);
  }
  return 0;
}

void rethrow_with_line(const InputError& error, const toml::table& root) {
  const int line = error.line() > 0 ? error.line() : line_of_path(root, error.key());
  if (line == error.line()) throw error;
  // The bare message is what follows the "file: key 'k': " prefix the constructor composes.
  const std::string prefix = InputError(error.file(), 0, error.key(), "").what();
  std::string message = error.what();
  if (message.compare(0, prefix.size(), prefix) == 0) message.erase(0, prefix.size());
  throw InputError(error.file(), line, error.key(), message);
}

std::string read_text_file(const std::string& path) {
  const auto cannot_read = [&](int error) -> InputError {
    if (error == ENOENT) return InputError(path, 0, "", "file not found");
    return InputError(path, 0, "", std::string("could not be read: ") + std::strerror(error));
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path, 0, "", "is a directory, expected a TOML file");
  }
  errno = 0;
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw cannot_read(errno != 0 ? errno : EIO);
  std::string text;
  char buffer[1 << 14];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, count);
  const int error = std::ferror(file) ? (errno != 0 ? errno : EIO) : 0;
  std::fclose(file);
  if (error != 0) throw cannot_read(error);
  return text;
}

toml::table parse_toml_file(const std::string& path) {
  const std::string text = read_text_file(path);
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& error) {
    throw_syntax_error(path, error);
  }
}

toml::table parse_toml_text(std::string_view text, const std::string& path) {
  try {
    return toml::parse(text, std::string_view(path));
  } catch (const toml::parse_error& error) {
    throw_syntax_error(path, error);
  }
}

TableReader::TableReader(const toml::table& table, std::string file, std::string prefix)
    : table_(&table), file_(std::move(file)), prefix_(std::move(prefix)) {}

std::string TableReader::dotted(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

int TableReader::line_of(std::string_view key) const {
  const toml::node* node = table_->get(key);
  return node ? node_line(*node) : line();
}

int TableReader::line() const { return node_line(*table_); }

void TableReader::fail(std::string_view key, const std::string& message) const {
  throw InputError(file_, line_of(key), dotted(key), message);
}

void TableReader::fail(const ParameterError& error) const {
  const int line = line_of_path(*table_, error.key);
  throw InputError(file_, line > 0 ? line : this->line(), dotted(error.key), error.message);
}

const toml::node& TableReader::required_node(std::string_view key, std::string_view expected) {
  known_.emplace_back(key);
  const toml::node* node = table_->get(key);
  if (node) return *node;
  std::string message =
      "missing required key (" + std::string(expected) + ")" +
      (prefix_.empty() ? std::string(" at the top level") : " in table [" + prefix_ + "]");
  // A misspelt key is both unknown and the reason the right one is missing: say so at its line.
  std::vector<std::string> unknown;
  for (const std::string& name : unread_keys()) {
    if (std::find(expected_.begin(), expected_.end(), name) == expected_.end()) {
      unknown.push_back(name);
    }
  }
  const std::string typo = closest_match(key, unknown);
  if (!typo.empty()) {
    throw InputError(
        file_, line_of(typo), dotted(key),
        message + "; found unknown key '" + typo + "': did you mean '" + std::string(key) + "'?");
  }
  // The root table has no line of its own worth naming.
  throw InputError(file_, prefix_.empty() ? 0 : line(), dotted(key), message);
}

bool TableReader::absent(std::string_view key) {
  if (has(key)) return false;
  known_.emplace_back(key);
  return true;
}

double TableReader::number(std::string_view key) {
  const toml::node& node = required_node(key, "a number");
  const std::optional<double> value = number_in(node);
  if (!value) fail(key, "expected a number, got " + type_name(node));
  if (!std::isfinite(*value)) fail(key, "must be a finite number, got " + number_text(*value));
  return *value;
}

double TableReader::number_or(std::string_view key, double fallback) {
  return absent(key) ? fallback : number(key);
}

double TableReader::positive(std::string_view key) {
  const double value = number(key);
  if (!(value > 0)) fail(key, "must be > 0, got " + number_text(value));
  return value;
}

double TableReader::positive_or(std::string_view key, double fallback) {
  return absent(key) ? fallback : positive(key);
}

std::vector<double> TableReader::number_array(std::string_view key) {
  const toml::node& node = required_node(key, "an array of numbers");
  const toml::array* array = node.as_array();
  if (!array) fail(key, "expected an array of numbers, got " + type_name(node));
  std::vector<double> values;
  values.reserve(array->size());
  for (std::size_t i = 0; i < array->size(); ++i) {
    values.push_back(
        finite_element(*array->get(i), file_, dotted(key) + "[" + std::to_string(i) + "]"));
  }
  return values;
}

namespace {

/// Three finite numbers from an array node, or an InputError naming `key` and the line.
std::array<double, 3> point_of(const toml::node& node, const std::string& file,
                               const std::string& key) {
  const toml::array* array = node.as_array();
  if (array == nullptr || array->size() != 3) {
    throw InputError(
        file, node_line(node), key,
        "expected a point [x, y, z] of three numbers [m, NED: north, east, down], "
        "got " +
            (array == nullptr ? type_name(node) : "an array of " + std::to_string(array->size())));
  }
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    out[i] = finite_element(*array->get(i), file, key + "[" + std::to_string(i) + "]");
  }
  return out;
}

}  // namespace

std::vector<std::array<double, 3>> TableReader::point_array(std::string_view key,
                                                            std::vector<int>* lines) {
  const toml::node& node = required_node(key, "an array of points [[x, y, z], …]");
  const toml::array* array = node.as_array();
  if (!array) fail(key, "expected an array of points [[x, y, z], …], got " + type_name(node));
  std::vector<std::array<double, 3>> points;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    points.push_back(point_of(element, file_, dotted(key) + "[" + std::to_string(i) + "]"));
    if (lines != nullptr) lines->push_back(node_line(element));
  }
  return points;
}

std::array<double, 3> TableReader::point(std::string_view key) {
  return point_of(required_node(key, "a point [x, y, z]"), file_, dotted(key));
}

std::string TableReader::string(std::string_view key) {
  const toml::node& node = required_node(key, "a string");
  auto value = node.value_exact<std::string>();
  if (!value) fail(key, "expected a string, got " + type_name(node));
  return *value;
}

std::string TableReader::string_or(std::string_view key, std::string fallback) {
  return absent(key) ? fallback : string(key);
}

std::string TableReader::choice(std::string_view key, const std::vector<std::string>& choices,
                                std::string fallback) {
  const std::string value = string_or(key, std::move(fallback));
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    fail(key, "unknown value '" + value + "'; " + suggestion(value, choices, true));
  }
  return value;
}

bool TableReader::boolean_or(std::string_view key, bool fallback) {
  if (absent(key)) return fallback;
  const toml::node& node = required_node(key, "true or false");
  auto value = node.value_exact<bool>();
  if (!value) fail(key, "expected true or false, got " + type_name(node));
  return *value;
}

std::int64_t TableReader::integer_or(std::string_view key, std::int64_t fallback) {
  if (absent(key)) return fallback;
  const toml::node& node = required_node(key, "an integer");
  auto value = node.value_exact<std::int64_t>();
  if (!value) fail(key, "expected an integer, got " + type_name(node));
  return *value;
}

TableReader TableReader::table(std::string_view key) {
  const toml::node& node = required_node(key, "a table");
  const toml::table* sub = node.as_table();
  if (!sub) fail(key, "expected a table, got " + type_name(node));
  return TableReader(*sub, file_, dotted(key));
}

std::optional<TableReader> TableReader::optional_table(std::string_view key) {
  if (absent(key)) return std::nullopt;
  return table(key);
}

std::vector<std::string> TableReader::unread_keys() const {
  std::vector<std::pair<int, std::string>> unread;
  for (const auto& [key, node] : *table_) {
    std::string name(key.str());
    if (std::find(known_.begin(), known_.end(), name) == known_.end()) {
      unread.emplace_back(node_line(node), std::move(name));
    }
  }
  // File order, so that the first complaint is about the first offending line.
  std::stable_sort(unread.begin(), unread.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> names;
  names.reserve(unread.size());
  for (auto& entry : unread) names.push_back(std::move(entry.second));
  return names;
}

void TableReader::finish() const {
  const std::vector<std::string> unread = unread_keys();
  if (unread.empty()) return;
  const std::string& name = unread.front();
  std::vector<std::string> valid = known_;
  for (const std::string& key : expected_) {
    if (std::find(valid.begin(), valid.end(), key) == valid.end()) valid.push_back(key);
  }
  throw InputError(
      file_, line_of(name), dotted(name),
      "unknown key" +
          (prefix_.empty() ? std::string(" at the top level") : " in table [" + prefix_ + "]") +
          "; " + suggestion(name, valid));
}

}  // namespace auvsim::detail

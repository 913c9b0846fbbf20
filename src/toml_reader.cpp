#include "toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "auvsim/error.hpp"
#include "auvsim/util.hpp"

namespace auvsim::detail {

namespace {
std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}
int node_line(const toml::node& node) { return static_cast<int>(node.source().begin.line); }
}  // namespace

toml::table parse_toml_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError(path, 0, "", "file not found");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path, 0, "", "is a directory, expected a TOML file");
  }
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& error) {
    throw InputError(path, static_cast<int>(error.source().begin.line), "",
                     "TOML syntax error: " + std::string(error.description()));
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

const toml::node& TableReader::required_node(std::string_view key) {
  known_.emplace_back(key);
  const toml::node* node = table_->get(key);
  if (!node) {
    throw InputError(
        file_, line(), dotted(key),
        "missing required key" + (prefix_.empty() ? std::string() : " in table [" + prefix_ + "]"));
  }
  return *node;
}

double TableReader::number(std::string_view key) {
  const toml::node& node = required_node(key);
  double value = 0;
  if (auto integer = node.value_exact<std::int64_t>()) {
    value = static_cast<double>(*integer);
  } else if (auto floating = node.value_exact<double>()) {
    value = *floating;
  } else {
    fail(key, "expected a number, got " + type_name(node));
  }
  if (!std::isfinite(value)) fail(key, "must be a finite number, got " + std::to_string(value));
  return value;
}

double TableReader::number_or(std::string_view key, double fallback) {
  if (!has(key)) {
    known_.emplace_back(key);
    return fallback;
  }
  return number(key);
}

double TableReader::positive(std::string_view key) {
  const double value = number(key);
  if (!(value > 0)) fail(key, "must be > 0, got " + std::to_string(value));
  return value;
}

double TableReader::positive_or(std::string_view key, double fallback) {
  if (!has(key)) {
    known_.emplace_back(key);
    return fallback;
  }
  return positive(key);
}

std::vector<double> TableReader::number_array(std::string_view key) {
  const toml::node& node = required_node(key);
  const toml::array* array = node.as_array();
  if (!array) fail(key, "expected an array of numbers, got " + type_name(node));
  std::vector<double> values;
  values.reserve(array->size());
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    double value = 0;
    if (auto integer = element.value_exact<std::int64_t>()) {
      value = static_cast<double>(*integer);
    } else if (auto floating = element.value_exact<double>()) {
      value = *floating;
    } else {
      throw InputError(file_, node_line(element), dotted(key) + "[" + std::to_string(i) + "]",
                       "expected a number, got " + type_name(element));
    }
    if (!std::isfinite(value)) {
      throw InputError(file_, node_line(element), dotted(key) + "[" + std::to_string(i) + "]",
                       "must be a finite number");
    }
    values.push_back(value);
  }
  return values;
}

std::string TableReader::string(std::string_view key) {
  const toml::node& node = required_node(key);
  auto value = node.value_exact<std::string>();
  if (!value) fail(key, "expected a string, got " + type_name(node));
  return *value;
}

std::string TableReader::string_or(std::string_view key, std::string fallback) {
  if (!has(key)) {
    known_.emplace_back(key);
    return fallback;
  }
  return string(key);
}

std::string TableReader::choice(std::string_view key, const std::vector<std::string>& choices,
                                std::string fallback) {
  const std::string value = string_or(key, std::move(fallback));
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    fail(key, "unknown value '" + value + "'; " + suggestion_text(value, choices));
  }
  return value;
}

bool TableReader::boolean_or(std::string_view key, bool fallback) {
  if (!has(key)) {
    known_.emplace_back(key);
    return fallback;
  }
  const toml::node& node = required_node(key);
  auto value = node.value_exact<bool>();
  if (!value) fail(key, "expected true or false, got " + type_name(node));
  return *value;
}

std::int64_t TableReader::integer_or(std::string_view key, std::int64_t fallback) {
  if (!has(key)) {
    known_.emplace_back(key);
    return fallback;
  }
  const toml::node& node = required_node(key);
  auto value = node.value_exact<std::int64_t>();
  if (!value) fail(key, "expected an integer, got " + type_name(node));
  return *value;
}

TableReader TableReader::table(std::string_view key) {
  const toml::node& node = required_node(key);
  const toml::table* sub = node.as_table();
  if (!sub) fail(key, "expected a table, got " + type_name(node));
  return TableReader(*sub, file_, dotted(key));
}

std::optional<TableReader> TableReader::optional_table(std::string_view key) {
  if (!has(key)) {
    known_.emplace_back(key);
    return std::nullopt;
  }
  return table(key);
}

std::vector<std::string> TableReader::unread_keys() const {
  std::vector<std::string> unread;
  for (const auto& [key, node] : *table_) {
    const std::string name(key.str());
    if (std::find(known_.begin(), known_.end(), name) == known_.end()) unread.push_back(name);
  }
  return unread;
}

void TableReader::finish() const {
  for (const auto& [key, node] : *table_) {
    const std::string name(key.str());
    if (std::find(known_.begin(), known_.end(), name) == known_.end()) {
      throw InputError(file_, node_line(node), dotted(name),
                       "unknown key; " + suggestion_text(name, known_));
    }
  }
}

}  // namespace auvsim::detail

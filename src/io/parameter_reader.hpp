// Reading a parameter struct from a TOML table through its parameters() table (internal).
// Every key of the table must name a parameter (else a "did you mean"); numbers for real
// parameters (degrees where the name ends in _deg), strings for choices. The struct's own
// validate() runs afterwards and its error is reported at the line of the offending key.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "auvsim/core/parameter_block.hpp"
#include "auvsim/core/parameters.hpp"
#include "auvsim/core/text.hpp"
#include "toml_reader.hpp"

namespace auvsim::detail {

/// The value the table writes for parameter `p` (present in the table): a number, or for a
/// choice the index of its name (a string, with a "did you mean" for a misspelt one).
template <class P>
double read_parameter_value(TableReader& table, const Parameter<P>& p) {
  const std::string key(p.name);
  if (!p.is_choice()) return table.number(key);
  const std::vector<std::string> choices(p.choices.begin(), p.choices.end());
  const toml::node* node = table.node().get(key);
  if (node != nullptr && !node->is_string()) {
    table.fail(key, "expected one of the names " + join(choices) + " (a string)");
  }
  const std::string value = table.choice(key, choices, choices.front());
  return static_cast<double>(std::find(choices.begin(), choices.end(), value) - choices.begin());
}

/// Sets every parameter the table writes; `required` names those that must be present.
/// Does not call finish() (the caller may allow other keys first) nor validate().
template <class P>
void read_parameter_values(TableReader& table, P& object,
                           const std::vector<std::string>& required = {}) {
  std::vector<std::string> names = parameter_names<P>();
  table.expect(names);
  for (const std::string& name : required) {
    if (!table.has(name)) (void)table.number(name);  // throws "missing required key"
  }
  for (const Parameter<P>& p : P::parameters()) {
    const std::string key(p.name);
    if (!table.has(key)) {
      table.allow(key);
      continue;
    }
    p.set(object, read_parameter_value(table, p));
  }
}

/// read_parameter_values, then finish() (unknown keys) and validate() (ranges, relations).
template <class P>
void read_parameters(TableReader& table, P& object, const std::vector<std::string>& required = {}) {
  read_parameter_values(table, object, required);
  table.finish();
  if (auto error = object.validate()) table.fail(*error);
}

/// The value the table writes for `p` of a parameter block (present in the table), as
/// read_parameter_value.
inline double read_block_value(TableReader& table, const BlockParameter& p) {
  if (!p.is_choice()) return table.number(p.name);
  const toml::node* node = table.node().get(p.name);
  if (node != nullptr && !node->is_string()) {
    table.fail(p.name, "expected one of the names " + join(p.choices) + " (a string)");
  }
  const std::string value = table.choice(p.name, p.choices, p.choices.front());
  return static_cast<double>(std::find(p.choices.begin(), p.choices.end(), value) -
                             p.choices.begin());
}

/// Sets every parameter of `kind` the table writes into `values`, then finish() (unknown keys)
/// and the kind's validation, reported at the line of the offending key.
inline void read_block(TableReader& table, const BlockKind& kind, std::any& values) {
  table.expect(kind.names());
  for (const BlockParameter& p : kind.parameters) {
    if (!table.has(p.name)) {
      table.allow(p.name);
      continue;
    }
    p.set(values, read_block_value(table, p));
  }
  table.finish();
  if (auto error = kind.validate(values)) table.fail(*error);
}

}  // namespace auvsim::detail

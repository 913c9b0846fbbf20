// A parameter set whose type is known only at run time: the gains of a controller family or
// the parameters of a guidance law registered by name (control/family_registry.hpp,
// guidance/guidance_registry.hpp). A BlockKind describes one such set — its parameter table
// (name, unit, meaning, valid range, as core/parameters.hpp's Parameter), its defaults and its
// validation — and the values travel as a std::any the kind reads and writes. Two ways in:
//   * block_kind_of<P>()       a parameter struct P with a parameters() table (the built-in
//                              families' gains): the values are a P;
//   * number_block_kind(specs) plain numbers declared where the law is registered (a family
//                              or law defined in a test, or in Python): the values are a
//                              NumberBlock, one double per spec.
// Both go through the same table, so files, JSON, run --set, campaigns and Python see no
// difference.
#pragma once

#include <any>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/core/parameters.hpp"
#include "auvsim/core/text.hpp"

namespace auvsim {

/// One parameter of a BlockKind (as Parameter<P>, with the struct erased).
struct BlockParameter {
  std::string name;         ///< as in files, JSON and keyword arguments
  std::string unit;         ///< of the written value ("-" for none)
  std::string description;  ///< one line
  Range range;              ///< of the written value; ignored for choices
  double default_value = 0;
  std::vector<std::string> choices;  ///< for an enum: its names; the value is the index
  bool nan_means_derived = false;
  std::function<double(const std::any&)> get;
  std::function<void(std::any&, double)> set;

  bool is_choice() const { return !choices.empty(); }
};

/// What a parameter set of one kind holds and how it is checked.
struct BlockKind {
  std::vector<BlockParameter> parameters;
  std::any defaults;
  /// Ranges, then relations between fields; the key of an error is a parameter's name.
  std::function<std::optional<ParameterError>(const std::any&)> validate;

  const BlockParameter* find(std::string_view name) const { return find_by_name(parameters, name); }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const BlockParameter& p : parameters) out.push_back(p.name);
    return out;
  }
  /// Sets a parameter by name (a choice by its index); throws InvalidParameterError for an
  /// unknown name (with a suggestion) or an index that names no choice. Not range-checked.
  void set(std::any& values, std::string_view name, double value) const {
    const BlockParameter* p = find(name);
    if (p == nullptr) {
      throw InvalidParameterError(
          {std::string(name), "unknown parameter; " + suggestion(name, names())});
    }
    if (p->is_choice() && !(value >= 0 && value < static_cast<double>(p->choices.size()) &&
                            value == std::floor(value))) {
      throw InvalidParameterError(
          {std::string(name), "must be the index of one of " + join(p->choices)});
    }
    p->set(values, value);
  }
};

/// The kind of a parameter struct P (P::parameters(), P{} as defaults, P::validate()).
template <class P>
BlockKind block_kind_of() {
  BlockKind kind;
  const P defaults{};
  for (const Parameter<P>& p : P::parameters()) {
    const Parameter<P>* entry = &p;  // the tables are static arrays: the pointer stays valid
    BlockParameter b;
    b.name = std::string(p.name);
    b.unit = std::string(p.unit);
    b.description = std::string(p.description);
    b.range = p.range;
    b.default_value = p.get(defaults);
    b.choices.assign(p.choices.begin(), p.choices.end());
    b.nan_means_derived = p.nan_means_derived;
    b.get = [entry](const std::any& values) { return entry->get(std::any_cast<const P&>(values)); };
    b.set = [entry](std::any& values, double v) { entry->set(std::any_cast<P&>(values), v); };
    kind.parameters.push_back(std::move(b));
  }
  kind.defaults = defaults;
  kind.validate = [](const std::any& values) { return std::any_cast<const P&>(values).validate(); };
  return kind;
}

/// The values of a number block: one per spec, in the order declared.
struct NumberBlock {
  std::vector<double> values;
};

/// One number of a number block.
struct NumberSpec {
  std::string name;  ///< a lower-case identifier; "_deg" at the end does not convert: the law
                     ///< reads the value as written
  std::string unit;
  std::string description;
  Range range;
  double default_value = 0;
};

/// The kind of a set of plain numbers, validated by their ranges. Throws std::invalid_argument
/// for a name given twice, an empty name, or a default outside its range.
BlockKind number_block_kind(const std::vector<NumberSpec>& specs);

/// The value of `name` in a number block of `kind` (for a law's factory); throws
/// InvalidParameterError for a name the kind does not have.
double number_block_value(const BlockKind& kind, const std::any& values, std::string_view name);

}  // namespace auvsim

namespace auvsim {

/// Parameter sets by name — the gains of every family on an axis, the parameters of every
/// guidance law — each of the kind its catalog gives for the name. A set never written reads
/// as its kind's defaults, so a scenario holds values for every registered name (also those
/// registered after it was made) and switching between names keeps what was set.
class NamedBlocks {
 public:
  struct Catalog {
    const char* what;  ///< what a name names, for messages ("heading controller family")
    const BlockKind* (*find)(std::string_view name);  ///< nullptr: no such name
    std::vector<std::string> (*names)();              ///< the valid names, for messages
  };
  explicit NamedBlocks(const Catalog& catalog) : catalog_(&catalog) {}

  /// The values of `name`; throws InvalidParameterError (key `name`) for a name the catalog
  /// does not have, naming the valid ones.
  const std::any& at(std::string_view name) const;
  std::any& at(std::string_view name);
  /// The kind of `name` (throws as at()).
  const BlockKind& kind(std::string_view name) const;
  /// Every name of the catalog with its values, in the catalog's order; the first problem
  /// of any, with its key prefixed by "<name>.".
  std::optional<ParameterError> validate() const;
  const Catalog& catalog() const { return *catalog_; }

 private:
  const Catalog* catalog_;
  std::map<std::string, std::any, std::less<>> written_;
};

/// Bumped by every registration of a family or a law: what lists registered names (the
/// scenario parameter registry) rebuilds itself when it moves.
std::uint64_t registration_generation();
void note_registration();

/// The list `make()` builds, built again when a registration has happened since: what lists
/// registered names calls this. The lists built before stay alive, so references into them
/// remain valid (they miss only what was registered after them).
template <class T, std::vector<T> (*Make)()>
const std::vector<T>& list_of_registered() {
  static std::mutex mutex;
  static std::deque<std::vector<T>> built;
  static std::uint64_t built_generation = 0;
  std::lock_guard lock(mutex);
  const std::uint64_t generation = registration_generation();
  if (built.empty() || generation != built_generation) {
    built.push_back(Make());
    built_generation = generation;
  }
  return built.back();
}

}  // namespace auvsim

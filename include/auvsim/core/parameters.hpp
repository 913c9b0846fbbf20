// Parameters as data. A parameter struct (gains, coefficients, fin data) declares each of its
// fields once, in a table of Parameter entries: name, unit, description, valid range, and how
// to read and write the field. From that one table come
//   * validation without files (check_ranges, used by each struct's validate(), Ceres-style),
//   * reading files (the io layer walks the table; it adds the file, line and key to errors),
//   * JSON output and set/get by name (io, the command line, later Python keyword arguments),
//   * a flat vector of the real-valued fields for optimisers (to_vector / from_vector).
//
// A struct P takes part by providing
//   static std::span<const Parameter<P>> parameters();
//   std::optional<ParameterError> validate() const;   // ranges, then relations between fields
#pragma once

#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"

namespace auvsim {

/// What is wrong with a parameter set: the parameter's name (as in its table, possibly with a
/// prefix such as "inner_") and a message that says what would be valid. No file, no line.
struct ParameterError {
  std::string key;
  std::string message;
};

/// Thrown by constructors handed an invalid parameter set (code that builds parameters by hand;
/// the file loaders check first and report the file and line instead).
class InvalidParameterError : public std::invalid_argument {
 public:
  explicit InvalidParameterError(ParameterError error)
      : std::invalid_argument("parameter '" + error.key + "': " + error.message),
        error_(std::move(error)) {}
  const ParameterError& error() const { return error_; }

 private:
  ParameterError error_;
};

/// The error, if any, with `prefix` put before its key: how a parameter set nested in another
/// reports the full key ("hydro." + "X_udot", "bismc." + "k1").
inline std::optional<ParameterError> with_key_prefix(std::optional<ParameterError> error,
                                                     std::string_view prefix) {
  if (error) error->key.insert(0, prefix);
  return error;
}

/// Throws InvalidParameterError if `error` holds one.
inline void throw_if_invalid(const std::optional<ParameterError>& error) {
  if (error) throw InvalidParameterError(*error);
}

/// The valid values of a real parameter: lo < x (open) or lo ≤ x (closed), likewise for hi.
struct Range {
  enum class Bound { none, open, closed };
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  Bound lo_bound = Bound::none;
  Bound hi_bound = Bound::none;

  static constexpr Range any() { return {}; }
  static constexpr Range positive() { return {0, kInf, Bound::open, Bound::none}; }
  static constexpr Range non_negative() { return {0, kInf, Bound::closed, Bound::none}; }
  static constexpr Range open(double lo, double hi) { return {lo, hi, Bound::open, Bound::open}; }
  static constexpr Range closed(double lo, double hi) {
    return {lo, hi, Bound::closed, Bound::closed};
  }

  bool contains(double x) const {
    if (lo_bound == Bound::open && !(x > lo)) return false;
    if (lo_bound == Bound::closed && !(x >= lo)) return false;
    if (hi_bound == Bound::open && !(x < hi)) return false;
    if (hi_bound == Bound::closed && !(x <= hi)) return false;
    return true;
  }
  /// "a finite number > 0", "a finite number in (0, 90)", ...
  std::string describe() const {
    if (lo_bound == Bound::none && hi_bound == Bound::none) return "a finite number";
    if (hi_bound == Bound::none) {
      return "a finite number " + std::string(lo_bound == Bound::open ? "> " : "≥ ") +
             number_text(lo);
    }
    if (lo_bound == Bound::none) {
      return "a finite number " + std::string(hi_bound == Bound::open ? "< " : "≤ ") +
             number_text(hi);
    }
    return "a finite number in " + std::string(lo_bound == Bound::open ? "(" : "[") +
           number_text(lo) + ", " + number_text(hi) + (hi_bound == Bound::open ? ")" : "]");
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

/// How a file value maps to the stored value.
enum class Conversion {
  none,     ///< stored as written
  degrees,  ///< written in degrees (the name ends in _deg), stored in radians
};

/// One field of a parameter struct P.
template <class P>
struct Parameter {
  std::string_view name;         ///< as in files, JSON and keyword arguments
  std::string_view unit;         ///< of the written value ("-" for none)
  std::string_view description;  ///< one line
  Range range;                   ///< of the written value; ignored for choices
  double (*get)(const P&);       ///< the written value (degrees for Conversion::degrees)
  void (*set)(P&, double);
  /// For an enum: the names of its values, in the order of their integer values; get/set
  /// then read and write the index. Empty for a real parameter.
  std::span<const std::string_view> choices = {};
  /// NaN is valid and means "derived from the other fields" (documented in the description).
  bool nan_means_derived = false;

  bool is_choice() const { return !choices.empty(); }
};

namespace parameter_detail {
template <class T>
struct member_traits;
template <class C, class T>
struct member_traits<T C::*> {
  using object = C;
  using value = T;
};
}  // namespace parameter_detail

/// A real parameter bound to the member `Member` (a double).
template <auto Member>
constexpr auto real_parameter(std::string_view name, std::string_view unit, Range range,
                              std::string_view description,
                              Conversion conversion = Conversion::none) {
  using P = typename parameter_detail::member_traits<decltype(Member)>::object;
  Parameter<P> p{name, unit, description, range, nullptr, nullptr};
  if (conversion == Conversion::degrees) {
    p.get = [](const P& object) { return rad_to_deg(object.*Member); };
    p.set = [](P& object, double value) { object.*Member = deg_to_rad(value); };
  } else {
    p.get = [](const P& object) { return static_cast<double>(object.*Member); };
    p.set = [](P& object, double value) { object.*Member = value; };
  }
  return p;
}

/// A real parameter for which NaN means "derived" (say how in the description).
template <auto Member>
constexpr auto derivable_parameter(std::string_view name, std::string_view unit, Range range,
                                   std::string_view description) {
  auto p = real_parameter<Member>(name, unit, range, description);
  p.nan_means_derived = true;
  return p;
}

/// An enum parameter bound to the member `Member`; `names` lists its values in order.
template <auto Member>
constexpr auto choice_parameter(std::string_view name, std::span<const std::string_view> names,
                                std::string_view description) {
  using P = typename parameter_detail::member_traits<decltype(Member)>::object;
  using E = typename parameter_detail::member_traits<decltype(Member)>::value;
  Parameter<P> p{name, "-", description, Range::any(), nullptr, nullptr, names};
  p.get = [](const P& object) { return static_cast<double>(static_cast<int>(object.*Member)); };
  p.set = [](P& object, double value) { object.*Member = static_cast<E>(static_cast<int>(value)); };
  return p;
}

/// The element of `entries` (anything with a `name`) called `name`, or nullptr: how every
/// table, registry and list of this project is looked up.
template <class Range>
auto find_by_name(const Range& entries, std::string_view name) -> decltype(&*std::begin(entries)) {
  for (const auto& entry : entries) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

/// The table entry called `name`, or nullptr.
template <class P>
const Parameter<P>* find_parameter(std::string_view name) {
  return find_by_name(P::parameters(), name);
}

/// Every parameter name of P, in table order.
template <class P>
std::vector<std::string> parameter_names() {
  std::vector<std::string> names;
  for (const Parameter<P>& p : P::parameters()) names.emplace_back(p.name);
  return names;
}

/// The first field outside its range (a choice outside its names), if any. `prefix` is put
/// before the key of the error (for parameter sets nested in others).
template <class P>
std::optional<ParameterError> check_ranges(const P& object, std::string_view prefix = "") {
  for (const Parameter<P>& p : P::parameters()) {
    const double value = p.get(object);
    const std::string key = std::string(prefix) + std::string(p.name);
    if (p.is_choice()) {
      const double count = static_cast<double>(p.choices.size());
      if (!(value >= 0 && value < count) || value != std::floor(value)) {
        return ParameterError{key, "must be one of " + join({p.choices.begin(), p.choices.end()})};
      }
      continue;
    }
    if (p.nan_means_derived && std::isnan(value)) continue;
    if (!std::isfinite(value) || !p.range.contains(value)) {
      // Built by append: GCC 12 warns falsely (-Wrestrict) on `" " + std::string(...)`.
      std::string message = "must be ";
      message.append(p.range.describe());
      if (p.unit != "-") message.append(" ").append(p.unit);
      message.append(" (got ").append(number_text(value)).append(")");
      return ParameterError{key, message};
    }
  }
  return std::nullopt;
}

/// Sets a parameter by name (a choice by the index of its name). Throws InvalidParameterError
/// for an unknown name, with a suggestion, and for a choice index that names no value. A real
/// value is not range-checked: call validate().
template <class P>
void set_parameter(P& object, std::string_view name, double value) {
  const Parameter<P>* p = find_parameter<P>(name);
  if (p == nullptr) {
    throw InvalidParameterError(
        {std::string(name), "unknown parameter; " + suggestion(name, parameter_names<P>())});
  }
  if (p->is_choice() && !(value >= 0 && value < static_cast<double>(p->choices.size()) &&
                          value == std::floor(value))) {
    throw InvalidParameterError(
        {std::string(name),
         "must be the index of one of " + join({p->choices.begin(), p->choices.end()})});
  }
  p->set(object, value);
}

/// Reads a parameter by name; throws InvalidParameterError for an unknown name.
template <class P>
double get_parameter(const P& object, std::string_view name) {
  const Parameter<P>* p = find_parameter<P>(name);
  if (p == nullptr) {
    throw InvalidParameterError(
        {std::string(name), "unknown parameter; " + suggestion(name, parameter_names<P>())});
  }
  return p->get(object);
}

/// The real-valued fields as a flat vector, in table order (choices left out), for optimisers.
template <class P>
std::vector<double> to_vector(const P& object) {
  std::vector<double> out;
  for (const Parameter<P>& p : P::parameters()) {
    if (!p.is_choice()) out.push_back(p.get(object));
  }
  return out;
}

/// The inverse of to_vector. Throws std::invalid_argument for a vector of the wrong length
/// (and then leaves the object as it was).
template <class P>
void from_vector(P& object, std::span<const double> values) {
  const std::size_t expected = to_vector(object).size();
  if (values.size() != expected) {  // checked first: a refused vector changes nothing
    throw std::invalid_argument("from_vector: expected " + std::to_string(expected) +
                                " values, got " + std::to_string(values.size()));
  }
  std::size_t i = 0;
  for (const Parameter<P>& p : P::parameters()) {
    if (!p.is_choice()) p.set(object, values[i++]);
  }
}

}  // namespace auvsim

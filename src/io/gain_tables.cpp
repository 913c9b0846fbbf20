#include "gain_tables.hpp"

#include <algorithm>

#include "auvsim/control/families.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/text.hpp"
#include "parameter_reader.hpp"

namespace auvsim {

namespace {

template <class Gains>
void read_family(detail::TableReader& family, GainTable& out) {
  const std::vector<std::string> names = parameter_names<Gains>();
  for (const std::string& key : family.unread_keys()) {
    const Parameter<Gains>* p = find_parameter<Gains>(key);
    if (p == nullptr) {
      family.fail(key, "unknown gain for controller type '" + std::string(to_string(out.family)) +
                           "'; " + suggestion(key, names));
    }
    double value = 0;
    if (p->is_choice()) {
      const std::vector<std::string> choices(p->choices.begin(), p->choices.end());
      const toml::node* node = family.node().get(key);
      if (node != nullptr && !node->is_string()) {
        family.fail(key, "expected one of the names " + join(choices) + " (a string)");
      }
      const std::string name = family.choice(key, choices, choices.front());
      value =
          static_cast<double>(std::find(choices.begin(), choices.end(), name) - choices.begin());
    } else {
      value = family.number(key);
    }
    out.gains.push_back({key, value, family.line_of(key)});
  }
  family.finish();
}

template <class Gains>
void apply_to(const GainTable& table, Gains& gains) {
  for (const GainOverride& gain : table.gains) set_parameter(gains, gain.key, gain.value);
}

template <class Gains>
void validate_family(const GainTable& table, const Gains& gains) {
  const auto error = gains.validate();
  if (!error) return;
  int line = table.line;
  for (const GainOverride& gain : table.gains) {
    if (gain.key == error->key && gain.line > 0) line = gain.line;
  }
  throw InputError(table.file, line, table.table + "." + error->key, error->message);
}

template <template <class> class Axis, class GainSet>
void apply_all(const std::vector<GainTable>& tables, GainSet& set) {
  for (const GainTable& table : tables) {
    for_each_controller_family([&](auto family) {
      using F = decltype(family);
      if (table.family != F::type) return;
      auto& gains = set.*Axis<F>::gains;
      apply_to(table, gains);
      validate_family(table, gains);
    });
  }
}

}  // namespace

void apply_gain_tables(const std::vector<GainTable>& tables, HeadingGainSet& gains) {
  apply_all<HeadingAxis>(tables, gains);
}
void apply_gain_tables(const std::vector<GainTable>& tables, DepthGainSet& gains) {
  apply_all<DepthAxis>(tables, gains);
}

namespace detail {

std::vector<GainTable> read_gain_tables(TableReader& axis, const std::string& axis_name) {
  std::vector<GainTable> tables;
  auto gains = axis.optional_table("gains");
  if (!gains) return tables;
  const bool heading = axis_name == "heading";
  // Gains only make sense for the families with a control law.
  const std::vector<std::string>& families = controller_family_names();
  for (const std::string& type : gains->unread_keys()) {
    if (std::find(families.begin(), families.end(), type) == families.end()) {
      gains->fail(type, "unknown controller family '" + type + "' for a gain table; " +
                            suggestion(type, families, true));
    }
    TableReader family = gains->table(type);
    GainTable table;
    table.family = *parse_controller_type(type);
    table.file = axis.file();
    table.table = axis_name + ".gains." + type;
    table.line = family.line();
    for_each_controller_family([&](auto registered) {
      using F = decltype(registered);
      if (table.family != F::type) return;
      heading ? read_family<typename HeadingAxis<F>::Gains>(family, table)
              : read_family<typename DepthAxis<F>::Gains>(family, table);
    });
    tables.push_back(std::move(table));
  }
  gains->finish();
  return tables;
}

}  // namespace detail
}  // namespace auvsim

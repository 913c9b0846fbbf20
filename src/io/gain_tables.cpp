#include "gain_tables.hpp"

#include <algorithm>

#include "auvsim/control/family_registry.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/text.hpp"
#include "parameter_reader.hpp"

namespace auvsim {

namespace {

void read_family(detail::TableReader& family, const BlockKind& kind, GainTable& out) {
  const std::vector<std::string> names = kind.names();
  for (const std::string& key : family.unread_keys()) {
    const BlockParameter* p = kind.find(key);
    if (p == nullptr) {
      family.fail(key, "unknown gain for controller type '" + std::string(to_string(out.family)) +
                           "'; " + suggestion(key, names));
    }
    const double value = detail::read_block_value(family, *p);
    out.gains.push_back({key, value, family.line_of(key)});
  }
  family.finish();
}

void validate_family(const GainTable& table, const BlockKind& kind, const std::any& gains) {
  const auto error = kind.validate(gains);
  if (!error) return;
  int line = table.line;
  for (const GainOverride& gain : table.gains) {
    if (gain.key == error->key && gain.line > 0) line = gain.line;
  }
  throw InputError(table.file, line, table.table + "." + error->key, error->message);
}

template <class GainSet>
void apply_all(const std::vector<GainTable>& tables, GainSet& set) {
  for (const GainTable& table : tables) {
    const std::string family(table.family.name());
    const BlockKind& kind = set.kind(family);
    std::any& gains = set.of(family);
    for (const GainOverride& gain : table.gains) kind.set(gains, gain.key, gain.value);
    validate_family(table, kind, gains);
  }
}

}  // namespace

void apply_gain_tables(const std::vector<GainTable>& tables, HeadingGainSet& gains) {
  apply_all(tables, gains);
}
void apply_gain_tables(const std::vector<GainTable>& tables, DepthGainSet& gains) {
  apply_all(tables, gains);
}

namespace detail {

std::vector<GainTable> read_gain_tables(TableReader& axis, ControlAxis which,
                                        const std::string& axis_name) {
  std::vector<GainTable> tables;
  auto gains = axis.optional_table("gains");
  if (!gains) return tables;
  // Gains only make sense for the families with a control law on this axis.
  const std::vector<std::string> families = controller_family_names(which);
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
    read_family(family, *find_controller_family(type)->gains(which), table);
    tables.push_back(std::move(table));
  }
  gains->finish();
  return tables;
}

}  // namespace detail
}  // namespace auvsim

#include "auvsim/core/parameter_block.hpp"

#include <atomic>
#include <stdexcept>

namespace auvsim {

BlockKind number_block_kind(const std::vector<NumberSpec>& specs) {
  BlockKind kind;
  NumberBlock defaults;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const NumberSpec& spec = specs[i];
    if (spec.name.empty()) throw std::invalid_argument("a parameter needs a name");
    for (std::size_t j = 0; j < i; ++j) {
      if (specs[j].name == spec.name) {
        throw std::invalid_argument("parameter '" + spec.name + "' is declared twice");
      }
    }
    if (!std::isfinite(spec.default_value) || !spec.range.contains(spec.default_value)) {
      throw std::invalid_argument("parameter '" + spec.name + "': the default " +
                                  number_text(spec.default_value) + " is not " +
                                  spec.range.describe());
    }
    BlockParameter p;
    p.name = spec.name;
    p.unit = spec.unit.empty() ? "-" : spec.unit;
    p.description = spec.description;
    p.range = spec.range;
    p.default_value = spec.default_value;
    p.get = [i](const std::any& values) {
      return std::any_cast<const NumberBlock&>(values).values[i];
    };
    p.set = [i](std::any& values, double v) { std::any_cast<NumberBlock&>(values).values[i] = v; };
    kind.parameters.push_back(std::move(p));
    defaults.values.push_back(spec.default_value);
  }
  kind.defaults = defaults;
  // Ranges only: a block of numbers declares no relations between them.
  kind.validate = [parameters =
                       kind.parameters](const std::any& values) -> std::optional<ParameterError> {
    for (const BlockParameter& p : parameters) {
      const double value = p.get(values);
      if (!std::isfinite(value) || !p.range.contains(value)) {
        std::string message = "must be ";
        message.append(p.range.describe());
        if (p.unit != "-") message.append(" ").append(p.unit);
        message.append(" (got ").append(number_text(value)).append(")");
        return ParameterError{p.name, message};
      }
    }
    return std::nullopt;
  };
  return kind;
}

double number_block_value(const BlockKind& kind, const std::any& values, std::string_view name) {
  const BlockParameter* p = kind.find(name);
  if (p == nullptr) {
    throw InvalidParameterError(
        {std::string(name), "unknown parameter; " + suggestion(name, kind.names())});
  }
  return p->get(values);
}

}  // namespace auvsim

namespace auvsim {

const BlockKind& NamedBlocks::kind(std::string_view name) const {
  const BlockKind* kind = catalog_->find(name);
  if (kind == nullptr) {
    throw InvalidParameterError({std::string(name), "no " + std::string(catalog_->what) +
                                                        " of that name; " +
                                                        suggestion(name, catalog_->names(), true)});
  }
  return *kind;
}

const std::any& NamedBlocks::at(std::string_view name) const {
  const BlockKind& k = kind(name);
  const auto it = written_.find(name);
  return it == written_.end() ? k.defaults : it->second;
}

std::any& NamedBlocks::at(std::string_view name) {
  const BlockKind& k = kind(name);
  auto it = written_.find(name);
  if (it == written_.end()) it = written_.emplace(std::string(name), k.defaults).first;
  return it->second;
}

std::optional<ParameterError> NamedBlocks::validate() const {
  for (const std::string& name : catalog_->names()) {
    const BlockKind& k = kind(name);
    if (auto error = with_key_prefix(k.validate(at(name)), name + ".")) return error;
  }
  return std::nullopt;
}

namespace {
std::atomic<std::uint64_t> generation{0};
}

std::uint64_t registration_generation() { return generation.load(); }
void note_registration() { ++generation; }

}  // namespace auvsim

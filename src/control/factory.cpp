#include "auvsim/control/factory.hpp"

#include <stdexcept>

#include "auvsim/control/family_registry.hpp"
#include "auvsim/core/text.hpp"

namespace auvsim {

std::vector<std::string> controller_type_names(ControlAxis axis) {
  std::vector<std::string> names{"none", "fixed"};
  for (const std::string& family : controller_family_names(axis)) names.push_back(family);
  return names;
}

std::vector<std::string> controller_family_names(ControlAxis axis) {
  std::vector<std::string> out;
  for (const ControllerFamily* f : controller_families()) {
    if (f->gains(axis) != nullptr) out.push_back(f->name);
  }
  return out;
}

std::vector<std::string> controller_family_names() {
  std::vector<std::string> out;
  for (const ControllerFamily* f : controller_families()) {
    if (f->heading && f->depth) out.push_back(f->name);
  }
  return out;
}

std::optional<ControllerType> parse_controller_type(std::string_view name) {
  if (name == "none") return ControllerType::none;
  if (name == "fixed") return ControllerType::fixed;
  // The view refers to the registry's own copy of the name, which lives as long as the program.
  if (const ControllerFamily* f = find_controller_family(name)) return ControllerType(f->name);
  return std::nullopt;
}

namespace {

template <ControlAxis Axis>
const BlockKind* axis_gains(std::string_view family) {
  const ControllerFamily* f = find_controller_family(family);
  return f == nullptr ? nullptr : f->gains(Axis);
}

template <ControlAxis Axis>
std::vector<std::string> axis_families() {
  return controller_family_names(Axis);
}

template <ControlAxis Axis>
const NamedBlocks::Catalog& gain_catalog() {
  static const NamedBlocks::Catalog catalog{
      Axis == ControlAxis::heading ? "heading controller family" : "depth controller family",
      &axis_gains<Axis>, &axis_families<Axis>};
  return catalog;
}

/// The law of the configured family on one axis, or nullptr for none and fixed.
template <ControlAxis Axis, class Law, class Config>
std::unique_ptr<Law> make_law(const Config& config, const Vehicle& vehicle) {
  if (!config.type.is_family()) return nullptr;
  const ControllerFamily* f = find_controller_family(config.type.name());
  if constexpr (Axis == ControlAxis::heading) {
    if (f == nullptr || !f->heading) {
      throw InvalidParameterError({"heading.controller", "no heading law of that name; " +
                                                             join(controller_type_names(Axis))});
    }
    return f->heading->make(vehicle, config.gains.of(f->name));
  } else {
    if (f == nullptr || !f->depth) {
      throw InvalidParameterError(
          {"depth.controller", "no depth law of that name; " + join(controller_type_names(Axis))});
    }
    return f->depth->make(vehicle, config.gains.of(f->name));
  }
}

}  // namespace

template <ControlAxis Axis>
AxisGainSet<Axis>::AxisGainSet() : blocks_(gain_catalog<Axis>()) {}

template <ControlAxis Axis>
std::string_view AxisGainSet<Axis>::family_with_gains(const std::type_info& type) {
  for (const ControllerFamily* f : controller_families()) {
    const BlockKind* gains = f->gains(Axis);
    if (gains != nullptr && gains->defaults.type() == type) return f->name;
  }
  throw std::invalid_argument(std::string("no registered family has gains of type ") + type.name());
}

template class AxisGainSet<ControlAxis::heading>;
template class AxisGainSet<ControlAxis::depth>;

std::unique_ptr<HeadingController> make_heading_controller(const HeadingControlConfig& config,
                                                           const Vehicle& vehicle) {
  return make_law<ControlAxis::heading, HeadingController>(config, vehicle);
}

std::unique_ptr<DepthController> make_depth_controller(const DepthControlConfig& config,
                                                       const Vehicle& vehicle) {
  return make_law<ControlAxis::depth, DepthController>(config, vehicle);
}

}  // namespace auvsim

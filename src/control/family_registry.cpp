#include "auvsim/control/family_registry.hpp"

#include <stdexcept>

#include "auvsim/control/families.hpp"
#include "auvsim/core/named_registry.hpp"

namespace auvsim {

namespace {

template <class F>
ControllerFamily builtin_family() {
  ControllerFamily family;
  family.name = F::names.name;
  family.heading = typed_law<HeadingController, typename F::HeadingLaw, typename F::HeadingGains>(
      F::names.heading_title);
  family.depth = typed_law<DepthController, typename F::DepthLaw, typename F::DepthGains>(
      F::names.depth_title);
  return family;
}

NamedRegistry<ControllerFamily>& registry() {
  static NamedRegistry<ControllerFamily>& r = *[] {
    // Never destroyed: a family may be looked up while other statics are torn down.
    auto* out = new NamedRegistry<ControllerFamily>("controller family");
    for_each_controller_family([&](auto family) { out->add(builtin_family<decltype(family)>()); });
    return out;
  }();
  return r;
}

}  // namespace

const ControllerFamily& register_controller_family(ControllerFamily family) {
  if (family.name == "none" || family.name == "fixed") {
    throw std::invalid_argument("'" + family.name +
                                "' is a controller type of its own, not a family name");
  }
  if (!family.heading && !family.depth) {
    throw std::invalid_argument("controller family '" + family.name +
                                "' registers no law (heading, depth or both)");
  }
  if ((family.heading && !family.heading->make) || (family.depth && !family.depth->make)) {
    throw std::invalid_argument("controller family '" + family.name + "': a law needs a factory");
  }
  return registry().add(std::move(family));
}

const ControllerFamily* find_controller_family(std::string_view name) {
  return registry().find(name);
}

std::vector<const ControllerFamily*> controller_families() { return registry().all(); }

}  // namespace auvsim

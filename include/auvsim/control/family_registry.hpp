// The controller families by name, registered at run time. A family is its own files (its
// laws, its gains with their parameter table) plus one call of register_controller_family;
// everything that handles controllers by family — the gain tables of scenario, profile and
// campaign files, the summary JSON, the parameters by name (run --set, Python, campaigns),
// validation, the factories (control/factory.hpp) — asks this registry, so none of them names
// a family and a family added here needs no edit elsewhere. The built-in families (bc, smc,
// bismc; control/families.hpp) are registered before any other.
//
// Registering: in C++, a static object of the family's own file is enough —
//   const bool registered = (auvsim::register_controller_family(my_family()), true);
// in Python, auvsim.register_controller_family (docs/python.md). Register before loading the
// scenarios that name the family; registering is safe from any thread, but the registry is
// meant to be filled at start-up.
#pragma once

#include <any>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/control/controller.hpp"
#include "auvsim/control/factory.hpp"
#include "auvsim/core/parameter_block.hpp"
#include "auvsim/model/vehicle.hpp"

namespace auvsim {

/// A family's law on one axis: what it is called in listings, its gains and how to build it.
template <class Law>
struct LawRegistration {
  std::string title;  ///< "BISMC heading"
  BlockKind gains;
  /// Builds the law for a vehicle from gains of `gains`' kind; throws InvalidParameterError
  /// for gains it refuses.
  std::function<std::unique_ptr<Law>(const Vehicle&, const std::any& gains)> make;
};

struct ControllerFamily {
  std::string name;  ///< as files write it: a lower-case identifier, not "none" or "fixed"
  std::optional<LawRegistration<HeadingController>> heading;
  std::optional<LawRegistration<DepthController>> depth;

  /// The gains of its law on `axis`, or nullptr where it has none.
  const BlockKind* gains(ControlAxis axis) const {
    if (axis == ControlAxis::heading) return heading ? &heading->gains : nullptr;
    return depth ? &depth->gains : nullptr;
  }
};

/// Registers a family; the returned entry lives as long as the program. Throws
/// std::invalid_argument for a name that is not a lower-case identifier, "none", "fixed" or
/// taken, and for a family with no law or a law without a factory.
const ControllerFamily& register_controller_family(ControllerFamily family);

/// The family called `name`, or nullptr.
const ControllerFamily* find_controller_family(std::string_view name);

/// Every family, in registration order (the built-in ones first).
std::vector<const ControllerFamily*> controller_families();

/// A law of a parameter struct Gains built as Law(vehicle, gains): how a family written in
/// C++ registers its law on an axis (Base: HeadingController or DepthController).
template <class Base, class Law, class Gains>
LawRegistration<Base> typed_law(std::string title) {
  return {std::move(title), block_kind_of<Gains>(),
          [](const Vehicle& vehicle, const std::any& gains) -> std::unique_ptr<Base> {
            return std::make_unique<Law>(vehicle, std::any_cast<const Gains&>(gains));
          }};
}

}  // namespace auvsim

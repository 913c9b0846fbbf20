// Which controller runs on each axis, with the gains of every family, and the factories that
// build controllers from that choice. No file formats here: io/ reads these structs.
#pragma once

#include <any>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "auvsim/control/controller.hpp"
#include "auvsim/core/parameter_block.hpp"
#include "auvsim/model/vehicle.hpp"

namespace auvsim {

/// The axis a law controls.
enum class ControlAxis { heading, depth };
/// "heading" or "depth", as files name the axis's table.
constexpr std::string_view to_string(ControlAxis axis) {
  return axis == ControlAxis::heading ? "heading" : "depth";
}

/// Which controller runs on an axis: "none" (fins held at zero), "fixed" (fins held at a fixed
/// command, the turning test) or the name of a registered controller family
/// (control/family_registry.hpp: bc, smc, bismc and any registered after them). A value
/// compared by name; ControllerType::bc etc. name the built-in families.
class ControllerType {
 public:
  constexpr ControllerType() = default;  ///< none
  static const ControllerType none, fixed, bc, smc, bismc;
  constexpr std::string_view name() const { return name_; }
  /// Not none or fixed: a family with a control law.
  constexpr bool is_family() const { return name_ != "none" && name_ != "fixed"; }
  friend constexpr bool operator==(ControllerType a, ControllerType b) {
    return a.name_ == b.name_;
  }

 private:
  constexpr explicit ControllerType(std::string_view name) : name_(name) {}
  friend std::optional<ControllerType> parse_controller_type(std::string_view name);
  std::string_view name_ = "none";  ///< a literal or a registered family's name (both stay)
};
inline constexpr ControllerType ControllerType::none{"none"};
inline constexpr ControllerType ControllerType::fixed{"fixed"};
inline constexpr ControllerType ControllerType::bc{"bc"};
inline constexpr ControllerType ControllerType::smc{"smc"};
inline constexpr ControllerType ControllerType::bismc{"bismc"};

/// The type names an axis takes, as files and the command line write them: none, fixed and
/// the families with a law on that axis, in registration order.
std::vector<std::string> controller_type_names(ControlAxis axis);
/// The families with a law on `axis` (the ones its gain tables may name).
std::vector<std::string> controller_family_names(ControlAxis axis);
/// The families with a law on both axes (a campaign arm's `controller`).
std::vector<std::string> controller_family_names();
/// none, fixed or a registered family (on either axis); nullopt for any other name.
std::optional<ControllerType> parse_controller_type(std::string_view name);
inline std::string_view to_string(ControllerType type) { return type.name(); }

/// The gains of every family on one axis, by family name (`of("bismc")`, or by the gains'
/// type, `of<control::BismcHeadingGains>()`); a family never written holds its registered
/// defaults (the paper's Tables 2 and 3 for the built-in ones). A scenario keeps all of them so
/// that switching family (select_controller_family, campaigns) keeps overrides.
template <ControlAxis Axis>
class AxisGainSet {
 public:
  AxisGainSet();
  /// The gains of `family`; throws InvalidParameterError for a name with no law on this axis.
  const std::any& of(std::string_view family) const { return blocks_.at(family); }
  std::any& of(std::string_view family) { return blocks_.at(family); }
  /// The gains of the built-in family whose gains are a G.
  template <class G>
  const G& of() const {
    return std::any_cast<const G&>(of(family_with_gains(typeid(G))));
  }
  template <class G>
  G& of() {
    return std::any_cast<G&>(of(family_with_gains(typeid(G))));
  }
  /// The table of `family`'s gains.
  const BlockKind& kind(std::string_view family) const { return blocks_.kind(family); }
  /// Every family's gains (keys "<family>.<gain>", e.g. "bismc.k1").
  /// The gains as named blocks (the parameter registry's view).
  NamedBlocks& blocks() { return blocks_; }
  std::optional<ParameterError> validate() const { return blocks_.validate(); }

 private:
  static std::string_view family_with_gains(const std::type_info& type);
  NamedBlocks blocks_;
};
using HeadingGainSet = AxisGainSet<ControlAxis::heading>;
using DepthGainSet = AxisGainSet<ControlAxis::depth>;

struct HeadingControlConfig {
  ControllerType type = ControllerType::none;
  double fixed_fin_rad = 0;  ///< the rudder command of type fixed [rad]
  HeadingGainSet gains;
};

struct DepthControlConfig {
  ControllerType type = ControllerType::none;
  double fixed_fin_rad = 0;  ///< the elevator command of type fixed [rad]
  DepthGainSet gains;
};

/// The controller the config names, built by its family's registered factory, or nullptr for
/// none and fixed (the autopilot then holds the fin command). Throws InvalidParameterError for
/// invalid gains of that family or a family with no law on the axis.
std::unique_ptr<HeadingController> make_heading_controller(const HeadingControlConfig& config,
                                                           const Vehicle& vehicle);
std::unique_ptr<DepthController> make_depth_controller(const DepthControlConfig& config,
                                                       const Vehicle& vehicle);

}  // namespace auvsim

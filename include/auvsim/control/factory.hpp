// Which controller runs on each axis, with the gains of every family, and the factories that
// build controllers from that choice. No file formats here: io/ reads these structs.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/control/bc.hpp"
#include "auvsim/control/bismc.hpp"
#include "auvsim/control/controller.hpp"
#include "auvsim/control/smc.hpp"
#include "auvsim/core/parameters.hpp"
#include "auvsim/model/vehicle.hpp"

namespace auvsim {

enum class ControllerType {
  none,   ///< no control law; fins held at zero
  fixed,  ///< no control law; fins held at a fixed command (the turning test)
  bc,     ///< backstepping (control/bc.hpp)
  smc,    ///< sliding mode (control/smc.hpp)
  bismc,  ///< backstepping integral sliding mode, the paper's (control/bismc.hpp)
};

/// The type names as files and the command line write them, in enum order.
const std::vector<std::string>& controller_type_names();
/// The families with a control law (bc, smc, bismc): the ones a gain table may name.
const std::vector<std::string>& controller_family_names();
std::optional<ControllerType> parse_controller_type(std::string_view name);
std::string_view to_string(ControllerType type);

/// The gains of every heading family; the defaults are the paper's Table 2. A scenario keeps
/// all of them so that switching family (select_controller_family, campaigns) keeps overrides.
struct HeadingGainSet {
  control::BcHeadingGains bc;
  control::SmcHeadingGains smc;
  control::BismcHeadingGains bismc;
  /// Every family's gains (keys "<family>.<gain>", e.g. "bismc.k1").
  std::optional<ParameterError> validate() const;
};

/// The gains of every depth family; the defaults are the paper's Table 3.
struct DepthGainSet {
  control::BcDepthGains bc;
  control::SmcDepthGains smc;
  control::BismcDepthGains bismc;
  std::optional<ParameterError> validate() const;
};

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

/// The controller the config names, or nullptr for none and fixed (the autopilot then holds
/// the fin command). Throws InvalidParameterError for invalid gains of that family.
std::unique_ptr<HeadingController> make_heading_controller(const HeadingControlConfig& config,
                                                           const Vehicle& vehicle);
std::unique_ptr<DepthController> make_depth_controller(const DepthControlConfig& config,
                                                       const Vehicle& vehicle);

}  // namespace auvsim

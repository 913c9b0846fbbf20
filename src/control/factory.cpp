#include "auvsim/control/factory.hpp"

#include <array>

namespace auvsim {

const std::vector<std::string>& controller_type_names() {
  static const std::vector<std::string> names{"none", "fixed", "bc", "smc", "bismc"};
  return names;
}

const std::vector<std::string>& controller_family_names() {
  static const std::vector<std::string> names{"bc", "smc", "bismc"};
  return names;
}

std::optional<ControllerType> parse_controller_type(std::string_view name) {
  const auto& names = controller_type_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<ControllerType>(i);
  }
  return std::nullopt;
}

std::string_view to_string(ControllerType type) {
  return controller_type_names().at(static_cast<std::size_t>(type));
}

std::optional<ParameterError> HeadingGainSet::validate() const {
  if (auto e = with_key_prefix(bc.validate(), "bc.")) return e;
  if (auto e = with_key_prefix(smc.validate(), "smc.")) return e;
  return with_key_prefix(bismc.validate(), "bismc.");
}

std::optional<ParameterError> DepthGainSet::validate() const {
  if (auto e = with_key_prefix(bc.validate(), "bc.")) return e;
  if (auto e = with_key_prefix(smc.validate(), "smc.")) return e;
  return with_key_prefix(bismc.validate(), "bismc.");
}

std::unique_ptr<HeadingController> make_heading_controller(const HeadingControlConfig& config,
                                                           const Vehicle& vehicle) {
  switch (config.type) {
    case ControllerType::none:
    case ControllerType::fixed:
      return nullptr;
    case ControllerType::bc:
      return std::make_unique<control::BcHeadingController>(vehicle, config.gains.bc);
    case ControllerType::smc:
      return std::make_unique<control::SmcHeadingController>(vehicle, config.gains.smc);
    case ControllerType::bismc:
      return std::make_unique<control::BismcHeadingController>(vehicle, config.gains.bismc);
  }
  return nullptr;
}

std::unique_ptr<DepthController> make_depth_controller(const DepthControlConfig& config,
                                                       const Vehicle& vehicle) {
  switch (config.type) {
    case ControllerType::none:
    case ControllerType::fixed:
      return nullptr;
    case ControllerType::bc:
      return std::make_unique<control::BcDepthController>(vehicle, config.gains.bc);
    case ControllerType::smc:
      return std::make_unique<control::SmcDepthController>(vehicle, config.gains.smc);
    case ControllerType::bismc:
      return std::make_unique<control::BismcDepthController>(vehicle, config.gains.bismc);
  }
  return nullptr;
}

}  // namespace auvsim

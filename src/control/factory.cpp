#include "auvsim/control/factory.hpp"

#include <array>

#include "auvsim/control/families.hpp"

namespace auvsim {

const std::vector<std::string>& controller_type_names() {
  static const std::vector<std::string> names{"none", "fixed", "bc", "smc", "bismc"};
  return names;
}

const std::vector<std::string>& controller_family_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for_each_controller_family([&](auto family) { out.emplace_back(decltype(family)::name); });
    return out;
  }();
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

namespace {

/// Every family's gains on one axis ("<family>.<gain>" keys), the first problem found.
template <template <class> class Axis, class GainSet>
std::optional<ParameterError> validate_gain_set(const GainSet& set) {
  std::optional<ParameterError> error;
  for_each_controller_family([&](auto family) {
    using F = decltype(family);
    if (!error) {
      error = with_key_prefix((set.*Axis<F>::gains).validate(), std::string(F::name) + ".");
    }
  });
  return error;
}

/// The law of the configured family on one axis, or nullptr for none and fixed.
template <template <class> class Axis, class Law, class Config>
std::unique_ptr<Law> make_law(const Config& config, const Vehicle& vehicle) {
  std::unique_ptr<Law> out;
  for_each_controller_family([&](auto family) {
    using F = decltype(family);
    if (config.type == F::type) {
      out = std::make_unique<typename Axis<F>::Law>(vehicle, config.gains.*Axis<F>::gains);
    }
  });
  return out;
}

}  // namespace

std::optional<ParameterError> HeadingGainSet::validate() const {
  return validate_gain_set<HeadingAxis>(*this);
}

std::optional<ParameterError> DepthGainSet::validate() const {
  return validate_gain_set<DepthAxis>(*this);
}

std::unique_ptr<HeadingController> make_heading_controller(const HeadingControlConfig& config,
                                                           const Vehicle& vehicle) {
  return make_law<HeadingAxis, HeadingController>(config, vehicle);
}

std::unique_ptr<DepthController> make_depth_controller(const DepthControlConfig& config,
                                                       const Vehicle& vehicle) {
  return make_law<DepthAxis, DepthController>(config, vehicle);
}

}  // namespace auvsim

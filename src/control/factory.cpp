// The factories behind controller.hpp: map a scenario's controller table (type and gain
// overrides) to a controller, with every error naming the file, line and key.
#include <array>
#include <memory>
#include <string>

#include "auvsim/control/bc.hpp"
#include "auvsim/control/bismc.hpp"
#include "auvsim/control/common.hpp"
#include "auvsim/control/controller.hpp"
#include "auvsim/control/smc.hpp"
#include "auvsim/error.hpp"
#include "auvsim/util.hpp"

namespace auvsim {

const std::vector<std::string>& controller_type_names() {
  static const std::vector<std::string> names{"none", "fixed", "bc", "smc", "bismc"};
  return names;
}

namespace {

using control::GainOrigin;
using control::GainSlot;

enum class Kind { none, fixed, bc, smc, bismc };

Kind parse_kind(const ControllerSpec& spec) {
  const auto& names = controller_type_names();
  constexpr std::array kinds{Kind::none, Kind::fixed, Kind::bc, Kind::smc, Kind::bismc};
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (spec.type == names[i]) return kinds[i];
  }
  std::string valid;
  for (const auto& name : names) {
    if (!valid.empty()) valid += ", ";
    valid += "'" + name + "'";
  }
  std::string message = "unknown controller type '" + spec.type + "'; ";
  const std::string match = closest_match(spec.type, names);
  if (!match.empty()) message += "did you mean '" + match + "'? ";
  message += "valid types: " + valid;
  const std::string key = spec.table.empty() ? std::string("type") : spec.table + ".type";
  throw InputError(spec.file, spec.line, key, message);
}

// "none" and "fixed" run no control law, so any gain given to them is a mistake.
void reject_gains(const ControllerSpec& spec) {
  if (spec.gains.empty()) return;
  const GainEntry& first = spec.gains.front();
  const std::string key = spec.table.empty() ? first.key : spec.table + "." + first.key;
  throw InputError(spec.file, first.line > 0 ? first.line : spec.line, key,
                   "controller type '" + spec.type + "' takes no gains");
}

}  // namespace

std::unique_ptr<HeadingController> make_heading_controller(const ControllerSpec& spec,
                                                           const Vehicle& vehicle) {
  const GainOrigin origin = GainOrigin::from(spec);
  switch (parse_kind(spec)) {
    case Kind::none:
    case Kind::fixed:
      reject_gains(spec);
      return nullptr;
    case Kind::bc: {
      control::BcHeadingGains g;
      const GainSlot slots[] = {{"k1", &g.k1}, {"k2", &g.k2}};
      control::apply_gain_overrides(spec, slots);
      return std::make_unique<control::BcHeadingController>(vehicle, g, origin);
    }
    case Kind::smc: {
      control::SmcHeadingGains g;
      const GainSlot slots[] = {{"c1", &g.c1}, {"E", &g.E}, {"P", &g.P}};
      control::apply_gain_overrides(spec, slots);
      return std::make_unique<control::SmcHeadingController>(vehicle, g, origin);
    }
    case Kind::bismc: {
      control::BismcHeadingGains g;
      const GainSlot slots[] = {{"k1", &g.k1},     {"tau", &g.tau},      {"c1", &g.c1},
                                {"E", &g.E},       {"P", &g.P},          {"M", &g.M},
                                {"form", &g.form}, {"lambda", &g.lambda}};
      control::apply_gain_overrides(spec, slots);
      return std::make_unique<control::BismcHeadingController>(vehicle, g, origin);
    }
  }
  return nullptr;
}

std::unique_ptr<DepthController> make_depth_controller(const ControllerSpec& spec,
                                                       const Vehicle& vehicle) {
  const GainOrigin origin = GainOrigin::from(spec);
  switch (parse_kind(spec)) {
    case Kind::none:
    case Kind::fixed:
      reject_gains(spec);
      return nullptr;
    case Kind::bc: {
      control::BcDepthGains g;
      const GainSlot slots[] = {
          {"k1", &g.k1}, {"k2", &g.k2}, {"k3", &g.k3}, {"theta_limit_deg", &g.theta_limit_deg}};
      control::apply_gain_overrides(spec, slots);
      return std::make_unique<control::BcDepthController>(vehicle, g, origin);
    }
    case Kind::smc: {
      control::SmcDepthGains g;
      const GainSlot slots[] = {{"c1", &g.c1},
                                {"c2", &g.c2},
                                {"E", &g.E},
                                {"P", &g.P},
                                {"theta_limit_deg", &g.theta_limit_deg}};
      control::apply_gain_overrides(spec, slots);
      return std::make_unique<control::SmcDepthController>(vehicle, g, origin);
    }
    case Kind::bismc: {
      control::BismcDepthGains g;
      const GainSlot slots[] = {{"outer_c1", &g.outer_c1},
                                {"outer_E", &g.outer_E},
                                {"outer_P", &g.outer_P},
                                {"outer_M", &g.outer_M},
                                {"inner_k1", &g.inner_k1},
                                {"inner_tau", &g.inner_tau},
                                {"inner_c2", &g.inner_c2},
                                {"inner_E", &g.inner_E},
                                {"inner_P", &g.inner_P},
                                {"inner_M", &g.inner_M},
                                {"inner_form", &g.inner_form},
                                {"inner_lambda", &g.inner_lambda},
                                {"theta_limit_deg", &g.theta_limit_deg},
                                {"theta_d_rate", &g.theta_d_rate},
                                {"theta_d_rate_tau", &g.theta_d_rate_tau}};
      control::apply_gain_overrides(spec, slots);
      return std::make_unique<control::BismcDepthController>(vehicle, g, origin);
    }
  }
  return nullptr;
}

}  // namespace auvsim

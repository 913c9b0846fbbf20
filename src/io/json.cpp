#include "auvsim/io/json.hpp"

namespace auvsim {

nlohmann::json to_json(const TrackingMetrics& m) {
  return {{"IAE", m.IAE}, {"AVE", m.AVE}, {"ITAE", m.ITAE}, {"ASSE", m.ASSE}};
}

nlohmann::json to_json(const FinMetrics& m) {
  return {{"total_variation_degps", m.total_variation_degps},
          {"high_frequency_share", m.high_frequency_share},
          {"saturated_fraction", m.saturated_fraction}};
}

nlohmann::json to_json(const RunMetrics& m) {
  return {{"heading", to_json(m.heading_deg)},
          {"depth", to_json(m.depth_m)},
          {"fins", {{"rudder", to_json(m.rudder)}, {"elevator", to_json(m.elevator)}}}};
}

namespace {
template <class GainSet>
nlohmann::json family_json(ControllerType type, const GainSet& gains) {
  switch (type) {
    case ControllerType::bc:
      return parameters_json(gains.bc);
    case ControllerType::smc:
      return parameters_json(gains.smc);
    case ControllerType::bismc:
      return parameters_json(gains.bismc);
    case ControllerType::none:
    case ControllerType::fixed:
      break;
  }
  return nullptr;
}
}  // namespace

nlohmann::json gains_json(ControllerType type, const HeadingGainSet& gains) {
  return family_json(type, gains);
}
nlohmann::json gains_json(ControllerType type, const DepthGainSet& gains) {
  return family_json(type, gains);
}

}  // namespace auvsim

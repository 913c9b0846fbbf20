#include "auvsim/io/json.hpp"

#include "auvsim/control/families.hpp"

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
/// The gains of the family `type` names (null for none and fixed).
template <template <class> class Axis, class GainSet>
nlohmann::json family_json(ControllerType type, const GainSet& gains) {
  nlohmann::json out = nullptr;
  for_each_controller_family([&](auto family) {
    using F = decltype(family);
    if (type == F::type) out = parameters_json(gains.*Axis<F>::gains);
  });
  return out;
}
}  // namespace

nlohmann::json gains_json(ControllerType type, const HeadingGainSet& gains) {
  return family_json<HeadingAxis>(type, gains);
}
nlohmann::json gains_json(ControllerType type, const DepthGainSet& gains) {
  return family_json<DepthAxis>(type, gains);
}

}  // namespace auvsim

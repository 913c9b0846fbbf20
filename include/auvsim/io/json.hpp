// JSON views of the library's results and parameters (nlohmann-json), shared by the summary
// files, the reproduction's metrics.json and anyone who wants them.
#pragma once

#include <nlohmann/json.hpp>

#include "auvsim/analysis/metrics.hpp"
#include "auvsim/control/factory.hpp"
#include "auvsim/core/parameters.hpp"

namespace auvsim {

nlohmann::json to_json(const TrackingMetrics& metrics);
nlohmann::json to_json(const FinMetrics& metrics);
/// {"heading": …, "depth": …, "fins": {"rudder": …, "elevator": …}}
nlohmann::json to_json(const RunMetrics& metrics);

/// Every parameter of a struct by name, as files write them (choices by name; NaN as null).
template <class P>
nlohmann::json parameters_json(const P& object) {
  nlohmann::json out = nlohmann::json::object();
  for (const Parameter<P>& p : P::parameters()) {
    const double value = p.get(object);
    if (p.is_choice()) {
      const bool named = value >= 0 && value < static_cast<double>(p.choices.size());
      out[std::string(p.name)] =
          named ? nlohmann::json(std::string(p.choices[static_cast<std::size_t>(value)]))
                : nlohmann::json();
    } else if (std::isfinite(value)) {
      out[std::string(p.name)] = value;
    } else {
      out[std::string(p.name)] = nullptr;
    }
  }
  return out;
}

/// The gains of the family `type` from a gain set (null for none and fixed).
nlohmann::json gains_json(ControllerType type, const HeadingGainSet& gains);
nlohmann::json gains_json(ControllerType type, const DepthGainSet& gains);

}  // namespace auvsim

// JSON views of the library's results and parameters (nlohmann-json), shared by the summary
// files, the reproduction's metrics.json and anyone who wants them.
#pragma once

#include <nlohmann/json.hpp>

#include "auvsim/analysis/metrics.hpp"
#include "auvsim/analysis/path_metrics.hpp"
#include "auvsim/control/factory.hpp"
#include "auvsim/core/parameter_block.hpp"
#include "auvsim/core/parameters.hpp"
#include "auvsim/guidance/path.hpp"

namespace auvsim {

nlohmann::json to_json(const TrackingMetrics& metrics);
nlohmann::json to_json(const FinMetrics& metrics);
/// {"heading": …, "depth": …, "fins": {"rudder": …, "elevator": …}}
nlohmann::json to_json(const RunMetrics& metrics);
/// {"waypoints_m": [[x, y, z], …], "switching": …, "acceptance_radius_m": …}
nlohmann::json to_json(const Path& path);
/// summary.json's metrics.path (docs/guidance.md): NaN completion as null.
nlohmann::json to_json(const PathMetrics& metrics);

/// The values of a parameter block as {name: value}, as files write them (choices by name;
/// NaN as null).
nlohmann::json parameters_json(const BlockKind& kind, const std::any& values);

/// Every parameter of a struct by name, the same way.
template <class P>
nlohmann::json parameters_json(const P& object) {
  return parameters_json(block_kind_of<P>(), std::any(object));
}

/// The gains of the family `type` from a gain set (null for none and fixed).
nlohmann::json gains_json(ControllerType type, const HeadingGainSet& gains);
nlohmann::json gains_json(ControllerType type, const DepthGainSet& gains);

}  // namespace auvsim

#include "auvsim/io/json.hpp"

#include <cmath>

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

nlohmann::json parameters_json(const BlockKind& kind, const std::any& values) {
  nlohmann::json out = nlohmann::json::object();
  for (const BlockParameter& p : kind.parameters) {
    const double value = p.get(values);
    if (p.is_choice()) {
      const bool named = value >= 0 && value < static_cast<double>(p.choices.size());
      out[p.name] =
          named ? nlohmann::json(p.choices[static_cast<std::size_t>(value)]) : nlohmann::json();
    } else if (std::isfinite(value)) {
      out[p.name] = value;
    } else {
      out[p.name] = nullptr;
    }
  }
  return out;
}

namespace {
/// The gains of the family `type` names (null for none and fixed).
template <class GainSet>
nlohmann::json family_json(ControllerType type, const GainSet& gains) {
  if (!type.is_family()) return nullptr;
  const std::string family(type.name());
  return parameters_json(gains.kind(family), gains.of(family));
}
}  // namespace

nlohmann::json gains_json(ControllerType type, const HeadingGainSet& gains) {
  return family_json(type, gains);
}
nlohmann::json gains_json(ControllerType type, const DepthGainSet& gains) {
  return family_json(type, gains);
}

namespace {

/// A number, or null where it is NaN (not reached, not defined).
nlohmann::json number_or_null(double value) {
  return std::isnan(value) ? nlohmann::json(nullptr) : nlohmann::json(value);
}

}  // namespace

nlohmann::json to_json(const Path& path) {
  nlohmann::json waypoints = nlohmann::json::array();
  for (const Waypoint& w : path.waypoints) waypoints.push_back({w.x_m, w.y_m, w.z_m});
  return {{"waypoints_m", waypoints},
          {"switching",
           path.following.switching == WaypointSwitching::circle ? "circle" : "along_track"},
          {"acceptance_radius_m", path.following.acceptance_radius_m}};
}

nlohmann::json to_json(const PathMetrics& m) {
  nlohmann::json legs = nlohmann::json::array();
  for (const LegMetrics& l : m.legs) {
    legs.push_back({{"leg", l.leg},
                    {"start_s", l.start_s},
                    {"end_s", l.end_s},
                    {"steady_cross_track_m", l.steady_cross_track_m}});
  }
  return {{"cross_track_rms_m", m.cross_track_rms_m},
          {"cross_track_mae_m", m.cross_track_mae_m},
          {"cross_track_max_m", m.cross_track_max_m},
          {"vertical_track_rms_m", m.vertical_track_rms_m},
          {"vertical_track_max_m", m.vertical_track_max_m},
          {"waypoints_reached", m.waypoints_reached},
          {"waypoint_count", m.waypoint_count},
          {"completion_time_s", number_or_null(m.completion_time_s)},
          {"switch_times_s", m.switch_times_s},
          {"legs", legs}};
}

}  // namespace auvsim

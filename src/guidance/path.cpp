#include "auvsim/guidance/path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "auvsim/core/sincos.hpp"
#include "auvsim/core/text.hpp"

namespace auvsim {

namespace {

constexpr std::array<std::string_view, 2> kSwitchingNames{"along_track", "circle"};

using S = PathSwitching;
constexpr std::array kSwitching{
    choice_parameter<&S::switching>(
        "switching", kSwitchingNames,
        "when a leg hands over: along_track (L − s < R, as MSS) or circle (|p − p_next| < R)"),
    real_parameter<&S::acceptance_radius_m>(
        "acceptance_radius_m", "m", Range::positive(),
        "R of the switching rule; at most half the shortest leg"),
};

}  // namespace

std::span<const Parameter<PathSwitching>> PathSwitching::parameters() { return kSwitching; }

double Path::leg_length_m(std::size_t leg) const {
  const Waypoint& a = waypoints[leg];
  const Waypoint& b = waypoints[leg + 1];
  return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
}

double Path::shortest_leg_m() const {
  double shortest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < leg_count(); ++k) shortest = std::min(shortest, leg_length_m(k));
  return shortest;
}

std::optional<ParameterError> check_path(const Path& path) {
  if (path.waypoints.size() < 2) {
    return ParameterError{"waypoints_m", "a path needs at least two waypoints, got " +
                                             std::to_string(path.waypoints.size())};
  }
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) {
    const Waypoint& w = path.waypoints[i];
    if (!std::isfinite(w.x_m) || !std::isfinite(w.y_m) || !std::isfinite(w.z_m)) {
      return ParameterError{"waypoints_m[" + std::to_string(i) + "]",
                            "coordinates must be finite numbers [m], got (" + number_text(w.x_m) +
                                ", " + number_text(w.y_m) + ", " + number_text(w.z_m) + ")"};
    }
  }
  for (std::size_t k = 0; k < path.leg_count(); ++k) {
    // Below a millimetre a leg has no direction worth steering along.
    if (!(path.leg_length_m(k) >= 1e-3)) {
      return ParameterError{"waypoints_m[" + std::to_string(k + 1) + "]",
                            "leg " + std::to_string(k) + " (waypoints " + std::to_string(k) +
                                " → " + std::to_string(k + 1) + ") has horizontal length " +
                                number_text(path.leg_length_m(k)) +
                                " m: consecutive waypoints must differ in north or east by at "
                                "least 1 mm (a vertical leg has no direction to steer along)"};
    }
  }
  if (auto e = path.following.validate()) return e;
  const double half_shortest = 0.5 * path.shortest_leg_m();
  if (path.following.acceptance_radius_m > half_shortest) {
    return ParameterError{"acceptance_radius_m",
                          "must be at most half the shortest leg, " + number_text(half_shortest) +
                              " m, so that no switch skips a leg (got " +
                              number_text(path.following.acceptance_radius_m) + " m)"};
  }
  return std::nullopt;
}

LegGeometry leg_geometry(const Path& path, std::size_t leg, double x_m, double y_m, double z_m) {
  const Waypoint& a = path.waypoints[leg];
  const Waypoint& b = path.waypoints[leg + 1];
  LegGeometry g;
  g.path_angle_rad = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
  const SinCos path_angle = trig::sincos_of(g.path_angle_rad);
  const double c = path_angle.cos;
  const double s = path_angle.sin;
  const double dx = x_m - a.x_m;
  const double dy = y_m - a.y_m;
  g.along_track_m = dx * c + dy * s;
  g.cross_track_m = -dx * s + dy * c;
  g.leg_length_m = path.leg_length_m(leg);
  const double fraction = std::clamp(g.along_track_m / g.leg_length_m, 0.0, 1.0);
  g.path_depth_m = a.z_m + (b.z_m - a.z_m) * fraction;
  g.vertical_track_m = z_m - g.path_depth_m;
  g.elevation_rad = std::atan2(-(b.z_m - a.z_m), g.leg_length_m);
  g.depth_from_start_m = z_m - a.z_m;
  return g;
}

bool reached_leg_end(const Path& path, std::size_t leg, const LegGeometry& geometry, double x_m,
                     double y_m) {
  const double radius = path.following.acceptance_radius_m;
  if (path.following.switching == WaypointSwitching::along_track) {
    return geometry.leg_length_m - geometry.along_track_m < radius;
  }
  const Waypoint& b = path.waypoints[leg + 1];
  return std::hypot(x_m - b.x_m, y_m - b.y_m) < radius;
}

Path straight_line_path(const Waypoint& start, double course_rad, double length_m) {
  const SinCos course = trig::sincos_of(course_rad);
  Path path;
  path.waypoints = {
      start, {start.x_m + length_m * course.cos, start.y_m + length_m * course.sin, start.z_m}};
  return path;
}

Path lawnmower_path(const Waypoint& start, double first_course_rad, int legs, double leg_length_m,
                    double spacing_m, TurnDirection first_turn) {
  Path path;
  const SinCos first_course = trig::sincos_of(first_course_rad);
  const double ahead_x = first_course.cos;
  const double ahead_y = first_course.sin;
  // Starboard of the first course is the first course turned +90° (NED, clockwise from above).
  const double side = first_turn == TurnDirection::starboard ? 1.0 : -1.0;
  const double across_x = -ahead_y * side;
  const double across_y = ahead_x * side;
  Waypoint at = start;
  for (int i = 0; i < legs; ++i) {
    path.waypoints.push_back(at);
    const double direction = i % 2 == 0 ? 1.0 : -1.0;
    at.x_m += direction * leg_length_m * ahead_x;
    at.y_m += direction * leg_length_m * ahead_y;
    path.waypoints.push_back(at);
    at.x_m += spacing_m * across_x;
    at.y_m += spacing_m * across_y;
  }
  return path;
}

}  // namespace auvsim

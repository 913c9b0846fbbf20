// Paths for path-following guidance (docs/guidance.md): a polyline of waypoints in {I} (NED:
// x north, y east, z down, metres), how the active leg moves on (by a circle of acceptance or
// by the along-track distance left), and the geometry of a position against a leg:
//
//   leg k from p_k to p_{k+1}, path angle  π_k = atan2(y_{k+1} − y_k, x_{k+1} − x_k)
//   along-track  s   =  (x − x_k) cos π_k + (y − y_k) sin π_k     (m, from p_k along the leg)
//   cross-track  y_e = −(x − x_k) sin π_k + (y − y_k) cos π_k     (m, positive to starboard)
//   path depth   z_p(s) = z_k + (z_{k+1} − z_k) · clamp(s / L_k, 0, 1),  L_k the leg's
//                horizontal length;  vertical-track error  z_e = z − z_p(s) (positive below)
//
// (Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed., 2021, ch. 12.)
// Past the last waypoint the last leg is extended: the vehicle holds its course.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/core/parameters.hpp"

namespace auvsim {

/// A point of a path in {I} [m]: north, east, down.
struct Waypoint {
  double x_m = 0;
  double y_m = 0;
  double z_m = 0;
};

/// When the active leg k (p_k → p_{k+1}) hands over to the next.
enum class WaypointSwitching {
  along_track,  ///< L_k − s < R: within R of the line through p_{k+1} across the leg (MSS)
  circle,       ///< |p − p_{k+1}| < R in the horizontal plane: inside the circle of acceptance
};

/// How a path is followed, whatever the guidance law ([guidance.path] in a scenario file).
struct PathSwitching {
  WaypointSwitching switching = WaypointSwitching::along_track;
  /// R of either rule [m]: at most half the shortest leg, so that no switch skips a leg.
  double acceptance_radius_m = 5;

  static std::span<const Parameter<PathSwitching>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

/// A waypoint polyline and how it is followed. An empty path is "none" (schedule guidance).
struct Path {
  std::vector<Waypoint> waypoints;
  PathSwitching following;

  bool empty() const { return waypoints.empty(); }
  std::size_t leg_count() const { return waypoints.size() < 2 ? 0 : waypoints.size() - 1; }
  /// The horizontal length of leg k [m].
  double leg_length_m(std::size_t leg) const;
  /// The shortest leg's horizontal length [m] (∞ for a path without legs).
  double shortest_leg_m() const;
};

/// What is wrong with a path, with the key a file writes ("waypoints_m[2]", "acceptance_radius_m")
/// and what would be valid: fewer than two waypoints, a non-finite coordinate, a leg without
/// horizontal length (a vertical leg has no direction to steer along), an acceptance radius
/// ≤ 0 or larger than half the shortest leg.
std::optional<ParameterError> check_path(const Path& path);

/// A position against leg k (see the header comment). Angles in rad.
struct LegGeometry {
  double path_angle_rad = 0;    ///< π_k, from north toward east
  double along_track_m = 0;     ///< s
  double cross_track_m = 0;     ///< y_e, positive to starboard of the leg's direction
  double leg_length_m = 0;      ///< L_k, horizontal
  double path_depth_m = 0;      ///< z_p(s)
  double vertical_track_m = 0;  ///< z − z_p(s), positive below the path
  /// π_v = atan2(−(z_{k+1} − z_k), L_k), the leg's elevation, positive climbing [rad].
  double elevation_rad = 0;
  double depth_from_start_m = 0;  ///< z − z_k
};
LegGeometry leg_geometry(const Path& path, std::size_t leg, double x_m, double y_m, double z_m);

/// Whether the vehicle at (x, y) on leg k, with `geometry` its geometry against that leg, has
/// reached p_{k+1} by the path's switching rule.
bool reached_leg_end(const Path& path, std::size_t leg, const LegGeometry& geometry, double x_m,
                     double y_m);

/// The side of the first turn of a lawnmower survey.
enum class TurnDirection { starboard, port };

/// A straight line of `length_m` from `start` along `course_rad` (from north), at its depth.
Path straight_line_path(const Waypoint& start, double course_rad, double length_m);
/// A lawnmower survey: `legs` parallel lines of `leg_length_m`, the first from `start` along
/// `first_course_rad`, each next one `spacing_m` to the side of the first turn and flown the
/// other way, joined by cross legs of `spacing_m`; all at start's depth. 2·legs waypoints.
Path lawnmower_path(const Waypoint& start, double first_course_rad, int legs, double leg_length_m,
                    double spacing_m, TurnDirection first_turn);

}  // namespace auvsim

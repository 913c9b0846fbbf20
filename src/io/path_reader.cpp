#include "path_reader.hpp"

#include <array>
#include <string>
#include <vector>

#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "parameter_reader.hpp"

namespace auvsim::detail {

namespace {

Waypoint waypoint_of(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

Path read_line(TableReader& t) {
  t.expect({"start_m", "course_deg", "length_m"});
  const Waypoint start = waypoint_of(t.point("start_m"));
  const double course_rad = deg_to_rad(t.number("course_deg"));
  const double length_m = t.positive("length_m");
  t.finish();
  return straight_line_path(start, course_rad, length_m);
}

Path read_lawnmower(TableReader& t) {
  t.expect({"start_m", "first_course_deg", "legs", "leg_length_m", "spacing_m", "first_turn"});
  const Waypoint start = waypoint_of(t.point("start_m"));
  const double course_rad = deg_to_rad(t.number("first_course_deg"));
  if (!t.has("legs")) t.fail("legs", "missing: the number of survey lines, a whole number ≥ 1");
  const std::int64_t legs = t.integer_or("legs", 0);
  if (legs < 1 || legs > 10000) {
    t.fail("legs",
           "must be a whole number of survey lines from 1 to 10000, got " + std::to_string(legs));
  }
  const double leg_length_m = t.positive("leg_length_m");
  const double spacing_m = t.positive("spacing_m");
  const TurnDirection turn = t.choice("first_turn", {"starboard", "port"}, "starboard") == "port"
                                 ? TurnDirection::port
                                 : TurnDirection::starboard;
  t.finish();
  return lawnmower_path(start, course_rad, static_cast<int>(legs), leg_length_m, spacing_m, turn);
}

}  // namespace

Path read_path(TableReader& table) {
  table.expect({"waypoints_m", "line", "lawnmower", "switching", "acceptance_radius_m"});
  const int ways =
      int{table.has("waypoints_m")} + int{table.has("line")} + int{table.has("lawnmower")};
  if (ways != 1) {
    table.fail(ways == 0 ? "waypoints_m" : (table.has("line") ? "line" : "lawnmower"),
               "give the path exactly one way: waypoints_m = [[x, y, z], …], a [line] table or "
               "a [lawnmower] table (got " +
                   std::to_string(ways) + ")");
  }
  Path path;
  std::vector<int> lines;
  if (table.has("waypoints_m")) {
    for (const auto& p : table.point_array("waypoints_m", &lines)) {
      path.waypoints.push_back(waypoint_of(p));
    }
  } else if (auto line = table.optional_table("line")) {
    path = read_line(*line);
  } else if (auto lawnmower = table.optional_table("lawnmower")) {
    path = read_lawnmower(*lawnmower);
  }
  read_parameter_values(table, path.following);
  table.finish();
  if (auto error = check_path(path)) {
    // A waypoint's problem at its own line; the rest at their key.
    const std::string prefix = "waypoints_m[";
    if (error->key.starts_with(prefix) && !lines.empty()) {
      const std::size_t index = std::stoul(error->key.substr(prefix.size()));
      throw InputError(table.file(), lines[index], table.dotted(error->key), error->message);
    }
    table.fail(*error);
  }
  return path;
}

}  // namespace auvsim::detail

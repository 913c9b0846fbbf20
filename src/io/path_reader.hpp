// [guidance.path] of a scenario file: the waypoints of a path-following law, given one of three
// ways, and how they are followed (guidance/path.hpp):
//   waypoints_m = [[x, y, z], …]                         NED [m]: north, east, down
//   [guidance.path.line]       start_m, course_deg, length_m
//   [guidance.path.lawnmower]  start_m, first_course_deg, legs, leg_length_m, spacing_m,
//                              first_turn = "starboard" | "port"
//   switching = "along_track" | "circle",  acceptance_radius_m
// Every problem check_path finds is reported at the line of the key (or waypoint) it names.
#pragma once

#include "auvsim/guidance/path.hpp"
#include "toml_reader.hpp"

namespace auvsim::detail {

Path read_path(TableReader& table);

}  // namespace auvsim::detail

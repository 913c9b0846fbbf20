// Shared helpers for the tests: paths into the source tree and small scenario builders.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "auvsim/core/lane_body.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/io/vehicle_file.hpp"
#include "auvsim/sim/scenario.hpp"

namespace auvsim::test {

/// `relative` inside the source tree. Joined as a path: GCC 12 -O3 gives a false
/// -Warray-bounds on `std::string(literal) + "/" + ...` for some source-tree path lengths.
inline std::string source_path(const std::string& relative) {
  return (std::filesystem::path(AUVSIM_SOURCE_DIR) / relative).string();
}

/// The vector lane bodies (core/lane_body.hpp) this processor can run, narrowest first.
inline std::vector<LaneBody> available_lane_bodies() {
  std::vector<LaneBody> bodies;
  for (LaneBody body : {LaneBody::sse2, LaneBody::avx2, LaneBody::avx512}) {
    if (lane_body_available(body)) bodies.push_back(body);
  }
  return bodies;
}

inline Vehicle sprite200() { return load_vehicle(source_path("data/vehicles/sprite200.toml")); }

/// The paper's Case `number` (data/scenarios/case<number>.toml) with both loops of one family.
inline Scenario paper_case(int number, const std::string& family) {
  Scenario s = load_scenario(source_path("data/scenarios/case" + std::to_string(number) + ".toml"));
  const ControllerType type = *parse_controller_type(family);
  select_controller_family(s, type, type);
  return s;
}

/// Every number of a vehicle log, in a fixed order (for comparing logs field by field).
inline std::array<double, 17> vehicle_log_values(const VehicleLog& x) {
  return {x.x_m,     x.y_m,     x.z_m,     x.phi_rad,    x.theta_rad,   x.psi_rad,
          x.u_mps,   x.v_mps,   x.w_mps,   x.u_r_mps,    x.v_r_mps,     x.w_r_mps,
          x.p_radps, x.q_radps, x.r_radps, x.rudder_rad, x.elevator_rad};
}

/// A scenario with fixed fins and no controllers, built in code (no file).
inline Scenario open_loop_scenario(double duration_s, double rudder_deg = 0,
                                   double elevator_deg = 0, double rpm = 1200) {
  Scenario s;
  s.name = "open-loop";
  s.vehicle = sprite200();
  s.timing.duration_s = duration_s;
  s.propeller_rpm = rpm;
  s.heading.type = ControllerType::fixed;
  s.heading.fixed_fin_rad = rudder_deg * 3.14159265358979323846 / 180.0;
  s.depth.type = ControllerType::fixed;
  s.depth.fixed_fin_rad = elevator_deg * 3.14159265358979323846 / 180.0;
  s.metrics.heading_end_s = duration_s;
  s.metrics.depth_end_s = duration_s;
  return s;
}

}  // namespace auvsim::test

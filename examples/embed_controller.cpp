// The smallest use: the Autopilot outside the simulator, as a vehicle's real-time loop would
// run it. Each tick: read the sensors into a Measurement, call update(), send the saturated
// fin commands and the propeller speed to the actuators. The same object runs in the
// simulator, so what was tested there is what runs here.
//
// Build: part of the normal build (target example_embed_controller), or against an installed
// auvsim with find_package(auvsim) (examples/CMakeLists.txt).
#include <cstdio>
#include <exception>

#include "auvsim/control/autopilot.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/io/vehicle_file.hpp"

int main(int argc, char** argv) {
  using namespace auvsim;
  try {
    const Vehicle vehicle =
        load_vehicle(argc > 1 ? argv[1] : AUVSIM_EXAMPLE_DATA_DIR "/vehicles/sprite200.toml");
    AutopilotConfig config;  // Table 2 and 3 gains unless changed in config.heading.gains ...
    config.control_period_s = 0.01;
    config.heading.type = ControllerType::bismc;
    config.depth.type = ControllerType::bismc;
    config.guidance.heading =
        ReferenceSchedule(ReferenceSchedule::Kind::steps, {0.0}, {deg_to_rad(20.0)});
    config.guidance.depth = ReferenceSchedule(ReferenceSchedule::Kind::steps, {0.0}, {5.0});
    config.propeller_rpm = 1200;
    Autopilot autopilot(config, vehicle);

    // One tick of a vehicle cruising at 2.5 m/s, 5° off a 20° heading, 1 m above 5 m depth.
    Measurement m;
    m.time_s = 0;
    m.u_mps = 2.5;
    m.psi_rad = deg_to_rad(15.0);
    m.z_m = 4.0;
    const AutopilotOutput out = autopilot.update(m);
    std::printf("yaw moment %.3f N·m -> rudder command %.2f deg\n", out.yaw_moment_Nm,
                rad_to_deg(out.command.rudder_rad));
    std::printf("pitch moment %.3f N·m -> elevator command %.2f deg (theta_d %.1f deg)\n",
                out.pitch_moment_Nm, rad_to_deg(out.command.elevator_rad),
                rad_to_deg(out.theta_reference_rad));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 2;
  }
  return 0;
}

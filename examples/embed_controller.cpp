// The smallest use: one BISMC heading controller outside the simulator, as an autopilot would
// run it on a vehicle. Each tick: read the sensors into a Measurement, call update(), turn the
// demanded moment into a fin command with the inverse fin relation, send it to the servo.
//
// Build: part of the normal build (target example_embed_controller).
#include <cstdio>

#include "auvsim/actuators.hpp"
#include "auvsim/control/controller.hpp"
#include "auvsim/util.hpp"
#include "auvsim/vehicle.hpp"

int main(int argc, char** argv) {
  using namespace auvsim;
  const Vehicle vehicle =
      load_vehicle(argc > 1 ? argv[1] : AUVSIM_SOURCE_DIR "/data/vehicles/sprite200.toml");
  ControllerSpec spec;
  spec.type = "bismc";  // Table 2 gains; add GainEntry overrides to spec.gains to change them
  auto heading = make_heading_controller(spec, vehicle);

  // One tick of a vehicle cruising at 2.5 m/s, 5° off a 20° heading reference.
  Measurement m;
  m.u_mps = 2.5;
  m.psi_rad = deg_to_rad(15.0);
  const ReferenceSample psi_ref{deg_to_rad(20.0), 0.0, 0.0};
  const double dt_s = 0.01;
  const double moment_Nm = heading->update(m, psi_ref, dt_s);
  const double command_rad = saturate_fin_command(
      vehicle.servo,
      fin_angle_for_moment(vehicle.rudder, vehicle.water_density_kg_m3, m.u_mps, moment_Nm) /
          vehicle.servo.gain);
  std::printf("yaw moment %.3f N·m -> rudder command %.2f deg\n", moment_Nm,
              rad_to_deg(command_rad));
  return 0;
}

#include "auvsim/sim/simulator.hpp"

namespace auvsim {

// The Sprite 200 simulator is compiled once here; other models instantiate the templates in
// sim/simulator.hpp where they are used.
template class BasicSimulator<Sprite200Model>;

Simulator make_simulator(const Scenario& scenario) {
  if (scenario.six_dof_plant) {
    throw InputError(scenario.file, 0, "vehicle",
                     "names a 6-DOF plant ('" + scenario.six_dof_plant->name +
                         "'), which this Sprite 200 simulator does not step; simulate() and "
                         "campaigns run it");
  }
  validate_scenario(scenario);
  return Simulator(Sprite200Model(scenario.vehicle), scenario.current, scenario.seed,
                   scenario.autopilot_config(), scenario.timing, scenario.initial,
                   scenario.autopilot_vehicle ? &*scenario.autopilot_vehicle : nullptr,
                   scenario.sensors);
}

}  // namespace auvsim

#include "auvsim/sim/simulator.hpp"

namespace auvsim {

// The Sprite 200 simulator is compiled once here; other models instantiate the templates in
// sim/simulator.hpp where they are used.
template class BasicSimulator<Sprite200Model>;

Simulator make_simulator(const Scenario& scenario) {
  validate_scenario(scenario);
  return Simulator(Sprite200Model(scenario.vehicle), scenario.current, scenario.seed,
                   scenario.autopilot_config(), scenario.timing, scenario.initial,
                   scenario.autopilot_vehicle ? &*scenario.autopilot_vehicle : nullptr,
                   scenario.sensors);
}

}  // namespace auvsim

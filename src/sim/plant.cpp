#include "auvsim/sim/plant.hpp"

namespace auvsim {

// The Sprite 200 plant is compiled once here; other models instantiate the template in
// sim/plant.hpp where they are used.
template class BasicPlant<Sprite200Model>;

Plant make_plant(const Scenario& scenario) {
  validate_scenario(scenario);
  return Plant(Sprite200Model(scenario.vehicle), scenario.current, scenario.seed, scenario.timing,
               scenario.initial, scenario.sensors);
}

}  // namespace auvsim

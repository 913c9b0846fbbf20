#include "auvsim/sim/turning_test.hpp"

#include "auvsim/core/numeric.hpp"

namespace auvsim {

TurningRun run_turning_test(Scenario scenario, double rudder_deg) {
  scenario.heading.type = ControllerType::fixed;
  scenario.heading.fixed_fin_rad = deg_to_rad(rudder_deg);
  scenario.timing.log_period_s = scenario.timing.control_period_s;  // the measures need every tick
  TurningRun run;
  run.result = simulate(scenario);
  run.measures = turning_measures(run.result.trace, rudder_deg);
  return run;
}

}  // namespace auvsim

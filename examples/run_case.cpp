// A whole paper case from code: load a scenario, pick a controller family, run, read metrics.
//
// Build: part of the normal build (target example_run_case).
#include <cstdio>
#include <string>

#include "auvsim/scenario.hpp"
#include "auvsim/simulation.hpp"

int main(int argc, char** argv) {
  using namespace auvsim;
  const std::string file = argc > 1 ? argv[1] : AUVSIM_SOURCE_DIR "/data/scenarios/case2.toml";
  const std::string family = argc > 2 ? argv[2] : "bismc";
  try {
    Scenario scenario = load_scenario(file);
    select_controller_family(scenario, family, family);
    const SimulationResult result = simulate(scenario);
    std::printf("%s with %s: heading IAE %.1f deg·s, depth IAE %.1f m·s, final depth %.2f m\n",
                scenario.name.c_str(), family.c_str(), result.metrics.heading_deg.IAE,
                result.metrics.depth_m.IAE, result.trace.back().state[kZ]);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 2;
  }
  return 0;
}

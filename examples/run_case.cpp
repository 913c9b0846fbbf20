// A whole paper case from code: load a scenario, pick a controller family, run, read metrics.
//
// Build: part of the normal build (target example_run_case), or against an installed auvsim.
#include <cstdio>
#include <string>

#include "auvsim/io/scenario_file.hpp"
#include "auvsim/sim/simulate.hpp"

int main(int argc, char** argv) {
  using namespace auvsim;
  const std::string file = argc > 1 ? argv[1] : AUVSIM_EXAMPLE_DATA_DIR "/scenarios/case2.toml";
  const std::string family = argc > 2 ? argv[2] : "bismc";
  try {
    Scenario scenario = load_scenario(file);
    const auto type = parse_controller_type(family);
    if (!type) {
      std::fprintf(stderr, "error: unknown controller family '%s'\n", family.c_str());
      return 2;
    }
    select_controller_family(scenario, *type, *type);
    const SimulationResult result = simulate(scenario);
    std::printf("%s with %s: heading IAE %.1f deg·s, depth IAE %.1f m·s, final depth %.2f m\n",
                scenario.name.c_str(), family.c_str(), result.metrics.heading_deg.IAE,
                result.metrics.depth_m.IAE, result.trace.back().vehicle.z_m);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 2;
  }
  return 0;
}

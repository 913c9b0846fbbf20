// auvsim run SCENARIO --out DIR: one scenario, its trace and summary.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "auvsim/io/outputs.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/sim/simulate.hpp"
#include "command.hpp"

namespace auvsim::cli {

int run_command(const RunOptions& o) {
  check_output_folder("--out", o.out_dir, {"trace.csv", "summary.json"});
  const Scenario scenario = load_scenario(o.scenario_path);
  const auto start = std::chrono::steady_clock::now();
  const SimulationResult result = simulate(scenario);  // a divergence names the file
  const double elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  write_run_outputs(o.out_dir, scenario, result);
  const RunMetrics& m = result.metrics;
  fmt::print("{}: {} s simulated in {:.1f} ms ({} samples), heading {} / depth {}\n", scenario.name,
             scenario.timing.duration_s, elapsed_ms, result.trace.size(),
             to_string(scenario.heading.type), to_string(scenario.depth.type));
  fmt::print("  heading  IAE {:.2f} deg·s  AVE {:.3f} deg  ITAE {:.4g} deg·s²  ASSE {:.3f} deg\n",
             m.heading_deg.IAE, m.heading_deg.AVE, m.heading_deg.ITAE, m.heading_deg.ASSE);
  fmt::print("  depth    IAE {:.2f} m·s    AVE {:.3f} m    ITAE {:.4g} m·s²    ASSE {:.3f} m\n",
             m.depth_m.IAE, m.depth_m.AVE, m.depth_m.ITAE, m.depth_m.ASSE);
  const std::filesystem::path out(o.out_dir);
  fmt::print("  wrote {} and {}\n", (out / "trace.csv").string(), (out / "summary.json").string());
  return 0;
}

}  // namespace auvsim::cli

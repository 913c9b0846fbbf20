// auvsim run SCENARIO [--vehicle FILE] --out DIR: one scenario, its trace and summary; a
// --vehicle replaces the scenario's, and a 6-DOF one (dynamics = "prestero-6dof") becomes the
// plant, its 5-DOF view what the autopilot reads (sim/simulate.hpp, simulate_six_dof).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <optional>

#include "auvsim/core/error.hpp"
#include "auvsim/io/outputs.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/io/six_dof_vehicle_file.hpp"
#include "auvsim/io/vehicle_file.hpp"
#include "auvsim/sim/simulate.hpp"
#include "command.hpp"

namespace auvsim::cli {

int run_command(const RunOptions& o) {
  check_output_folder("--out", o.out_dir, {"trace.csv", "summary.json"});
  Scenario scenario = load_scenario(o.scenario_path);
  std::optional<SixDofVehicle> six_dof;
  if (!o.vehicle_path.empty()) {
    if (is_six_dof_vehicle_file(o.vehicle_path)) {
      six_dof = load_six_dof_vehicle(o.vehicle_path);
      try {
        scenario = with_six_dof_plant(std::move(scenario), *six_dof);
      } catch (const InvalidParameterError& error) {
        throw InputError(o.vehicle_path, 0, error.error().key, error.error().message);
      }
    } else {
      scenario.vehicle = load_vehicle(o.vehicle_path);
    }
    validate_scenario(scenario);
  }
  const auto start = std::chrono::steady_clock::now();
  // A divergence names the scenario file.
  const SimulationResult result =
      six_dof ? simulate_six_dof(scenario, *six_dof) : simulate(scenario);
  const double elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  write_run_outputs(o.out_dir, scenario, result);
  const RunMetrics& m = result.metrics;
  if (six_dof)
    fmt::print("{}: 6-DOF plant '{}' ({})\n", scenario.name, six_dof->name, o.vehicle_path);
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

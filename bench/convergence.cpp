// The step-convergence table of docs/performance.md: every metric of the four paper cases and
// three controllers at plant steps of 10 and 5 ms against 2.5 ms (control period 10 ms), and,
// for comparison, the effect of running the autopilot at 20 ms instead of 10 ms (a change of
// the controller, not of the integration); then the sensitivity table: over runs whose initial
// heading differs by whole µrad, how far each metric spreads at the 10 ms step, how far halving
// the step moves one member and the ensemble mean, and the bound ConvergenceTest puts on the
// mean (the metric nearest its bound is shown). Run: build/release/bench/auvsim_convergence
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "auvsim/control/factory.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/sim/simulate.hpp"

namespace {

using namespace auvsim;

/// The name of metric i of run_metric_values().
const char* metric_name(std::size_t i) { return run_metric_fields()[i].name.data(); }

/// The largest change of any metric, relative to the reference with the convergence test's
/// floor (a metric below 0.1 of its unit is compared with 0.1).
struct Change {
  double relative = 0;
  const char* metric = "";
};
Change worst_change(const RunMetrics& reference, const RunMetrics& other) {
  const std::vector<double> a = run_metric_values(reference), b = run_metric_values(other);
  Change worst;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double change = std::abs(b[i] - a[i]) / std::max(std::abs(a[i]), 0.1);
    if (change > worst.relative) worst = {change, metric_name(i)};
  }
  return worst;
}

RunMetrics metrics_at(Scenario scenario, double plant_step_s, double control_period_s) {
  scenario.timing.plant_step_s = plant_step_s;
  scenario.timing.control_period_s = control_period_s;
  scenario.timing.log_period_s = control_period_s;
  SimulationOptions metrics_only;
  metrics_only.keep_trace = false;
  return simulate(scenario, metrics_only).metrics;
}

Scenario paper_case(int number, const char* family) {
  Scenario scenario = load_scenario((std::filesystem::path(AUVSIM_SOURCE_DIR) / "data/scenarios" /
                                     ("case" + std::to_string(number) + ".toml"))
                                        .string());
  const ControllerType type = *parse_controller_type(family);
  select_controller_family(scenario, type, type);
  return scenario;
}

/// The sensitivity table, as ConvergenceTest: an ensemble of initial headings 1 µrad apart
/// (9 members, 25 for SMC), steps 10 ms and 5 ms.
void print_sensitivity_table() {
  std::printf(
      "\n| case | controller | members | spread (sd) at 10 ms | largest change of a member | "
      "largest change of the ensemble mean | its bound, 0.1 %% + 3 standard errors |\n"
      "|---|---|---|---|---|---|---|\n");
  for (int number = 1; number <= 4; ++number) {
    for (const char* family : {"bc", "smc", "bismc"}) {
      const int members = std::string(family) == "smc" ? 25 : 9;
      std::vector<std::vector<double>> coarse_values, fine_values;
      for (int member = 0; member < members; ++member) {
        Scenario scenario = paper_case(number, family);
        scenario.initial.psi_rad += (member - members / 2) * 1e-6;
        coarse_values.push_back(run_metric_values(metrics_at(scenario, 0.01, 0.01)));
        fine_values.push_back(run_metric_values(metrics_at(scenario, 0.005, 0.01)));
      }
      Change spread, member_change, mean_change;
      double mean_bound = 0, worst_ratio = -1;
      for (std::size_t i = 0; i < run_metric_fields().size(); ++i) {
        double mean_coarse = 0, mean_fine = 0;
        for (int k = 0; k < members; ++k) {
          mean_coarse += coarse_values[k][i] / members;
          mean_fine += fine_values[k][i] / members;
        }
        const double scale = std::max(std::abs(mean_fine), 0.1);
        double coarse_variance = 0, change_variance = 0;
        for (int k = 0; k < members; ++k) {
          const double c = coarse_values[k][i] - mean_coarse;
          const double d = coarse_values[k][i] - fine_values[k][i] - (mean_coarse - mean_fine);
          coarse_variance += c * c / (members - 1);
          change_variance += d * d / (members - 1);
          const double change = std::abs(coarse_values[k][i] - fine_values[k][i]) / scale;
          if (change > member_change.relative) member_change = {change, metric_name(i)};
        }
        const double sd = std::sqrt(coarse_variance) / scale;
        if (sd > spread.relative) spread = {sd, metric_name(i)};
        const double change = std::abs(mean_coarse - mean_fine) / scale;
        const double bound =
            (1e-3 * scale + 1e-4 + 3 * std::sqrt(change_variance / members)) / scale;
        if (change / bound > worst_ratio) {
          worst_ratio = change / bound;
          mean_change = {change, metric_name(i)};
          mean_bound = bound;
        }
      }
      std::printf("| %d | %s | %d | %.2e (%s) | %.2e (%s) | %.2e (%s) | %.2e |\n", number, family,
                  members, spread.relative, spread.metric, member_change.relative,
                  member_change.metric, mean_change.relative, mean_change.metric, mean_bound);
    }
  }
}

}  // namespace

int main() {
  std::printf(
      "| case | controller | step 10 ms vs 2.5 ms | step 5 ms vs 2.5 ms | autopilot at 20 ms "
      "vs 10 ms |\n|---|---|---|---|---|\n");
  double worst10 = 0, worst5 = 0;
  for (int number = 1; number <= 4; ++number) {
    for (const char* family : {"bc", "smc", "bismc"}) {
      const Scenario scenario = paper_case(number, family);
      const RunMetrics reference = metrics_at(scenario, 0.0025, 0.01);
      const Change at10 = worst_change(reference, metrics_at(scenario, 0.01, 0.01));
      const Change at5 = worst_change(reference, metrics_at(scenario, 0.005, 0.01));
      const Change slow_autopilot =
          worst_change(metrics_at(scenario, 0.01, 0.01), metrics_at(scenario, 0.01, 0.02));
      worst10 = std::max(worst10, at10.relative);
      worst5 = std::max(worst5, at5.relative);
      std::printf("| %d | %s | %.2e (%s) | %.2e (%s) | %.2e (%s) |\n", number, family,
                  at10.relative, at10.metric, at5.relative, at5.metric, slow_autopilot.relative,
                  slow_autopilot.metric);
    }
  }
  std::printf(
      "\nLargest change of any metric: %.2e at 10 ms, %.2e at 5 ms (relative, floor "
      "0.1 of the metric's unit).\n",
      worst10, worst5);
  print_sensitivity_table();
  return 0;
}

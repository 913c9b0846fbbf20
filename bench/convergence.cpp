// The step-convergence table of docs/performance.md: every metric of the four paper cases and
// three controllers at plant steps of 10 and 5 ms against 2.5 ms (control period 10 ms), and,
// for comparison, the effect of running the autopilot at 20 ms instead of 10 ms (a change of
// the controller, not of the integration); then the sensitivity table: over nine runs whose
// initial heading differs by −4 … +4 µrad, how far each metric spreads at the 10 ms step and how
// far halving the step moves it (the median and the largest member), which is what
// ConvergenceTest checks. Run: build/release/bench/auvsim_convergence
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "auvsim/control/factory.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/sim/simulate.hpp"

namespace {

using namespace auvsim;

const char* const kMetricNames[] = {"heading IAE", "heading AVE", "heading ITAE", "heading ASSE",
                                    "depth IAE",   "depth AVE",   "depth ITAE",   "depth ASSE",
                                    "rudder TV",   "rudder sat.", "elevator TV",  "elevator sat."};

std::vector<double> metric_values(const RunMetrics& m) {
  std::vector<double> out;
  for (const TrackingMetrics& t : {m.heading_deg, m.depth_m}) {
    out.insert(out.end(), {t.IAE, t.AVE, t.ITAE, t.ASSE});
  }
  for (const FinMetrics& f : {m.rudder, m.elevator}) {
    out.insert(out.end(), {f.total_variation_degps, f.saturated_fraction});
  }
  return out;
}

/// The largest change of any metric, relative to the reference with the convergence test's
/// floor (a metric below 0.1 of its unit is compared with 0.1).
struct Change {
  double relative = 0;
  const char* metric = "";
};
Change worst_change(const RunMetrics& reference, const RunMetrics& other) {
  const std::vector<double> a = metric_values(reference), b = metric_values(other);
  Change worst;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double change = std::abs(b[i] - a[i]) / std::max(std::abs(a[i]), 0.1);
    if (change > worst.relative) worst = {change, kMetricNames[i]};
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
  Scenario scenario = load_scenario(std::string(AUVSIM_SOURCE_DIR) + "/data/scenarios/case" +
                                    std::to_string(number) + ".toml");
  const ControllerType type = *parse_controller_type(family);
  select_controller_family(scenario, type, type);
  return scenario;
}

/// The sensitivity table: a 1 µrad ensemble of initial headings, step 10 ms and 5 ms.
void print_sensitivity_table() {
  constexpr int kMembers = 9;
  std::printf(
      "\n| case | controller | spread over the ensemble at 10 ms | step change, median member "
      "| step change, largest member |\n|---|---|---|---|---|\n");
  for (int number = 1; number <= 4; ++number) {
    for (const char* family : {"bc", "smc", "bismc"}) {
      std::vector<std::vector<double>> coarse_values, changes(std::size(kMetricNames));
      for (int member = 0; member < kMembers; ++member) {
        Scenario scenario = paper_case(number, family);
        scenario.initial.psi_rad += (member - kMembers / 2) * 1e-6;
        const RunMetrics coarse = metrics_at(scenario, 0.01, 0.01);
        const std::vector<double> a = metric_values(coarse),
                                  b = metric_values(metrics_at(scenario, 0.005, 0.01));
        for (std::size_t i = 0; i < a.size(); ++i) {
          changes[i].push_back(std::abs(b[i] - a[i]) / std::max(std::abs(b[i]), 0.1));
        }
        coarse_values.push_back(a);
      }
      Change spread, median, largest;
      for (std::size_t i = 0; i < std::size(kMetricNames); ++i) {
        double lo = coarse_values[0][i], hi = lo;
        for (const std::vector<double>& v : coarse_values) {
          lo = std::min(lo, v[i]);
          hi = std::max(hi, v[i]);
        }
        const double relative_spread = (hi - lo) / std::max(std::abs(hi), 0.1);
        std::vector<double>& c = changes[i];
        std::sort(c.begin(), c.end());
        if (relative_spread > spread.relative) spread = {relative_spread, kMetricNames[i]};
        if (c[kMembers / 2] > median.relative) median = {c[kMembers / 2], kMetricNames[i]};
        if (c.back() > largest.relative) largest = {c.back(), kMetricNames[i]};
      }
      std::printf("| %d | %s | %.2e (%s) | %.2e (%s) | %.2e (%s) |\n", number, family,
                  spread.relative, spread.metric, median.relative, median.metric, largest.relative,
                  largest.metric);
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

// simulate(): the convenience for one whole run of a scenario — a Simulator with a
// TraceRecorder at the scenario's log period and a MetricsAccumulator, run to the end.
#pragma once

#include <optional>
#include <vector>

#include "auvsim/analysis/metrics.hpp"
#include "auvsim/analysis/path_metrics.hpp"
#include "auvsim/core/error.hpp"  // InputError, thrown by the functions below
#include "auvsim/guidance/guidance.hpp"
#include "auvsim/model/prestero6dof.hpp"
#include "auvsim/sim/record.hpp"
#include "auvsim/sim/scenario.hpp"

namespace auvsim {

struct SimulationOptions {
  bool keep_trace = true;  ///< false: metrics only, no records kept
};

struct SimulationResult {
  std::vector<LogRecord> trace;  ///< every log_period_s from 0, and the last tick
  RunMetrics metrics;
  /// The guidance law's log fields: the names of each record's guidance_log values.
  std::vector<GuidanceLogField> guidance_fields;
  /// The path-following metrics where the law follows a path (analysis/path_metrics.hpp).
  std::optional<PathMetrics> path;
};

/// What the metrics of a scenario's run need to know: the scenario's windows and fin limit, and
/// the reference segments `guidance` reports (the law the run's Autopilot runs).
MetricsSpec metrics_spec(const Scenario& scenario, const Guidance& guidance);
/// metrics_spec for the scenario's own guidance, its reference schedules.
MetricsSpec metrics_spec(const Scenario& scenario);
/// The streaming metrics of a scenario's run: its metrics_spec, the run ending at its last tick.
MetricsAccumulator metrics_accumulator(const Scenario& scenario, const Guidance& guidance);
MetricsAccumulator metrics_accumulator(const Scenario& scenario);

/// The path-metrics sink of a scenario's run where its guidance law follows its path, else none.
std::optional<PathMetricsAccumulator> path_metrics_accumulator(const Scenario& scenario);

/// Runs a scenario on its plant (the Sprite 200 model of scenario.vehicle, or
/// scenario.six_dof_plant). Throws InputError for an invalid scenario, SimulationError when the
/// state becomes non-finite or leaves the physical bounds (naming the time and the variable).
/// `sinks` are called at every tick beside the trace recorder and the metrics.
SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options = {},
                          const std::vector<TickSink*>& sinks = {});

/// The scenario on a 6-DOF plant (model/six_dof_model.hpp): six_dof_plant set and its vehicle
/// replaced by the plant's 5-DOF view (autopilot_view at the scenario's propeller rpm), what
/// the Autopilot reads, its fin limit for the metrics. Throws InvalidParameterError as
/// autopilot_view does.
Scenario with_six_dof_plant(Scenario scenario, const SixDofVehicle& plant);

/// simulate() of the scenario with `plant` as its six_dof_plant: the same current, guidance,
/// controllers, timing, sensors and metrics; the Autopilot reads scenario.vehicle
/// (with_six_dof_plant gives the plant's view) or autopilot_vehicle where set.
SimulationResult simulate_six_dof(const Scenario& scenario, const SixDofVehicle& plant,
                                  const SimulationOptions& options = {},
                                  const std::vector<TickSink*>& sinks = {});

}  // namespace auvsim

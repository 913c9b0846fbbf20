// simulate(): the convenience for one whole run of a scenario — a Simulator with a
// TraceRecorder at the scenario's log period and a MetricsAccumulator, run to the end.
#pragma once

#include <vector>

#include "auvsim/analysis/metrics.hpp"
#include "auvsim/core/error.hpp"  // InputError, thrown by the functions below
#include "auvsim/sim/record.hpp"
#include "auvsim/sim/scenario.hpp"

namespace auvsim {

struct SimulationOptions {
  bool keep_trace = true;  ///< false: metrics only, no records kept
};

struct SimulationResult {
  std::vector<LogRecord> trace;  ///< every log_period_s from 0, and the last tick
  RunMetrics metrics;
};

/// What the metrics of a scenario's run need to know (windows, reference segments, fin limit).
MetricsSpec metrics_spec(const Scenario& scenario);

/// Runs a scenario. Throws InputError for an invalid scenario, SimulationError when the state
/// becomes non-finite or leaves the physical bounds (naming the time and the variable).
/// `sinks` are called at every tick beside the trace recorder and the metrics.
SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options = {},
                          const std::vector<TickSink*>& sinks = {});

}  // namespace auvsim

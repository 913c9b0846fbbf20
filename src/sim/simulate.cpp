#include "auvsim/sim/simulate.hpp"

#include "auvsim/core/error.hpp"
#include "auvsim/guidance/guidance_registry.hpp"
#include "auvsim/model/six_dof_model.hpp"
#include "auvsim/sim/simulator.hpp"
#include "auvsim/sim/trace_recorder.hpp"

namespace auvsim {

MetricsSpec metrics_spec(const Scenario& s, const Guidance& guidance) {
  MetricsSpec spec;
  spec.heading_start_s = s.metrics.heading_start_s;
  spec.heading_end_s = s.metrics.heading_end_s;
  spec.depth_start_s = s.metrics.depth_start_s;
  spec.depth_end_s = s.metrics.depth_end_s;
  spec.asse_tail_fraction = s.metrics.asse_tail_fraction;
  ReferenceSegments segments = guidance.reference_segments();
  spec.heading_reference_times_s = std::move(segments.heading_starts_s);
  spec.depth_reference_times_s = std::move(segments.depth_starts_s);
  spec.heading_reference_steps = segments.heading_steps;
  spec.depth_reference_steps = segments.depth_steps;
  spec.rudder_max_angle_rad = s.vehicle.servo.rudder_limit_rad();
  spec.elevator_max_angle_rad = s.vehicle.servo.elevator_limit_rad();
  return spec;
}

MetricsSpec metrics_spec(const Scenario& s) { return metrics_spec(s, *make_guidance(s.guidance)); }

MetricsAccumulator metrics_accumulator(const Scenario& s, const Guidance& guidance) {
  return MetricsAccumulator(metrics_spec(s, guidance),
                            static_cast<double>(s.timing.ticks()) * s.timing.control_period_s);
}

MetricsAccumulator metrics_accumulator(const Scenario& s) {
  return metrics_accumulator(s, *make_guidance(s.guidance));
}

std::optional<PathMetricsAccumulator> path_metrics_accumulator(const Scenario& s) {
  const GuidanceLaw* law = find_guidance_law(s.guidance.law);
  if (law == nullptr || !law->follows_path) return std::nullopt;
  return PathMetricsAccumulator(s.guidance.path);
}

namespace {

/// A whole run of a scenario on `simulator`: its metrics, its trace if kept, the extra sinks;
/// a SimulationError names the scenario file.
template <class Simulator>
SimulationResult run_whole(Simulator& simulator, const Scenario& scenario,
                           const SimulationOptions& options, const std::vector<TickSink*>& sinks) {
  MetricsAccumulator metrics = metrics_accumulator(scenario, simulator.autopilot().guidance());
  TraceRecorder trace(scenario.timing.log_stride(), options.keep_trace ? simulator.ticks() + 1 : 0);
  simulator.add_sink(metrics);
  if (options.keep_trace) simulator.add_sink(trace);
  std::optional<PathMetricsAccumulator> path = path_metrics_accumulator(scenario);
  if (path) simulator.add_sink(*path);
  for (TickSink* sink : sinks) simulator.add_sink(*sink);
  try {
    simulator.run();
  } catch (const SimulationError& error) {
    // Every caller (run, turn, reproduce, calibrate) then names the scenario file.
    throw error.in_file_if_unnamed(scenario.file);
  }
  const std::span<const GuidanceLogField> fields = simulator.autopilot().guidance().log_fields();
  SimulationResult result{trace.take(),
                          metrics.result(),
                          {fields.begin(), fields.end()},
                          path ? std::optional<PathMetrics>(path->result()) : std::nullopt};
  if (result.path) result.metrics.path = summary_of(*result.path);
  return result;
}

}  // namespace

SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options,
                          const std::vector<TickSink*>& sinks) {
  // The one place a run chooses its plant.
  if (scenario.six_dof_plant) {
    validate_scenario(scenario);
    BasicSimulator<SixDofModel> simulator(
        SixDofModel(*scenario.six_dof_plant, scenario.vehicle), scenario.current, scenario.seed,
        scenario.autopilot_config(), scenario.timing, scenario.initial,
        scenario.autopilot_vehicle ? &*scenario.autopilot_vehicle : nullptr, scenario.sensors);
    return run_whole(simulator, scenario, options, sinks);
  }
  Simulator simulator = make_simulator(scenario);
  return run_whole(simulator, scenario, options, sinks);
}

Scenario with_six_dof_plant(Scenario scenario, const SixDofVehicle& plant) {
  scenario.vehicle = autopilot_view(plant, scenario.propeller_rpm);
  scenario.six_dof_plant = plant;
  return scenario;
}

SimulationResult simulate_six_dof(const Scenario& scenario, const SixDofVehicle& plant,
                                  const SimulationOptions& options,
                                  const std::vector<TickSink*>& sinks) {
  Scenario on_plant = scenario;
  on_plant.six_dof_plant = plant;
  return simulate(on_plant, options, sinks);
}

}  // namespace auvsim

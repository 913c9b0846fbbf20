#include "auvsim/sim/simulator.hpp"

#include <cmath>
#include <stdexcept>

namespace auvsim {

template <VehicleModel Model>
void BasicSimulator<Model>::step() {
  if (done_) throw std::logic_error("Simulator::step: the run is already finished");
  const double t = time_s();
  const Vector3 current_I = current_at_(t);
  const Measurement m = model_.measure(state_, current_I, t);
  const AutopilotOutput decision = autopilot_.update(m);
  const typename Model::Input input = model_.input(decision.command);

  LogRecord& record = record_;
  record.tick = tick_;
  record.time_s = t;
  record.vehicle = model_.log(state_, m);
  record.psi_reference_rad = decision.heading_reference.value;
  record.z_reference_m = decision.depth_reference.value;
  record.theta_reference_rad = decision.theta_reference_rad;
  record.rudder_command_rad = decision.command.rudder_rad;
  record.elevator_command_rad = decision.command.elevator_rad;
  record.thrust_N = input.thrust_N;
  record.current_I = current_I;
  record.current_speed_mps = current_at_.field().speed_mps(t);
  for (TickSink* sink : sinks_) sink->on_tick(record);

  if (tick_ == ticks_) {
    done_ = true;
    for (TickSink* sink : sinks_) sink->on_finish();
    return;
  }
  for (int k = 0; k < substeps_; ++k) {
    state_ = rk4_step(model_, state_, input, current_at_, t + k * step_s_, step_s_);
  }
  model_.check(state_, t + timing_.control_period_s);
  ++tick_;
}

template <VehicleModel Model>
void BasicSimulator<Model>::advance_to(double t_s) {
  // Half a tick of slack: advance_to(1.0) reaches the tick at 1.0 s even if 1.0 / dt rounds low.
  while (!done_ && time_s() < t_s - 0.5 * timing_.control_period_s) step();
}

template class BasicSimulator<Sprite200Model>;

Simulator make_simulator(const Scenario& scenario) {
  validate_scenario(scenario);
  return Simulator(Sprite200Model(scenario.vehicle), scenario.current, scenario.seed,
                   scenario.autopilot_config(), scenario.timing, scenario.initial);
}

}  // namespace auvsim

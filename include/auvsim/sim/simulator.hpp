// The Simulator: the closed loop of one run, its plant (sim/plant.hpp: the model state, the
// current, the sensors, like MuJoCo's mjData or Drake's Context) driven by its Autopilot, every
// control tick handed to its sinks. One control tick k
// at t_k = k · control_period_s (before the first, every sink's on_start with the guidance
// law's log fields):
//   current v_c(t_k) → model.measure → (sensor errors) → Autopilot.update (guidance →
//   controllers → fin allocation) → LogRecord → every sink's on_tick
//   → RK4 substeps of the model derivative with the command held (current at each stage time;
//     a substep that contains the current's switch-on is split there, so the current starts
//     exactly at its start time) → model.project (fin stops) → model.check (throws SimulationError)
//     → tick k + 1.
// The last tick (t = duration) is measured, decided and logged but not integrated; then the
// sinks' on_finish is called.
//
// Re-entrant: no global state; the same scenario and seed give bit-identical runs. The
// derivative is called through the model's type (no virtual dispatch); the loop does not
// allocate.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <variant>
#include <vector>

#include "auvsim/control/autopilot.hpp"
#include "auvsim/environment/current.hpp"
#include "auvsim/model/sprite200.hpp"
#include "auvsim/model/vehicle_model.hpp"
#include "auvsim/sim/plant.hpp"
#include "auvsim/sim/record.hpp"
#include "auvsim/sim/scenario.hpp"
#include "auvsim/sim/sensor_noise.hpp"

namespace auvsim {

template <VehicleModel Model>
class BasicSimulator {
 public:
  using State = typename Model::State;
  using StageBase = typename StageBaseOf<Model>::type;

  /// Throws InvalidParameterError for an invalid current, timing or gains. The autopilot's
  /// model-based laws and fin allocation assume `autopilot_vehicle`, or the plant's vehicle
  /// where it is null (a model error is a plant that differs from it). `sensors` adds errors
  /// to what the autopilot measures (keyed by `seed` and the tick; none by default).
  BasicSimulator(Model model, const CurrentConfig& current, std::uint64_t seed,
                 const AutopilotConfig& autopilot, const Timing& timing,
                 const InitialCondition& initial, const Vehicle* autopilot_vehicle = nullptr,
                 const SensorNoise& sensors = {})
      : plant_(std::move(model), current, seed, timing, initial, sensors),
        autopilot_(autopilot, autopilot_vehicle ? *autopilot_vehicle : plant_.model().params()) {}

  /// Adds an observer (not owned: it must outlive the run). Call before the first step.
  void add_sink(TickSink& sink) { sinks_.push_back(&sink); }

  /// One control tick: log tick k, then integrate to t_{k+1}. At the last tick: log it and
  /// finish (done() becomes true). Throws std::logic_error when done.
  void step();
  /// step() in its three parts, for a driver that integrates several simulators' plants
  /// together (sim/lockstep.hpp); step() is begin_step, integrate_step, end_step. Each tick
  /// that begin_step plans must be integrated and ended before the next begins; out of that
  /// order they throw std::logic_error.
  struct TickPlan {
    typename Model::Input input;  ///< held over the tick
    StageBase base;               ///< the stage base of the tick's state (StageBaseOf)
    double start_s = 0;           ///< the tick's time
  };
  /// Measures, decides and logs the tick; at the last tick finishes the run (done() becomes
  /// true, the sinks' on_finish is called) and returns nothing. Throws std::logic_error when
  /// done.
  std::optional<TickPlan> begin_step();
  /// begin_step in its two parts, for a driver that runs several simulators' autopilots in
  /// lanes (control/autopilot_lanes.hpp): begin_step() is
  /// plan_step(sensed, autopilot().update(sensed.sensed)) with sensed = measure_step().
  struct TickSensed {
    Measurement truth;   ///< what perfect sensors give (logged, and the metrics')
    Measurement sensed;  ///< what the autopilot sees (with the sensors' errors)
    StageBase base;      ///< the stage base of the tick's state (StageBaseOf)
  };
  /// The tick's measurement. Throws std::logic_error when done or while a tick is planned.
  TickSensed measure_step();
  /// Logs the tick with the autopilot's decision for measure_step's measurement and plans it,
  /// or at the last tick finishes the run and returns nothing.
  std::optional<TickPlan> plan_step(const TickSensed& sensed, const AutopilotOutput& decision);
  /// Integrates the planned tick to the next one, as step() does.
  void integrate_step(const TickPlan& plan);
  /// Checks the integrated state (throws SimulationError) and moves to the next tick.
  void end_step();
  /// end_step with the state integrated outside (a plain step of the plant,
  /// Plant::plain_step_current_on).
  void end_step(const State& integrated) {
    if (!planned_ || integrated_) {
      throw std::logic_error("Simulator::end_step: no planned tick, or it was integrated here");
    }
    plant_.set_state(integrated);
    end_step();
  }
  /// end_step(integrated) with the stage base of `integrated` given, computed elsewhere with
  /// model().stage_base's bits (a lockstep block's lanes): the next tick's begin_step takes it
  /// instead of computing it, if the plant's state is then still `integrated` to the bit.
  void end_step(const State& integrated, const StageBase& base) requires StagedVehicleModel<Model> {
    end_step(integrated);
    given_base_ = base;
    given_base_state_ = integrated;
  }

  /// Steps until time_s() ≥ t_s or the run is done.
  void advance_to(double t_s);
  /// Steps to the end of the run.
  void run() {
    while (!done_) step();
  }

  bool done() const { return done_; }
  std::size_t tick() const { return plant_.tick(); }
  std::size_t ticks() const { return plant_.ticks(); }
  /// Time of the current state [s] (tick · control period, so long runs do not drift).
  double time_s() const { return plant_.time_s(); }
  const State& state() const { return plant_.state(); }
  const Model& model() const { return plant_.model(); }
  /// The plant the autopilot drives (sim/plant.hpp): its state, current, sensors and step.
  const BasicPlant<Model>& plant() const { return plant_; }
  BasicPlant<Model>& plant() { return plant_; }
  const Autopilot& autopilot() const { return autopilot_; }
  /// The last tick's log record, as the sinks received it.
  const LogRecord& last_record() const { return record_; }
  /// The autopilot, to give it a controller of the user's own (Autopilot::set_heading_controller)
  /// before the first step.
  Autopilot& autopilot() { return autopilot_; }
  const CurrentField& current() const { return plant_.current(); }
  const Timing& timing() const { return plant_.timing(); }

 private:
  BasicPlant<Model> plant_;
  Autopilot autopilot_;
  LogRecord record_;  ///< reused every tick
  bool done_ = false;
  bool started_ = false;     ///< the sinks' on_start was called
  bool measured_ = false;    ///< measure_step measured this tick; plan_step not yet called
  bool planned_ = false;     ///< begin_step planned this tick; end_step not yet called
  bool integrated_ = false;  ///< the planned tick was integrated
  std::vector<TickSink*> sinks_;
  std::optional<StageBase> given_base_;  ///< end_step's stage base of given_base_state_
  State given_base_state_{};
};

/// The simulator of the paper's vehicle.
using Simulator = BasicSimulator<Sprite200Model>;

template <VehicleModel Model>
void BasicSimulator<Model>::step() {
  const std::optional<TickPlan> plan = begin_step();
  if (!plan) return;
  integrate_step(*plan);
  end_step();
}

template <VehicleModel Model>
std::optional<typename BasicSimulator<Model>::TickPlan> BasicSimulator<Model>::begin_step() {
  const TickSensed sensed = measure_step();
  return plan_step(sensed, autopilot_.update(sensed.sensed));
}

template <VehicleModel Model>
typename BasicSimulator<Model>::TickSensed BasicSimulator<Model>::measure_step() {
  if (done_) throw std::logic_error("Simulator::step: the run is already finished");
  if (planned_) throw std::logic_error("Simulator::begin_step: the planned tick has not ended");
  if (!started_) {
    started_ = true;
    bool roll = false;  // a model that says it rolls (Model::kHasRoll)
    if constexpr (requires { Model::kHasRoll; }) roll = Model::kHasRoll;
    const RunStart start{autopilot_.guidance().log_fields(), roll};
    for (TickSink* sink : sinks_) sink->on_start(start);
  }
  // A staged model computes the state's shared work (the Sprite 200's attitude sin/cos) once
  // per tick, for the measurement and the first RK4 step.
  TickSensed out{};
  if constexpr (StagedVehicleModel<Model>) {
    static_assert(std::is_trivially_copyable_v<State>);
    const bool given =
        given_base_ && std::memcmp(&given_base_state_, &plant_.state(), sizeof(State)) == 0;
    out.base = given ? *given_base_ : plant_.model().stage_base(plant_.state());
    given_base_.reset();
    out.truth = plant_.measure(out.base);
  } else {
    out.truth = plant_.measure();
  }
  // The autopilot sees the sensors' errors; the log and the metrics keep the truth.
  out.sensed = plant_.sensed(out.truth);
  measured_ = true;
  return out;
}

template <VehicleModel Model>
std::optional<typename BasicSimulator<Model>::TickPlan> BasicSimulator<Model>::plan_step(
    const TickSensed& sensed, const AutopilotOutput& decision) {
  if (!measured_ || planned_) {
    throw std::logic_error("Simulator::plan_step: no tick measured by measure_step");
  }
  measured_ = false;
  const double t = time_s();
  const Vector3 current_I = plant_.current_at(t);
  const typename Model::Input input = plant_.model().input(decision.command);

  LogRecord& record = record_;
  record.tick = plant_.tick();
  record.time_s = t;
  record.vehicle = plant_.model().log(plant_.state(), sensed.truth);
  record.psi_reference_rad = decision.heading_reference.value;
  record.z_reference_m = decision.depth_reference.value;
  record.theta_reference_rad = decision.theta_reference_rad;
  record.rudder_command_rad = decision.command.rudder_rad;
  record.elevator_command_rad = decision.command.elevator_rad;
  record.thrust_N = input.thrust_N;
  record.current_I = current_I;
  record.current_speed_mps = plant_.current().speed_mps(t);
  record.guidance_log = decision.guidance_log;
  for (TickSink* sink : sinks_) sink->on_tick(record);

  if (plant_.done()) {
    done_ = true;
    for (TickSink* sink : sinks_) sink->on_finish();
    return std::nullopt;
  }
  planned_ = true;
  integrated_ = false;
  return TickPlan{input, sensed.base, t};
}

template <VehicleModel Model>
void BasicSimulator<Model>::integrate_step(const TickPlan& plan) {
  if (!planned_ || integrated_) {
    throw std::logic_error("Simulator::integrate_step: no planned tick to integrate");
  }
  integrated_ = true;
  plant_.integrate(plan.input, plan.base);
}

template <VehicleModel Model>
void BasicSimulator<Model>::end_step() {
  if (!planned_) throw std::logic_error("Simulator::end_step: no planned tick to end");
  planned_ = false;
  plant_.finish_step();
}

template <VehicleModel Model>
void BasicSimulator<Model>::advance_to(double t_s) {
  // Half a tick of slack: advance_to(1.0) reaches the tick at 1.0 s even if 1.0 / dt rounds low.
  while (!done_ && time_s() < t_s - 0.5 * timing().control_period_s) step();
}

/// A simulator for a scenario (validated first: throws InputError naming the key).
Simulator make_simulator(const Scenario& scenario);

extern template class BasicSimulator<Sprite200Model>;

}  // namespace auvsim

// The Simulator: owns the mutable state of one run (like MuJoCo's mjData or Drake's Context),
// steps it with fixed-step RK4 and hands every control tick to its sinks. One control tick k
// at t_k = k · control_period_s:
//   current v_c(t_k) → model.measure → Autopilot.update → LogRecord → every sink's on_tick
//   → RK4 substeps of the model derivative with the command held (current at each stage time)
//   → model.project (fin stops) → model.check (throws SimulationError) → tick k + 1.
// The last tick (t = duration) is measured, decided and logged but not integrated; then the
// sinks' on_finish is called.
//
// Re-entrant: no global state; the same scenario and seed give bit-identical runs. The
// derivative is called through the model's type (no virtual dispatch); the loop does not
// allocate.
#pragma once

#include <concepts>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <variant>
#include <vector>

#include "auvsim/control/autopilot.hpp"
#include "auvsim/environment/current.hpp"
#include "auvsim/model/sprite200.hpp"
#include "auvsim/model/vehicle_model.hpp"
#include "auvsim/sim/record.hpp"
#include "auvsim/sim/scenario.hpp"

namespace auvsim {

/// The stage base of a StagedVehicleModel; std::monostate for other models.
template <class Model>
struct StageBaseOf {
  using type = std::monostate;
};
template <StagedVehicleModel Model>
struct StageBaseOf<Model> {
  using type = typename Model::StageBase;
};

namespace detail {
/// The classical RK4 combination of four stages of `derive(state, current_I)`, with the current
/// at t, t + h/2 and t + h and the model's projection applied to the result.
template <VehicleModel Model, class CurrentAt, class Derive>
typename Model::State rk4_stages(const Model& model, const typename Model::State& s,
                                 CurrentAt& current_at, double t, double h, const Derive& derive) {
  using State = typename Model::State;
  const auto add_scaled = [](const State& a, const State& b, double scale) {
    State out;
    for (std::size_t i = 0; i < a.size(); ++i) out[i] = a[i] + scale * b[i];
    return out;
  };
  const Vector3 c0 = current_at(t);
  const Vector3 c1 = current_at(t + 0.5 * h);
  const Vector3 c2 = current_at(t + h);
  const State k1 = derive(s, c0);
  const State k2 = derive(add_scaled(s, k1, 0.5 * h), c1);
  const State k3 = derive(add_scaled(s, k2, 0.5 * h), c1);
  const State k4 = derive(add_scaled(s, k3, h), c2);
  State out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    out[i] = s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  model.project(out);
  return out;
}
}  // namespace detail

/// rk4_step of a StagedVehicleModel with the stage base of s given (model.stage_base(s)).
template <StagedVehicleModel Model, class CurrentAt>
requires std::invocable<CurrentAt&, double>
typename Model::State rk4_step(const Model& model, const typename Model::State& s,
                               const typename Model::StageBase& base,
                               const typename Model::Input& input, CurrentAt&& current_at, double t,
                               double h) {
  return detail::rk4_stages(model, s, current_at, t, h,
                            [&](const typename Model::State& x, const Vector3& current_I) {
                              return model.derivative(x, input, current_I, base);
                            });
}

/// One RK4 step of length h from time t with the input held and the current evaluated at t,
/// t + h/2 and t + h (`current_at(t)` gives v_c in {I}); the model's projection is applied to
/// the result. A StagedVehicleModel shares its stage base between the four stages.
template <VehicleModel Model, class CurrentAt>
requires std::invocable<CurrentAt&, double>
typename Model::State rk4_step(const Model& model, const typename Model::State& s,
                               const typename Model::Input& input, CurrentAt&& current_at, double t,
                               double h) {
  if constexpr (StagedVehicleModel<Model>) {
    return rk4_step(model, s, model.stage_base(s), input, current_at, t, h);
  } else {
    return detail::rk4_stages(model, s, current_at, t, h,
                              [&](const typename Model::State& x, const Vector3& current_I) {
                                return model.derivative(x, input, current_I);
                              });
  }
}

/// rk4_step with the current of a CurrentField.
template <VehicleModel Model>
typename Model::State rk4_step(const Model& model, const typename Model::State& s,
                               const typename Model::Input& input, const CurrentField& current,
                               double t, double h) {
  return rk4_step(
      model, s, input, [&](double at) { return current.velocity_I(at); }, t, h);
}

/// The current of a run, remembering its last evaluation: the end of one RK4 step is the start
/// of the next, and the start of a tick is both the measurement's time and the first stage's.
/// The current is a pure function of time, so the result is the same to the bit.
class CurrentSampler {
 public:
  explicit CurrentSampler(CurrentField field) : field_(std::move(field)) {}
  Vector3 operator()(double t_s) {
    if (t_s != last_t_s_) {
      last_t_s_ = t_s;
      last_ = field_.velocity_I(t_s);
    }
    return last_;
  }
  const CurrentField& field() const { return field_; }

 private:
  CurrentField field_;
  double last_t_s_ = std::numeric_limits<double>::quiet_NaN();
  Vector3 last_{};
};

template <VehicleModel Model>
class BasicSimulator {
 public:
  using State = typename Model::State;

  /// Throws InvalidParameterError for an invalid current, timing or gains.
  BasicSimulator(Model model, const CurrentConfig& current, std::uint64_t seed,
                 const AutopilotConfig& autopilot, const Timing& timing,
                 const InitialCondition& initial)
      : model_(std::move(model)),
        current_at_(CurrentField(current, seed, timing.duration_s)),
        autopilot_(autopilot, model_.params()),
        timing_(timing),
        substeps_(timing.substeps()),
        step_s_(timing.control_period_s / substeps_),
        ticks_(timing.ticks()),
        state_(model_.initial_state(initial)) {
    if (!(timing.control_period_s > 0) || substeps_ < 1 || !(timing.duration_s > 0)) {
      throw InvalidParameterError({"timing",
                                   "control_period_s, plant_step_s and duration_s must "
                                   "be > 0 with the step no longer than the period"});
    }
  }

  /// Adds an observer (not owned: it must outlive the run). Call before the first step.
  void add_sink(TickSink& sink) { sinks_.push_back(&sink); }

  /// One control tick: log tick k, then integrate to t_{k+1}. At the last tick: log it and
  /// finish (done() becomes true). Throws std::logic_error when done.
  void step();
  /// Steps until time_s() ≥ t_s or the run is done.
  void advance_to(double t_s);
  /// Steps to the end of the run.
  void run() {
    while (!done_) step();
  }

  bool done() const { return done_; }
  std::size_t tick() const { return tick_; }
  std::size_t ticks() const { return ticks_; }
  /// Time of the current state [s] (tick · control period, so long runs do not drift).
  double time_s() const { return static_cast<double>(tick_) * timing_.control_period_s; }
  const State& state() const { return state_; }
  const Model& model() const { return model_; }
  const Autopilot& autopilot() const { return autopilot_; }
  const CurrentField& current() const { return current_at_.field(); }
  const Timing& timing() const { return timing_; }

 private:
  Model model_;
  CurrentSampler current_at_;
  Autopilot autopilot_;
  Timing timing_;
  int substeps_;
  double step_s_;
  std::size_t ticks_;
  State state_;
  LogRecord record_;  ///< reused every tick
  std::size_t tick_ = 0;
  bool done_ = false;
  std::vector<TickSink*> sinks_;
};

/// The simulator of the paper's vehicle.
using Simulator = BasicSimulator<Sprite200Model>;

template <VehicleModel Model>
void BasicSimulator<Model>::step() {
  if (done_) throw std::logic_error("Simulator::step: the run is already finished");
  const double t = time_s();
  const Vector3 current_I = current_at_(t);
  // A staged model computes the state's shared work (the Sprite 200's attitude sin/cos) once
  // per tick, for the measurement and the first RK4 step.
  typename StageBaseOf<Model>::type base{};
  Measurement m;
  if constexpr (StagedVehicleModel<Model>) {
    base = model_.stage_base(state_);
    m = model_.measure(state_, current_I, t, base);
  } else {
    m = model_.measure(state_, current_I, t);
  }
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
    if constexpr (StagedVehicleModel<Model>) {
      const typename Model::StageBase step_base = k == 0 ? base : model_.stage_base(state_);
      state_ = rk4_step(model_, state_, step_base, input, current_at_, t + k * step_s_, step_s_);
    } else {
      state_ = rk4_step(model_, state_, input, current_at_, t + k * step_s_, step_s_);
    }
  }
  model_.check(state_, t + timing_.control_period_s);
  ++tick_;
}

template <VehicleModel Model>
void BasicSimulator<Model>::advance_to(double t_s) {
  // Half a tick of slack: advance_to(1.0) reaches the tick at 1.0 s even if 1.0 / dt rounds low.
  while (!done_ && time_s() < t_s - 0.5 * timing_.control_period_s) step();
}

/// A simulator for a scenario (validated first: throws InputError naming the key).
Simulator make_simulator(const Scenario& scenario);

extern template class BasicSimulator<Sprite200Model>;

}  // namespace auvsim

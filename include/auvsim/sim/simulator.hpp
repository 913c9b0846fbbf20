// The Simulator: owns the mutable state of one run (like MuJoCo's mjData or Drake's Context),
// steps it with fixed-step RK4 and hands every control tick to its sinks. One control tick k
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
#include <limits>
#include <optional>
#include <stdexcept>
#include <variant>
#include <vector>

#include "auvsim/control/autopilot.hpp"
#include "auvsim/environment/current.hpp"
#include "auvsim/model/sprite200.hpp"
#include "auvsim/model/vehicle_model.hpp"
#include "auvsim/sim/record.hpp"
#include "auvsim/sim/scenario.hpp"
#include "auvsim/sim/sensor_noise.hpp"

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

/// rk4_step with the current of a CurrentField, as the simulator steps it: a step that contains
/// the current's switch-on strictly inside is taken as two, the first ending at the switch-on,
/// and a step that ends at the switch-on sees no current (CurrentField::velocity_I_in_step).
template <VehicleModel Model>
typename Model::State rk4_step(const Model& model, const typename Model::State& s,
                               const typename Model::Input& input, const CurrentField& current,
                               double t, double h) {
  const auto piece = [&](const typename Model::State& x, double start, double length) {
    return rk4_step(
        model, x, input, [&](double at) { return current.velocity_I_in_step(at, start); }, start,
        length);
  };
  const double on = current.switch_on_s();
  if (t < on && on < t + h) return piece(piece(s, t, on - t), on, (t + h) - on);
  return piece(s, t, h);
}

/// The current of a run, remembering its last evaluation: the end of one RK4 step is the start
/// of the next, and the start of a tick is both the measurement's time and the first stage's.
/// The current is a pure function of time (and of which side of the switch-on a step lies),
/// so the result is the same to the bit.
class CurrentSampler {
 public:
  explicit CurrentSampler(CurrentField field)
      : field_(std::move(field)), switch_on_s_(field_.switch_on_s()) {}
  /// v_c at t as the measurement sees it (on from the switch-on).
  Vector3 operator()(double t_s) { return sample(t_s, !(t_s < switch_on_s_)); }
  /// v_c at t within an integration step that lies after the switch-on (`on`) or before it.
  Vector3 in_step(double t_s, bool on) { return sample(t_s, on); }
  const CurrentField& field() const { return field_; }

 private:
  Vector3 sample(double t_s, bool on) {
    if (t_s != last_t_s_ || on != last_on_) {
      last_t_s_ = t_s;
      last_on_ = on;
      last_ = on ? field_.velocity_I(t_s) : Vector3{};
    }
    return last_;
  }
  CurrentField field_;
  double switch_on_s_;
  double last_t_s_ = std::numeric_limits<double>::quiet_NaN();
  bool last_on_ = false;
  Vector3 last_{};
};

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
      : model_(std::move(model)),
        current_at_(CurrentField(current, seed, timing.duration_s)),
        autopilot_(autopilot, autopilot_vehicle ? *autopilot_vehicle : model_.params()),
        timing_(timing),
        substeps_(timing.substeps()),
        step_s_(timing.control_period_s / substeps_),
        ticks_(timing.ticks()),
        state_(model_.initial_state(initial)),
        sensors_(sensors),
        seed_(seed),
        noisy_sensors_(sensors.any()) {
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
  /// Integrates the planned tick to the next one, as step() does.
  void integrate_step(const TickPlan& plan);
  /// Where the planned tick is one RK4 step of plant_step_s() with the current on or off
  /// throughout (no substeps, no split at the switch-on): whether the current is on. Such a
  /// step is rk4_step(model(), state(), plan.base, plan.input, current at start_s, start_s + h/2
  /// and start_s + h from current_in_step, start_s, h), which ends with model().project.
  std::optional<bool> plain_step_current_on(const TickPlan& plan) const;
  /// v_c at t within an integration step with the current on or off (CurrentSampler::in_step).
  Vector3 current_in_step(double t_s, bool on) { return current_at_.in_step(t_s, on); }
  /// The RK4 step length [s].
  double plant_step_s() const { return step_s_; }
  /// Checks the integrated state (throws SimulationError) and moves to the next tick.
  void end_step();
  /// end_step with the state integrated outside (by the plain step above).
  void end_step(const State& integrated) {
    if (!planned_ || integrated_) {
      throw std::logic_error("Simulator::end_step: no planned tick, or it was integrated here");
    }
    state_ = integrated;
    end_step();
  }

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
  /// The autopilot, to give it a controller of the user's own (Autopilot::set_heading_controller)
  /// before the first step.
  Autopilot& autopilot() { return autopilot_; }
  const CurrentField& current() const { return current_at_.field(); }
  const Timing& timing() const { return timing_; }

 private:
  /// How a substep [start, end] is taken: whole, with the current on or off throughout, or
  /// split at the current's switch-on (then current_on is unused).
  struct SubstepPlan {
    bool split;
    bool current_on;
  };
  SubstepPlan plan_substep(double start_s, double h_s, double end_s) const;
  /// One substep [start, start + h], split at the current's switch-on if it lies inside.
  /// `end_s` is where the substep ends in exact time (the next tick for the last substep, so a
  /// switch-on on a tick is never inside a step by a rounding of start + h). `base`: the stage
  /// base of the state (the tick's, for the first substep) or null.
  void integrate(double start_s, double h_s, double end_s, const typename Model::Input& input,
                 const StageBase* base);
  /// One RK4 step [start, start + h] with the current on or off throughout.
  void integrate_piece(double start_s, double h_s, bool current_on,
                       const typename Model::Input& input, const StageBase* base);

  Model model_;
  CurrentSampler current_at_;
  Autopilot autopilot_;
  Timing timing_;
  int substeps_;
  double step_s_;
  std::size_t ticks_;
  State state_;
  SensorNoise sensors_;
  std::uint64_t seed_;
  bool noisy_sensors_;
  LogRecord record_;  ///< reused every tick
  std::size_t tick_ = 0;
  bool done_ = false;
  bool started_ = false;     ///< the sinks' on_start was called
  bool planned_ = false;     ///< begin_step planned this tick; end_step not yet called
  bool integrated_ = false;  ///< the planned tick was integrated
  std::vector<TickSink*> sinks_;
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
  if (done_) throw std::logic_error("Simulator::step: the run is already finished");
  if (planned_) throw std::logic_error("Simulator::begin_step: the planned tick has not ended");
  if (!started_) {
    started_ = true;
    const RunStart start{autopilot_.guidance().log_fields()};
    for (TickSink* sink : sinks_) sink->on_start(start);
  }
  const double t = time_s();
  const Vector3 current_I = current_at_(t);
  // A staged model computes the state's shared work (the Sprite 200's attitude sin/cos) once
  // per tick, for the measurement and the first RK4 step.
  StageBase base{};
  Measurement m;
  if constexpr (StagedVehicleModel<Model>) {
    base = model_.stage_base(state_);
    m = model_.measure(state_, current_I, t, base);
  } else {
    m = model_.measure(state_, current_I, t);
  }
  // The autopilot sees the sensors' errors; the log and the metrics keep the truth.
  const AutopilotOutput decision =
      autopilot_.update(noisy_sensors_ ? sensors_.apply(m, seed_, tick_) : m);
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
  record.guidance_log = decision.guidance_log;
  for (TickSink* sink : sinks_) sink->on_tick(record);

  if (tick_ == ticks_) {
    done_ = true;
    for (TickSink* sink : sinks_) sink->on_finish();
    return std::nullopt;
  }
  planned_ = true;
  integrated_ = false;
  return TickPlan{input, base, t};
}

template <VehicleModel Model>
void BasicSimulator<Model>::integrate_step(const TickPlan& plan) {
  if (!planned_ || integrated_) {
    throw std::logic_error("Simulator::integrate_step: no planned tick to integrate");
  }
  integrated_ = true;
  const double t = plan.start_s;
  const double next_tick_s = static_cast<double>(tick_ + 1) * timing_.control_period_s;
  for (int k = 0; k < substeps_; ++k) {
    const double start_s = t + k * step_s_;
    const double end_s = k + 1 == substeps_ ? next_tick_s : start_s + step_s_;
    integrate(start_s, step_s_, end_s, plan.input, k == 0 ? &plan.base : nullptr);
  }
}

template <VehicleModel Model>
std::optional<bool> BasicSimulator<Model>::plain_step_current_on(const TickPlan& plan) const {
  if (substeps_ != 1) return std::nullopt;
  const double next_tick_s = static_cast<double>(tick_ + 1) * timing_.control_period_s;
  const SubstepPlan substep = plan_substep(plan.start_s, step_s_, next_tick_s);
  if (substep.split) return std::nullopt;
  return substep.current_on;
}

template <VehicleModel Model>
void BasicSimulator<Model>::end_step() {
  if (!planned_) throw std::logic_error("Simulator::end_step: no planned tick to end");
  planned_ = false;
  model_.check(state_, time_s() + timing_.control_period_s);
  ++tick_;
}

template <VehicleModel Model>
typename BasicSimulator<Model>::SubstepPlan BasicSimulator<Model>::plan_substep(
    double start_s, double h_s, double end_s) const {
  const double on = current_at_.field().switch_on_s();
  // A switch-on within 1e-9 of the step of either end counts as that end: no sliver steps.
  const double snap_s = 1e-9 * h_s;
  if (!(start_s < on && on < end_s) || end_s - on <= snap_s) return {false, !(start_s < on)};
  if (on - start_s <= snap_s) return {false, true};
  return {true, false};
}

template <VehicleModel Model>
void BasicSimulator<Model>::integrate(double start_s, double h_s, double end_s,
                                      const typename Model::Input& input, const StageBase* base) {
  const SubstepPlan plan = plan_substep(start_s, h_s, end_s);
  if (!plan.split) {
    integrate_piece(start_s, h_s, plan.current_on, input, base);
  } else {
    const double on = current_at_.field().switch_on_s();
    integrate_piece(start_s, on - start_s, false, input, base);
    integrate_piece(on, (start_s + h_s) - on, true, input, nullptr);
  }
}

template <VehicleModel Model>
void BasicSimulator<Model>::integrate_piece(double start_s, double h_s, bool current_on,
                                            const typename Model::Input& input,
                                            const StageBase* base) {
  const auto current = [&](double at) { return current_at_.in_step(at, current_on); };
  if constexpr (StagedVehicleModel<Model>) {
    state_ = rk4_step(model_, state_, base ? *base : model_.stage_base(state_), input, current,
                      start_s, h_s);
  } else {
    (void)base;
    state_ = rk4_step(model_, state_, input, current, start_s, h_s);
  }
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

// The plant of a run, apart from its autopilot: the vehicle model's state, the ocean current
// and the sensors, stepped one control period at a time under a given actuator command. The
// closed-loop Simulator (sim/simulator.hpp) composes it with an Autopilot; an external driver
// (software in the loop: an autopilot of the user's own, Python, a network bridge) steps it
// directly:
//   Plant plant = make_plant(scenario);
//   while (!plant.done()) {
//     const Measurement m = plant.sensed(plant.measure());   // what the vehicle's sensors give
//     plant.step(my_autopilot(m));                            // one control period
//   }
// One step from tick k (t_k = k · control_period_s) to k + 1: RK4 substeps of the model's
// derivative with the command held, the current evaluated at every stage's time (a substep
// that contains the current's switch-on is split there) → model.project → model.check (throws
// SimulationError). The plant holds no other mutable state than its model state and its tick
// (the current is a function of time, the sensors' errors of the seed and the tick), so a
// Snapshot is both, and restore() gives back the same future bit for bit.
#pragma once

#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <variant>

#include "auvsim/core/rk4.hpp"
#include "auvsim/environment/current.hpp"
#include "auvsim/model/sprite200.hpp"
#include "auvsim/model/vehicle_model.hpp"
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
/// RK4 (core/rk4.hpp) of `derive(state, current_I)`, with the current at t, t + h/2 and end_t
/// (t + h in exact arithmetic) and the model's projection applied to the result.
template <VehicleModel Model, class CurrentAt, class Derive>
typename Model::State rk4_stages(const Model& model, const typename Model::State& s,
                                 CurrentAt& current_at, double t, double h, double end_t,
                                 const Derive& derive) {
  const Vector3 c0 = current_at(t);
  const Vector3 c1 = current_at(t + 0.5 * h);
  const Vector3 c2 = current_at(end_t);
  typename Model::State out = rk4_combination(s, h, [&](const typename Model::State& x, int stage) {
    return derive(x, stage == 0 ? c0 : stage == 3 ? c2 : c1);
  });
  model.project(out);
  return out;
}
}  // namespace detail

/// rk4_step of a StagedVehicleModel with the stage base of s given (model.stage_base(s)), and
/// the last stage's current taken at end_t: the step's end t + h in exact arithmetic, given by a
/// caller whose step ends on a time it evaluates again (the plant: the next tick's k·T, which
/// t + h may miss by a rounding), so that the current there is evaluated once.
template <StagedVehicleModel Model, class CurrentAt>
requires std::invocable<CurrentAt&, double>
typename Model::State rk4_step(const Model& model, const typename Model::State& s,
                               const typename Model::StageBase& base,
                               const typename Model::Input& input, CurrentAt&& current_at, double t,
                               double h, double end_t) {
  return detail::rk4_stages(model, s, current_at, t, h, end_t,
                            [&](const typename Model::State& x, const Vector3& current_I) {
                              return model.derivative(x, input, current_I, base);
                            });
}
/// rk4_step of a StagedVehicleModel with the stage base of s given, the last stage at t + h.
template <StagedVehicleModel Model, class CurrentAt>
requires std::invocable<CurrentAt&, double>
typename Model::State rk4_step(const Model& model, const typename Model::State& s,
                               const typename Model::StageBase& base,
                               const typename Model::Input& input, CurrentAt&& current_at, double t,
                               double h) {
  return rk4_step(model, s, base, input, current_at, t, h, t + h);
}

/// One RK4 step of length h from time t with the input held and the current evaluated at t,
/// t + h/2 and t + h (`current_at(t)` gives v_c in {I}); the model's projection is applied to
/// the result. A StagedVehicleModel shares its stage base between the four stages.
template <VehicleModel Model, class CurrentAt>
requires std::invocable<CurrentAt&, double>
typename Model::State rk4_step(const Model& model, const typename Model::State& s,
                               const typename Model::Input& input, CurrentAt&& current_at, double t,
                               double h) {
  return rk4_step(model, s, input, current_at, t, h, t + h);
}
/// rk4_step with the last stage's current taken at end_t (t + h in exact arithmetic; see the
/// staged overload).
template <VehicleModel Model, class CurrentAt>
requires std::invocable<CurrentAt&, double>
typename Model::State rk4_step(const Model& model, const typename Model::State& s,
                               const typename Model::Input& input, CurrentAt&& current_at, double t,
                               double h, double end_t) {
  if constexpr (StagedVehicleModel<Model>) {
    return rk4_step(model, s, model.stage_base(s), input, current_at, t, h, end_t);
  } else {
    return detail::rk4_stages(model, s, current_at, t, h, end_t,
                              [&](const typename Model::State& x, const Vector3& current_I) {
                                return model.derivative(x, input, current_I);
                              });
  }
}

/// rk4_step with the current of a CurrentField, as the plant steps it: a step that contains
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
  Vector3 operator()(double t_s) { return sample(t_s, measured_on(t_s)); }
  /// Whether the measurement at t sees the current: from the switch-on.
  bool measured_on(double t_s) const { return !(t_s < switch_on_s_); }
  /// v_c at t within an integration step that lies after the switch-on (`on`) or before it.
  Vector3 in_step(double t_s, bool on) { return sample(t_s, on); }
  /// Remembers `value` as in_step(t_s, on), evaluated elsewhere by the same kernel (a lockstep
  /// block's lanes, environment/current_lanes.hpp): it must be those bits.
  void remember(double t_s, bool on, const Vector3& value) {
    last_t_s_ = t_s;
    last_on_ = on;
    last_ = on ? value : Vector3{};
  }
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
class BasicPlant {
 public:
  using State = typename Model::State;
  using StageBase = typename StageBaseOf<Model>::type;

  /// Everything that changes while the plant runs: a flat, copyable value.
  struct Snapshot {
    State state;
    std::size_t tick = 0;
  };

  /// Throws InvalidParameterError for an invalid current or timing. `sensors` adds errors to
  /// what sensed() returns (keyed by `seed` and the tick; none by default).
  BasicPlant(Model model, const CurrentConfig& current, std::uint64_t seed, const Timing& timing,
             const InitialCondition& initial, const SensorNoise& sensors = {})
      : model_(std::move(model)),
        current_at_(CurrentField(current, seed, timing.duration_s)),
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

  /// The true measurement at the current tick (what perfect sensors give: over-ground
  /// velocities, never the current).
  Measurement measure() {
    if constexpr (StagedVehicleModel<Model>) {
      return measure(model_.stage_base(state_));
    } else {
      return model_.measure(state_, current_at_(time_s()), time_s());
    }
  }
  /// measure() with the stage base of the current state given (model.stage_base(state())).
  Measurement measure(const StageBase& base) requires StagedVehicleModel<Model> {
    return model_.measure(state_, current_at_(time_s()), time_s(), base);
  }
  /// `truth` as the scenario's sensors report it at the current tick (bias, white noise);
  /// `truth` itself where they have no errors.
  Measurement sensed(const Measurement& truth) const {
    return noisy_sensors_ ? sensors_.apply(truth, seed_, tick_) : truth;
  }

  /// One control period from the current tick with `command` held (saturated by the model's
  /// fin stops as the servo reaches them), then the check of the state. Throws std::logic_error
  /// at the end of the run, SimulationError when the state leaves the physical region (the
  /// tick is not advanced then).
  void step(const ActuatorCommand& command) {
    if constexpr (StagedVehicleModel<Model>) {
      step(model_.input(command), model_.stage_base(state_));
    } else {
      step(model_.input(command), StageBase{});
    }
  }
  /// step() with the model's input and the stage base of the current state given.
  void step(const typename Model::Input& input, const StageBase& base) {
    integrate(input, base);
    finish_step();
  }
  /// The integration of step() alone, for a driver that checks and advances separately
  /// (finish_step) or integrates the state elsewhere (set_state, then finish_step).
  void integrate(const typename Model::Input& input, const StageBase& base) {
    if (done()) throw std::logic_error("Plant::step: the run is already at its end");
    const double t = time_s();
    const double tick_end_s = next_tick_s();
    for (int k = 0; k < substeps_; ++k) {
      const double start_s = t + k * step_s_;
      // Where the next substep starts (the next tick for the last): the last stage's current is
      // evaluated there, and the next substep's (or tick's) first stage reuses it.
      const double end_s = k + 1 == substeps_ ? tick_end_s : t + (k + 1) * step_s_;
      integrate_substep(start_s, step_s_, end_s, input, k == 0 ? &base : nullptr);
    }
  }
  /// Checks the state at the next tick's time (throws SimulationError) and moves to that tick.
  void finish_step() {
    model_.check(state_, time_s() + timing_.control_period_s);
    ++tick_;
  }

  /// Where the current tick's step is one RK4 step of plant_step_s() with the current on or
  /// off throughout (no substeps, no split at the switch-on): whether the current is on. Such
  /// a step is rk4_step(model(), state(), base, input, current at t, t + h/2 and
  /// next_tick_s() from current_in_step, t, h, next_tick_s()), which ends with model().project.
  std::optional<bool> plain_step_current_on() const { return plain_step_current_on(tick_); }
  /// plain_step_current_on() of the step from tick `tick` (a driver that keeps the state and
  /// the tick elsewhere: sim/lockstep_lanes.hpp).
  std::optional<bool> plain_step_current_on(std::size_t tick) const {
    if (substeps_ != 1) return std::nullopt;
    const double t = static_cast<double>(tick) * timing_.control_period_s;
    const double next = static_cast<double>(tick + 1) * timing_.control_period_s;
    const SubstepPlan substep = plan_substep(t, step_s_, next);
    if (substep.split) return std::nullopt;
    return substep.current_on;
  }
  /// Whether every tick's step is a plain one (plain_step_current_on): one RK4 step per tick,
  /// and no step with the current's switch-on inside it.
  bool steps_plainly() const {
    if (substeps_ != 1) return false;
    const double on = current_at_.field().switch_on_s();
    if (!std::isfinite(on)) return true;
    // Only a step that contains the switch-on can be split: the ticks next to on / period.
    const double near = std::floor(on / timing_.control_period_s);
    if (!(near > -2.0) || !(near < static_cast<double>(ticks_) + 2.0)) return true;
    for (double k = near - 1; k <= near + 1; ++k) {
      if (k >= 0 && k < static_cast<double>(ticks_) &&
          !plain_step_current_on(static_cast<std::size_t>(k))) {
        return false;
      }
    }
    return true;
  }
  /// Whether the measurement at t sees the current (from its switch-on; CurrentSampler).
  bool measured_current_on(double t_s) const { return current_at_.measured_on(t_s); }
  /// Whether sensed() adds errors (the scenario's sensors have any).
  bool sensors_add_errors() const { return noisy_sensors_; }
  /// v_c at t within an integration step with the current on or off (CurrentSampler::in_step).
  Vector3 current_in_step(double t_s, bool on) { return current_at_.in_step(t_s, on); }
  /// Takes v_c at t, evaluated by a lockstep driver with the current's own kernel, as
  /// current_in_step(t_s, on) would give it (CurrentSampler::remember).
  void remember_current_in_step(double t_s, bool on, const Vector3& value) {
    current_at_.remember(t_s, on, value);
  }
  /// v_c at t as the measurement sees it [m/s, {I}].
  Vector3 current_at(double t_s) { return current_at_(t_s); }
  /// The time of the next tick [s]: (tick + 1) · control period, where this tick's step ends.
  double next_tick_s() const { return static_cast<double>(tick_ + 1) * timing_.control_period_s; }
  /// The RK4 step length [s].
  double plant_step_s() const { return step_s_; }

  const State& state() const { return state_; }
  /// Replaces the state (for a driver that integrates it elsewhere, or sets up a case).
  void set_state(const State& state) { state_ = state; }
  Snapshot snapshot() const { return {state_, tick_}; }
  /// Back to a snapshot of this plant: the same commands then give the same bits.
  void restore(const Snapshot& snapshot) {
    state_ = snapshot.state;
    tick_ = snapshot.tick;
  }
  /// Throws SimulationError where the state is not physical at the current time.
  void check() const { model_.check(state_, time_s()); }

  /// Ticks done (0 … ticks()); the run ends at tick ticks(), which is measured but not stepped.
  std::size_t tick() const { return tick_; }
  std::size_t ticks() const { return ticks_; }
  bool done() const { return tick_ >= ticks_; }
  /// Time of the current state [s] (tick · control period, so long runs do not drift).
  double time_s() const { return static_cast<double>(tick_) * timing_.control_period_s; }
  const Model& model() const { return model_; }
  const CurrentField& current() const { return current_at_.field(); }
  const Timing& timing() const { return timing_; }

 private:
  /// How a substep [start, end] is taken: whole, with the current on or off throughout, or
  /// split at the current's switch-on (then current_on is unused).
  struct SubstepPlan {
    bool split;
    bool current_on;
  };
  SubstepPlan plan_substep(double start_s, double h_s, double end_s) const {
    const double on = current_at_.field().switch_on_s();
    // A switch-on within 1e-9 of the step of either end counts as that end: no sliver steps.
    const double snap_s = 1e-9 * h_s;
    if (!(start_s < on && on < end_s) || end_s - on <= snap_s) return {false, !(start_s < on)};
    if (on - start_s <= snap_s) return {false, true};
    return {true, false};
  }
  /// One substep [start, start + h], split at the current's switch-on if it lies inside.
  /// `end_s` is where the substep ends in exact time (the next tick for the last substep, so a
  /// switch-on on a tick is never inside a step by a rounding of start + h). `base`: the stage
  /// base of the state (the tick's, for the first substep) or null.
  void integrate_substep(double start_s, double h_s, double end_s,
                         const typename Model::Input& input, const StageBase* base) {
    const SubstepPlan plan = plan_substep(start_s, h_s, end_s);
    if (!plan.split) {
      integrate_piece(start_s, h_s, end_s, plan.current_on, input, base);
    } else {
      const double on = current_at_.field().switch_on_s();
      integrate_piece(start_s, on - start_s, on, false, input, base);
      integrate_piece(on, (start_s + h_s) - on, end_s, true, input, nullptr);
    }
  }
  /// One RK4 step [start, start + h] with the current on or off throughout; its last stage's
  /// current at end_s (start + h in exact arithmetic).
  void integrate_piece(double start_s, double h_s, double end_s, bool current_on,
                       const typename Model::Input& input, const StageBase* base) {
    const auto current = [&](double at) { return current_at_.in_step(at, current_on); };
    if constexpr (StagedVehicleModel<Model>) {
      state_ = rk4_step(model_, state_, base ? *base : model_.stage_base(state_), input, current,
                        start_s, h_s, end_s);
    } else {
      (void)base;
      state_ = rk4_step(model_, state_, input, current, start_s, h_s, end_s);
    }
  }

  Model model_;
  CurrentSampler current_at_;
  Timing timing_;
  int substeps_;
  double step_s_;
  std::size_t ticks_;
  State state_;
  SensorNoise sensors_;
  std::uint64_t seed_;
  bool noisy_sensors_;
  std::size_t tick_ = 0;
};

/// The plant of the paper's vehicle.
using Plant = BasicPlant<Sprite200Model>;

/// The plant of a scenario (validated first: throws InputError naming the key), without its
/// autopilot.
Plant make_plant(const Scenario& scenario);

extern template class BasicPlant<Sprite200Model>;

}  // namespace auvsim

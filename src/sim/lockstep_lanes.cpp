// Compiled with -fno-math-errno (the bounds' square root is of a sum of squares) and, as the
// whole library, with -ffp-contract=off; see CMakeLists.txt.
#include "lockstep_lanes.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <new>
#include <stdexcept>

#include "auvsim/core/sincos.hpp"
#include "auvsim/environment/current_lanes.hpp"
#include "auvsim/guidance/schedule_guidance.hpp"
#include "auvsim/model/sprite200_lanes.hpp"

namespace auvsim {

namespace {

using Lanes = trig::f64x8;
constexpr std::size_t W = kPlantLanes;
static_assert(lane_count<Lanes> == W && kCurrentLanes == W && kAutopilotLanes == W);

inline AUVSIM_VALUE_INLINE Lanes load(const double* values) {
  Lanes v;
  std::memcpy(&v, values, sizeof v);
  return v;
}
inline AUVSIM_VALUE_INLINE void store(const Lanes& v, double* values) {
  std::memcpy(values, &v, sizeof v);
}

inline AUVSIM_VALUE_INLINE std::array<Lanes, kStateSize> state_of(const PlantLanes& block) {
  std::array<Lanes, kStateSize> s;
  for (std::size_t i = 0; i < kStateSize; ++i) s[i] = load(block.state[i]);
  return s;
}

/// The tick's measurement of every lane, with the current in {I} that each lane's measurement
/// sees (seen[axis][lane]); inlined into one body per instruction set (core/lane_body.hpp).
inline AUVSIM_VALUE_INLINE void measure(const PlantLanes& block, const double (&seen)[3][W],
                                        double t_s, MeasurementOf<Lanes>& out) {
  out = sprite200_measure(state_of(block), broadcast<Lanes>(t_s), load(seen[0]), load(seen[1]),
                          load(seen[2]), load(block.sin_theta), load(block.cos_theta),
                          load(block.sin_psi), load(block.cos_psi));
}
void measure_sse2(const PlantLanes& block, const double (&seen)[3][W], double t_s,
                  MeasurementOf<Lanes>& out) {
  measure(block, seen, t_s, out);
}
AUVSIM_LANE_TARGET("avx2")
void measure_avx2(const PlantLanes& block, const double (&seen)[3][W], double t_s,
                  MeasurementOf<Lanes>& out) {
  measure(block, seen, t_s, out);
}
AUVSIM_LANE_TARGET("avx512f")
void measure_avx512(const PlantLanes& block, const double (&seen)[3][W], double t_s,
                    MeasurementOf<Lanes>& out) {
  measure(block, seen, t_s, out);
}

/// Where each lane's state breaks the Sprite 200's bounds, one body per instruction set.
inline AUVSIM_VALUE_INLINE void broken(const PlantLanes& block, Mask<Lanes>& out) {
  out = Sprite200Bounds::broken(state_of(block));
}
void broken_sse2(const PlantLanes& block, Mask<Lanes>& out) { broken(block, out); }
AUVSIM_LANE_TARGET("avx2") void broken_avx2(const PlantLanes& block, Mask<Lanes>& out) {
  broken(block, out);
}
AUVSIM_LANE_TARGET("avx512f") void broken_avx512(const PlantLanes& block, Mask<Lanes>& out) {
  broken(block, out);
}

/// The step's start angles and their sines and cosines (Sprite200Model::stage_base, in lanes).
void set_stage_base(PlantLanes& block, LaneBody body) {
  std::copy_n(block.state[kTheta], W, block.theta_rad);
  std::copy_n(block.state[kPsi], W, block.psi_rad);
  trig::sin_cos_batch(body, block.state[kTheta], block.sin_theta, block.cos_theta, W);
  trig::sin_cos_batch(body, block.state[kPsi], block.sin_psi, block.cos_psi, W);
}

}  // namespace

bool can_take_whole_ticks_in_lanes(std::span<const WholeTickRun> runs) {
  if (runs.empty() || runs.size() > W) return false;
  return std::all_of(runs.begin(), runs.end(), [](const WholeTickRun& run) {
    const Simulator& sim = *run.simulator;
    return sim.tick() == 0 && !sim.done() && !sim.plant().sensors_add_errors() &&
           sim.plant().steps_plainly();
  });
}

void run_whole_ticks_in_lanes(std::span<const WholeTickRun> runs, AutopilotLanes& autopilot,
                              MetricsAccumulatorOf<trig::f64x8>& metrics, LaneBody body) {
  if (!can_take_whole_ticks_in_lanes(runs)) {
    throw std::logic_error("run_whole_ticks_in_lanes: a block that cannot take them");
  }
  const std::size_t n = runs.size();
  const Simulator& first = *runs.front().simulator;
  const Sprite200Constants& constants = first.model().constants();
  const double period_s = first.timing().control_period_s;
  const double step_s = first.plant().plant_step_s();
  const std::size_t ticks = first.ticks();

  // Lane l is run l; the lanes past the block's runs repeat its first run's state (their
  // arithmetic stays finite) and are never reported.
  std::array<bool, W> alive{};
  PlantLanes block{};
  // The current at the tick in {I}, whether or not the run's current is on yet (CurrentField::
  // velocity_I; the plant's sampler gives it, or zero, by the time's side of the switch-on).
  alignas(64) double current_x[W]{}, current_y[W]{}, current_z[W]{};
  for (std::size_t l = 0; l < W; ++l) {
    const Simulator& sim = *runs[l < n ? l : 0].simulator;
    alive[l] = l < n;
    for (std::size_t i = 0; i < kStateSize; ++i) block.state[i][l] = sim.state()[i];
    // The propeller is held (Autopilot::output); the plant's thrust for it.
    block.thrust_N[l] =
        sim.model().input(ActuatorCommand{0, 0, sim.autopilot().config().propeller_rpm}).thrust_N;
    const Vector3 c = sim.current().velocity_I(0.0);
    current_x[l] = c.x;
    current_y[l] = c.y;
    current_z[l] = c.z;
  }
  set_stage_base(block, body);
  for (std::size_t l = 0; l < n; ++l) runs[l].outcome->tick_in_lanes = true;

  const auto fail = [&](std::size_t l, const SimulationError& error) {
    runs[l].outcome->error = error.in_file_if_unnamed(runs[l].scenario->file);
    alive[l] = false;
  };
  std::array<GuidanceOutput, W> guidance{};
  // Runs whose guidance is one schedule law share its output, a function of the tick's time
  // alone (ScheduleGuidance::gives_the_same_as): the first run's law guides them all.
  const auto* first_schedule =
      dynamic_cast<const ScheduleGuidance*>(&runs.front().simulator->autopilot().guidance());
  const bool shared_guidance = first_schedule != nullptr &&
                               std::all_of(runs.begin(), runs.end(), [&](const WholeTickRun& run) {
                                 const auto* law = dynamic_cast<const ScheduleGuidance*>(
                                     &run.simulator->autopilot().guidance());
                                 return law != nullptr && law->gives_the_same_as(*first_schedule);
                               });
  const auto guidance_of = [&](std::size_t l) -> const GuidanceOutput& {
    return guidance[shared_guidance ? 0 : l];
  };
  MetricsSampleOf<Lanes> sample{};
  CurrentLanes middle{}, end{};
  // Where no run's current changes its direction but by its oscillation, each lane's steady
  // parts are set once (CurrentField::steady_parts); a lane without a run has zero speed.
  const bool steady_currents = std::all_of(runs.begin(), runs.end(), [](const WholeTickRun& run) {
    return run.simulator->current().steady_direction();
  });
  if (steady_currents) {
    for (std::size_t l = 0; l < n; ++l) {
      set_current_lane(middle, l, runs[l].simulator->current().steady_parts());
      set_current_lane(end, l, runs[l].simulator->current().steady_parts());
    }
  }
  MeasurementOf<Lanes> measured;
  Mask<Lanes> out_of_bounds{};
  for (std::size_t k = 0;; ++k) {
    if (std::none_of(alive.begin(), alive.end(), [](bool a) { return a; })) return;
    const double t = static_cast<double>(k) * period_s;
    // The measurement (BasicSimulator::measure_step: the truth; the sensors add no errors).
    alignas(64) double seen[3][W];
    for (std::size_t l = 0; l < W; ++l) {
      const bool on = l < n && runs[l].simulator->plant().measured_current_on(t);
      seen[0][l] = on ? current_x[l] : 0.0;
      seen[1][l] = on ? current_y[l] : 0.0;
      seen[2][l] = on ? current_z[l] : 0.0;
    }
    run_lane_body(
        body, "run_whole_ticks_in_lanes", [&] { measure_sse2(block, seen, t, measured); },
        [&] { measure_avx2(block, seen, t, measured); },
        [&] { measure_avx512(block, seen, t, measured); });
    // Guidance run by run, the controllers and the fins in lanes.
    autopilot.set_sensed(measured);
    for (std::size_t l = 0; l < (shared_guidance ? 1 : n); ++l) {
      if (!alive[l] && !shared_guidance) continue;
      try {
        Measurement m;
        get_lane(measured, l, m);
        // Made in place (a prvalue initialising it: no copy of the structure).
        ::new (static_cast<void*>(&guidance[l]))
            GuidanceOutput(runs[l].simulator->autopilot().guide(m));
      } catch (const SimulationError& error) {
        for (std::size_t failed = shared_guidance ? 0 : l; failed < (shared_guidance ? n : l + 1);
             ++failed) {
          if (alive[failed]) fail(failed, error);
        }
      }
    }
    if (shared_guidance) {
      autopilot.set_guidance(guidance[0]);
    } else {
      for (std::size_t l = 0; l < n; ++l) {
        if (alive[l]) autopilot.set_guidance(l, guidance[l]);
      }
    }
    autopilot.decide();
    const FinStageOf<Lanes> fins = autopilot.fins();
    const Mask<Lanes> finite = mask_and(fins.rudder_finite, fins.elevator_finite);
    if (!all_of(finite)) {
      for (std::size_t l = 0; l < n; ++l) {
        if (!alive[l] || lane_holds(finite, l)) continue;
        try {
          // The autopilot's own refusal, naming the fin.
          (void)autopilot.output(l, runs[l].simulator->autopilot(), guidance_of(l));
          throw std::logic_error("run_whole_ticks_in_lanes: a non-finite fin command passed");
        } catch (const SimulationError& error) {
          fail(l, error);
        }
      }
    }
    // The tick's log, as the metrics take it (MetricsAccumulator::sample_of).
    sample.psi_rad = load(block.state[kPsi]);
    sample.z_m = load(block.state[kZ]);
    sample.rudder_rad = load(block.state[kRudder]);
    sample.elevator_rad = load(block.state[kElevator]);
    for (std::size_t l = 0; l < n; ++l) {
      if (!alive[l]) continue;
      set_lane_value(sample.psi_reference_rad, l, guidance_of(l).heading_reported.value);
      set_lane_value(sample.z_reference_m, l, guidance_of(l).depth_reported.value);
    }
    add_in_lanes(metrics, t, sample, body);
    if (k == ticks) break;  // the last tick is measured, decided and logged, not integrated

    // The step: the fin commands held, the current at its start, middle and end.
    store(fins.rudder_rad, block.rudder_command_rad);
    store(fins.elevator_rad, block.elevator_command_rad);
    const double middle_s = t + 0.5 * step_s;
    const double next_s = static_cast<double>(k + 1) * period_s;
    std::array<bool, W> on{};
    for (std::size_t l = 0; l < W; ++l) {
      if (!alive[l]) {
        clear_current_lane(middle, l);
        clear_current_lane(end, l);
        continue;
      }
      const Plant& plant = runs[l].simulator->plant();
      const CurrentField& field = plant.current();
      on[l] = plant.plain_step_current_on(k).value();
      if (steady_currents) {
        // The steady parts are in place since the start; the time and the speed change.
        middle.t_s[l] = middle_s;
        middle.speed_mps[l] = on[l] ? field.speed_mps(middle_s) : 0.0;
        end.t_s[l] = next_s;
        end.speed_mps[l] = field.speed_mps(next_s);
        continue;
      }
      if (on[l]) {
        set_current_lane(middle, l, field.parts(middle_s));
      } else {
        clear_current_lane(middle, l);
      }
      set_current_lane(end, l, field.parts(next_s));
    }
    evaluate_current_lanes(middle, body);
    evaluate_current_lanes(end, body);
    for (std::size_t l = 0; l < W; ++l) {
      const double start[3] = {current_x[l], current_y[l], current_z[l]};
      const double middle_at[3] = {middle.x_mps[l], middle.y_mps[l], middle.z_mps[l]};
      const double end_at[3] = {end.x_mps[l], end.y_mps[l], end.z_mps[l]};
      for (std::size_t axis = 0; axis < 3; ++axis) {
        block.current_I_mps[0][axis][l] = on[l] ? start[axis] : 0.0;
        block.current_I_mps[1][axis][l] = middle_at[axis];
        block.current_I_mps[2][axis][l] = on[l] ? end_at[axis] : 0.0;
      }
      current_x[l] = end.x_mps[l];
      current_y[l] = end.y_mps[l];
      current_z[l] = end.z_mps[l];
    }
    rk4_step_lanes(constants, block, step_s, body);

    // The state's bounds (Sprite200Model::check at the next tick's time, as the plant checks).
    run_lane_body(
        body, "run_whole_ticks_in_lanes", [&] { broken_sse2(block, out_of_bounds); },
        [&] { broken_avx2(block, out_of_bounds); }, [&] { broken_avx512(block, out_of_bounds); });
    for (std::size_t l = 0; l < n; ++l) {
      if (!alive[l]) continue;
      ++runs[l].outcome->ticks_in_lanes;  // its step was taken in the lanes, checked or not
      if (lane_holds(out_of_bounds, l)) {
        try {
          runs[l].simulator->model().check(plant_lane_state(block, l), t + period_s);
          throw std::logic_error("run_whole_ticks_in_lanes: a state out of bounds passed");
        } catch (const SimulationError& error) {
          fail(l, error);
        }
      }
    }
    set_stage_base(block, body);
  }
  for (std::size_t l = 0; l < n; ++l) {
    if (alive[l]) runs[l].outcome->metrics = metrics.result(l);
  }
}

}  // namespace auvsim

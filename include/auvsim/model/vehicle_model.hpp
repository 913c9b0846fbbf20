// What a vehicle model is, for the simulator and the autopilot. A model is a value with
// constant parameters (like MuJoCo's mjModel) that offers
//   * its state layout (names, units, meaning) and a fixed-size State (std::array),
//   * its derivative, a pure function of (parameters, state, actuator input, current),
//   * the Measurement of its true state (what perfect sensors would give the autopilot) and
//     the log fields it fills from the state and that measurement,
//   * a projection after each integration step (e.g. fin angles kept at their stops) and a
//     check that the state is still physical (throws SimulationError).
// The simulator is a template over this concept (sim/simulator.hpp, defined in the header, so a
// model outside the library works too), and the derivative is called without virtual
// dispatch. The Autopilot and the model-based controllers read their model terms (I_r, f_N,
// f_M, fin coefficients) from a `Vehicle`, so `params()` must be one or convert to one; a model
// whose controllers need other terms widens that interface first.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <span>
#include <string_view>
#include <tuple>

#include "auvsim/core/frames.hpp"

namespace auvsim {

struct Vehicle;  // model/vehicle.hpp: the parameters the Autopilot and controllers read

/// Sensor picture handed to the autopilot at each control tick: what a real vehicle measures
/// (attitude, depth, and the absolute, over-ground body velocity a DVL with bottom lock
/// gives), never the current. Position in {I} (NED), velocities in {B}.
/// Written over the value type (core/value_type.hpp): Measurement for one run, MeasurementOf<V>
/// for the runs of a lockstep block, a lane each (the control laws read either).
template <class V>
struct alignas(sizeof(V)) MeasurementOf {
  V time_s{};
  V x_m{}, y_m{}, z_m{};        ///< {I}, z positive down
  V phi_rad{};                  ///< roll (0 in 5-DOF models)
  V theta_rad{};                ///< pitch, nose-up positive
  V psi_rad{};                  ///< yaw, wrapped to (−π, π]
  V u_mps{}, v_mps{}, w_mps{};  ///< absolute (over-ground) body velocity
  V p_radps{};                  ///< roll rate (0 in 5-DOF models)
  V q_radps{}, r_radps{};       ///< pitch and yaw rates
  /// Its fields, for set_lane (core/value_type.hpp).
  static auto lane_fields(auto& m) {
    return std::tie(m.time_s, m.x_m, m.y_m, m.z_m, m.phi_rad, m.theta_rad, m.psi_rad, m.u_mps,
                    m.v_mps, m.w_mps, m.p_radps, m.q_radps, m.r_radps);
  }
};
using Measurement = MeasurementOf<double>;

/// What the autopilot sends to the actuators, held over one control period.
struct ActuatorCommand {
  double rudder_rad = 0;    ///< δ_d of the vertical fins (saturated)
  double elevator_rad = 0;  ///< δ_d of the horizontal fins (saturated)
  double propeller_rpm = 0;
};

/// One row of the log every model fills at each control tick: the vehicle's part of a
/// LogRecord (sim/record.hpp). Positions in {I}, velocities in {B}, angles in rad.
struct VehicleLog {
  double x_m = 0, y_m = 0, z_m = 0;
  double phi_rad = 0, theta_rad = 0;
  double psi_rad = 0;  ///< continuous (not wrapped), so that turns can be counted
  double u_mps = 0, v_mps = 0, w_mps = 0;        ///< absolute (over-ground) body velocity
  double u_r_mps = 0, v_r_mps = 0, w_r_mps = 0;  ///< relative to the water
  double p_radps = 0, q_radps = 0, r_radps = 0;
  double rudder_rad = 0, elevator_rad = 0;  ///< fin angles reached by the servos
};

/// The log row of a state from its truth measurement `truth` (pose, over-ground velocity and
/// rates), with ψ continuous, the velocity through the water {B} and the fin angles reached.
inline VehicleLog vehicle_log_from(const Measurement& truth, double psi_continuous_rad,
                                   const Vector3& velocity_through_water_B, double rudder_rad,
                                   double elevator_rad) {
  return {.x_m = truth.x_m,
          .y_m = truth.y_m,
          .z_m = truth.z_m,
          .phi_rad = truth.phi_rad,
          .theta_rad = truth.theta_rad,
          .psi_rad = psi_continuous_rad,
          .u_mps = truth.u_mps,
          .v_mps = truth.v_mps,
          .w_mps = truth.w_mps,
          .u_r_mps = velocity_through_water_B.x,
          .v_r_mps = velocity_through_water_B.y,
          .w_r_mps = velocity_through_water_B.z,
          .p_radps = truth.p_radps,
          .q_radps = truth.q_radps,
          .r_radps = truth.r_radps,
          .rudder_rad = rudder_rad,
          .elevator_rad = elevator_rad};
}

/// Initial condition of a run as a scenario gives it (the rest of the state starts at zero).
struct InitialCondition {
  double u_r_mps = 0;  ///< surge through the water
  double z_m = 0;      ///< depth (NED, positive down)
  double psi_rad = 0;
  double theta_rad = 0;
};

/// One state variable: its name (as in messages and logs), unit and meaning.
struct StateVariable {
  std::string_view name;
  std::string_view unit;
  std::string_view meaning;
};

template <class M>
concept VehicleModel = requires(const M& model, typename M::State& state,
                                const typename M::State& cstate, const typename M::Input& input,
                                const ActuatorCommand& command, const Vector3& current_I,
                                const InitialCondition& initial, double t_s) {
  typename M::Params;
  requires std::convertible_to<const typename M::Params&, const Vehicle&>;
  { M::state_layout() } -> std::convertible_to<std::span<const StateVariable>>;
  { model.params() } -> std::convertible_to<const typename M::Params&>;
  { model.initial_state(initial) } -> std::same_as<typename M::State>;
  { model.input(command) } -> std::same_as<typename M::Input>;
  { model.derivative(cstate, input, current_I) } -> std::same_as<typename M::State>;
  {model.project(state)};
  {model.check(cstate, t_s)};
  { model.measure(cstate, current_I, t_s) } -> std::same_as<Measurement>;
  { model.log(cstate, Measurement{}) } -> std::same_as<VehicleLog>;
  { input.thrust_N } -> std::convertible_to<double>;  // logged each tick
};

/// Optional for a VehicleModel: work shared by the measurement and the four stages of an RK4
/// step (the Sprite 200 model shares the attitude's sines and cosines). `stage_base(s)` is
/// computed once at the step's start s; `derivative(stage, input, current_I, base)` must equal
/// `derivative(stage, input, current_I)` to round-off, and `measure(s, current_I, t, base)`
/// must equal `measure(s, current_I, t)` bit for bit. The Simulator uses it where a model has it.
template <class M>
concept StagedVehicleModel = VehicleModel<M> &&
    requires(const M& model, const typename M::State& cstate, const typename M::Input& input,
             const Vector3& current_I, const typename M::StageBase& base, double t_s) {
  { model.stage_base(cstate) } -> std::same_as<typename M::StageBase>;
  { model.derivative(cstate, input, current_I, base) } -> std::same_as<typename M::State>;
  { model.measure(cstate, current_I, t_s, base) } -> std::same_as<Measurement>;
};

}  // namespace auvsim

// What the simulator hands its sinks at every control tick: one LogRecord, the same for every
// vehicle model, and the TickSink interface that receives it (trace recorders, streaming
// metrics, CSV writers, user callbacks).
#pragma once

#include <cstddef>
#include <functional>
#include <span>

#include "auvsim/core/frames.hpp"
#include "auvsim/guidance/guidance.hpp"
#include "auvsim/model/vehicle_model.hpp"

namespace auvsim {

/// One control tick, taken before the plant moves on: the vehicle's state, what the autopilot
/// decided, and the current. SI units, angles in rad, {I} NED, velocities in {B}.
struct LogRecord {
  std::size_t tick = 0;  ///< 0 … ticks; time_s = tick · control_period_s
  double time_s = 0;
  VehicleLog vehicle;
  double psi_reference_rad = 0;    ///< as guidance reports it (before any prefilter)
  double z_reference_m = 0;        ///< as guidance reports it
  double theta_reference_rad = 0;  ///< θ_d of the depth controller; NaN when it has none
  double rudder_command_rad = 0;   ///< saturated δ_d
  double elevator_command_rad = 0;
  double thrust_N = 0;
  Vector3 current_I{};
  double current_speed_mps = 0;
  /// The guidance law's own log fields (names in RunStart::guidance_fields); none for the
  /// schedules.
  GuidanceLogValues guidance_log;
};

/// What a run tells its sinks before the first tick.
struct RunStart {
  /// The names, units and meanings of LogRecord::guidance_log's values; valid during
  /// on_start only (copy what is kept).
  std::span<const GuidanceLogField> guidance_fields;
  /// Whether the plant rolls (a 6-DOF one): its roll and roll rate are then worth logging.
  bool roll = false;
};

/// An observer of a run. on_start is called once before the first tick, on_tick at every
/// control tick in order, on_finish once after the last tick (not after a run that throws).
class TickSink {
 public:
  virtual ~TickSink() = default;
  virtual void on_start(const RunStart& /*run*/) {}
  virtual void on_tick(const LogRecord& record) = 0;
  virtual void on_finish() {}
};

/// Calls a function at every tick (for users' own logging or live plots).
class CallbackSink final : public TickSink {
 public:
  explicit CallbackSink(std::function<void(const LogRecord&)> callback)
      : callback_(std::move(callback)) {}
  void on_tick(const LogRecord& record) override { callback_(record); }

 private:
  std::function<void(const LogRecord&)> callback_;
};

}  // namespace auvsim

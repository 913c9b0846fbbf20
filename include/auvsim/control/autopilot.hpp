// The Autopilot: the one object a vehicle's real-time loop calls, and the one the simulator
// calls. Each control tick (every control_period_s):
//   guidance:    ψ_d, z_d (and rates) = guidance.update(m): by default the reference schedules
//                at m.time_s through the optional prefilters (guidance/schedule_guidance.hpp),
//                or a law installed with set_guidance (guidance/guidance.hpp)
//   controllers: τ_r = heading.update(m, ψ_d),  τ_q = depth.update(m, z_d)   [N·m]
//   allocation:  δ_r,d = sat(τ_r / (½ρ A_r C_L x_r V_m²) / K),  likewise δ_q,d   (FinAllocation)
//                with V_m = |ν_m| the measured over-ground speed (floored at 0.5 m/s)
// and a fixed propeller speed. A controller of type fixed or none holds its fin command.
//
// Usage on a vehicle:
//   Autopilot autopilot(config, vehicle);           // once; throws for invalid gains
//   every control period: AutopilotOutput out = autopilot.update(measurement);
//                         send out.command to the servos and the propeller.
#pragma once

#include <memory>

#include "auvsim/actuators/fin_allocation.hpp"
#include "auvsim/control/controller.hpp"
#include "auvsim/control/factory.hpp"
#include "auvsim/core/value_type.hpp"
#include "auvsim/guidance/guidance.hpp"
#include "auvsim/guidance/reference.hpp"
#include "auvsim/model/vehicle.hpp"
#include "auvsim/model/vehicle_model.hpp"

namespace auvsim {

struct AutopilotConfig {
  double control_period_s = 0.01;  ///< dt handed to guidance and the controllers
  HeadingControlConfig heading;
  DepthControlConfig depth;
  ReferenceGuidance guidance;  ///< the schedules the default guidance follows
  double propeller_rpm = 0;    ///< held constant (the paper has no speed controller)
};

/// What one tick of the autopilot decided, and why.
struct AutopilotOutput {
  ActuatorCommand command;  ///< saturated fin commands and propeller speed
  /// Demanded moments [N·m] (NaN for an axis without a control law).
  double yaw_moment_Nm = 0;
  double pitch_moment_Nm = 0;
  ReferenceSample heading_reference;  ///< as guidance reports it (before a prefilter) [rad]
  ReferenceSample depth_reference;    ///< as guidance reports it (before a prefilter) [m]
  double theta_reference_rad = 0;     ///< θ_d of the depth controller, NaN without one
  GuidanceLogValues guidance_log;     ///< the guidance law's own log fields
};

/// The autopilot's last stage over the value type (core/value_type.hpp), for one run and for
/// the lanes of a lockstep block (control/autopilot_lanes.hpp): the fin commands for the
/// demanded moments by the fin allocation, saturated, or the fixed fin of an axis without a
/// law; and whether each command was finite before saturation (the autopilot refuses one that
/// is not).
template <class V>
struct alignas(sizeof(V)) FinStageOf {
  V rudder_rad{};    ///< saturated
  V elevator_rad{};  ///< saturated
  Mask<V> rudder_finite{};
  Mask<V> elevator_finite{};
};
template <class V>
inline AUVSIM_VALUE_INLINE FinStageOf<V> fin_stage(const FinAllocationOf<V>& allocation,
                                                   const V& measured_speed_mps, bool heading_law,
                                                   const V& yaw_moment_Nm,
                                                   const V& fixed_rudder_rad, bool depth_law,
                                                   const V& pitch_moment_Nm,
                                                   const V& fixed_elevator_rad) {
  const V rudder = heading_law ? allocation.rudder_for_moment(yaw_moment_Nm, measured_speed_mps)
                               : fixed_rudder_rad;
  const V elevator = depth_law ? allocation.elevator_for_moment(pitch_moment_Nm, measured_speed_mps)
                               : fixed_elevator_rad;
  return {allocation.saturate_rudder(rudder), allocation.saturate_elevator(elevator),
          finite_mask(rudder), finite_mask(elevator)};
}

class Autopilot {
 public:
  /// Builds the controllers the config names. Throws InvalidParameterError for invalid gains.
  Autopilot(const AutopilotConfig& config, const Vehicle& vehicle);

  /// Back to the state before the first update (guidance, filters, integrals).
  void reset();
  /// One control tick at m.time_s. Does not allocate. Throws SimulationError when a control
  /// law produces a non-finite fin command (naming the time and the fin).
  AutopilotOutput update(const Measurement& m);
  /// update() in its two parts, for a driver that runs the controllers of several autopilots in
  /// lanes (control/autopilot_lanes.hpp): update(m) is decide(m, guide(m)).
  /// The guidance law's references at m (it advances the law's state).
  GuidanceOutput guide(const Measurement& m);
  /// The controllers and the fin allocation for guidance's references.
  AutopilotOutput decide(const Measurement& m, const GuidanceOutput& guidance);
  /// The output of a tick at time t_s whose moments [N·m] (NaN for an axis without a law), θ_d
  /// and fin stage were computed elsewhere from guidance's references; throws SimulationError
  /// as update() does for a non-finite fin command.
  AutopilotOutput output(double t_s, const GuidanceOutput& guidance, double yaw_moment_Nm,
                         double pitch_moment_Nm, double theta_reference_rad,
                         const FinStageOf<double>& fins) const;

  /// Runs `controller` on the heading axis in place of the one the config names: a user's own
  /// law (in C++, or written in Python through the bindings). It is reset now; the fin
  /// allocation turns its moment into a rudder command as for the built-in laws. nullptr: no
  /// law, the rudder held at the config's fixed_fin_rad.
  void set_heading_controller(std::unique_ptr<HeadingController> controller);
  /// The same for the depth axis.
  void set_depth_controller(std::unique_ptr<DepthController> controller);
  /// Runs `guidance` in place of the config's schedules (a path follower, a user's own law in
  /// C++ or Python). It is reset now. Throws std::invalid_argument for nullptr or a law whose
  /// log fields cannot be trace columns (guidance_log_fields_problem).
  void set_guidance(std::unique_ptr<Guidance> guidance);

  const AutopilotConfig& config() const { return config_; }
  const HeadingController* heading_controller() const { return heading_.get(); }
  const DepthController* depth_controller() const { return depth_.get(); }
  const Guidance& guidance() const { return *guidance_; }
  const FinAllocation& allocation() const { return allocation_; }

 private:
  AutopilotConfig config_;
  FinAllocation allocation_;
  std::unique_ptr<HeadingController> heading_;
  std::unique_ptr<DepthController> depth_;
  std::unique_ptr<Guidance> guidance_;
  std::size_t guidance_log_count_ = 0;  ///< guidance_->log_fields().size()
};

}  // namespace auvsim

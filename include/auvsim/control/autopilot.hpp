// The Autopilot: the one object a vehicle's real-time loop calls, and the one the simulator
// calls. Each control tick (every control_period_s):
//   guidance:    ψ_d, z_d (and rates) from the reference schedules at m.time_s, through the
//                optional prefilters (guidance/reference.hpp)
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
#include "auvsim/guidance/reference.hpp"
#include "auvsim/model/vehicle.hpp"
#include "auvsim/model/vehicle_model.hpp"

namespace auvsim {

struct AutopilotConfig {
  double control_period_s = 0.01;  ///< dt handed to the controllers and the prefilters
  HeadingControlConfig heading;
  DepthControlConfig depth;
  ReferenceGuidance guidance;
  double propeller_rpm = 0;  ///< held constant (the paper has no speed controller)
};

/// What one tick of the autopilot decided, and why.
struct AutopilotOutput {
  ActuatorCommand command;  ///< saturated fin commands and propeller speed
  /// Demanded moments [N·m] (NaN for an axis without a control law).
  double yaw_moment_Nm = 0;
  double pitch_moment_Nm = 0;
  ReferenceSample heading_reference;  ///< as scheduled, before the prefilter [rad]
  ReferenceSample depth_reference;    ///< as scheduled, before the prefilter [m]
  double theta_reference_rad = 0;     ///< θ_d of the depth controller, NaN without one
};

class Autopilot {
 public:
  /// Builds the controllers the config names. Throws InvalidParameterError for invalid gains.
  Autopilot(const AutopilotConfig& config, const Vehicle& vehicle);

  /// Back to the state before the first update (filters, integrals, prefilters).
  void reset();
  /// One control tick at m.time_s. Does not allocate. Throws SimulationError when a control
  /// law produces a non-finite fin command (naming the time and the fin).
  AutopilotOutput update(const Measurement& m);

  /// Runs `controller` on the heading axis in place of the one the config names: a user's own
  /// law (in C++, or written in Python through the bindings). It is reset now; the fin
  /// allocation turns its moment into a rudder command as for the built-in laws. nullptr: no
  /// law, the rudder held at the config's fixed_fin_rad.
  void set_heading_controller(std::unique_ptr<HeadingController> controller);
  /// The same for the depth axis.
  void set_depth_controller(std::unique_ptr<DepthController> controller);

  const AutopilotConfig& config() const { return config_; }
  const HeadingController* heading_controller() const { return heading_.get(); }
  const DepthController* depth_controller() const { return depth_.get(); }

 private:
  AutopilotConfig config_;
  FinAllocation allocation_;
  std::unique_ptr<HeadingController> heading_;
  std::unique_ptr<DepthController> depth_;
  ReferenceFilter heading_prefilter_;
  ReferenceFilter depth_prefilter_;
};

}  // namespace auvsim

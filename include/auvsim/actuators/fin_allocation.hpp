// Fin allocation: demanded moments → fin commands. The autopilot's last stage, the same on a
// vehicle as in the simulator:
//   δ_d = sat_{±δ_max/K}( τ / (½ ρ A C_L x V_m²) / K ),   V_m = max(|ν_m|, kSpeedFloor_mps)
// the inverse of the fin relation (paper eq. 2) at the measured over-ground speed |ν_m| (the
// autopilot does not know its speed through the water), divided by the servo gain K because
// the servo settles at K·δ_d (eq. 3), and saturated so that K·δ_d stays within ±δ_max.
#pragma once

#include "auvsim/model/vehicle.hpp"

namespace auvsim {

struct FinCommands {
  double rudder_rad = 0;    ///< saturated δ_d of the vertical fins
  double elevator_rad = 0;  ///< saturated δ_d of the horizontal fins
};

class FinAllocation {
 public:
  explicit FinAllocation(const Vehicle& vehicle)
      : rudder_(vehicle.rudder),
        elevator_(vehicle.elevator),
        servo_(vehicle.servo),
        rho_(vehicle.body.water_density_kg_m3) {}

  /// The rudder command [rad] that delivers yaw moment τ_r [N·m] at measured speed [m/s],
  /// before saturation. Non-finite for a non-finite moment.
  double rudder_for_moment(double yaw_moment_Nm, double measured_speed_mps) const;
  double elevator_for_moment(double pitch_moment_Nm, double measured_speed_mps) const;
  /// The largest pitch moment [N·m] the saturated elevator command delivers at the measured
  /// speed, by the same fin relation: ½ρ A C_L x V_m² δ_max (the elevator's limit; the servo
  /// settles at K·δ_d).
  double max_elevator_moment(double measured_speed_mps) const;
  /// Saturates a fin command so that K·δ_d stays within the fin's ±δ_max.
  double saturate_rudder(double command_rad) const;
  double saturate_elevator(double command_rad) const;

  const ServoParams& servo() const { return servo_; }

 private:
  FinParams rudder_;
  FinParams elevator_;
  ServoParams servo_;
  double rho_;
};

}  // namespace auvsim

// Fin allocation: demanded moments → fin commands. The autopilot's last stage, the same on a
// vehicle as in the simulator:
//   δ_d = sat_{±δ_max/K}( τ / (½ ρ A C_L x V_m²) / K ),   V_m = max(|ν_m|, kSpeedFloor_mps)
// the inverse of the fin relation (paper eq. 2) at the measured over-ground speed |ν_m| (the
// autopilot does not know its speed through the water), divided by the servo gain K because
// the servo settles at K·δ_d (eq. 3), and saturated so that K·δ_d stays within ±δ_max.
// Written once over the value type (core/value_type.hpp): FinAllocation for one run,
// FinAllocationOf<V> with a vehicle per lane for the runs of a lockstep block.
#pragma once

#include <cstddef>
#include <type_traits>

#include "auvsim/actuators/fins.hpp"
#include "auvsim/core/value_type.hpp"
#include "auvsim/model/vehicle.hpp"

namespace auvsim {

struct FinCommands {
  double rudder_rad = 0;    ///< saturated δ_d of the vertical fins
  double elevator_rad = 0;  ///< saturated δ_d of the horizontal fins
};

template <class V>
class alignas(sizeof(V)) FinAllocationOf {
 public:
  /// Every lane zero, for set_lane to fill.
  FinAllocationOf() = default;
  explicit FinAllocationOf(const Vehicle& vehicle) requires std::is_same_v<V, double>
      : rudder_coefficient_(vehicle.rudder.moment_coefficient(vehicle.body.water_density_kg_m3)),
        elevator_coefficient_(
            vehicle.elevator.moment_coefficient(vehicle.body.water_density_kg_m3)),
        servo_gain_(vehicle.servo.gain),
        elevator_limit_rad_(vehicle.servo.elevator_limit_rad()),
        rudder_command_limit_rad_(vehicle.servo.rudder_limit_rad() / vehicle.servo.gain),
        elevator_command_limit_rad_(vehicle.servo.elevator_limit_rad() / vehicle.servo.gain) {}

  /// The rudder command [rad] that delivers yaw moment τ_r [N·m] at measured speed [m/s],
  /// before saturation. Non-finite for a non-finite moment.
  AUVSIM_VALUE_INLINE V rudder_for_moment(const V& yaw_moment_Nm,
                                          const V& measured_speed_mps) const {
    return fin_angle_for_moment_value(rudder_coefficient_, measured_speed_mps, yaw_moment_Nm) /
           servo_gain_;
  }
  AUVSIM_VALUE_INLINE V elevator_for_moment(const V& pitch_moment_Nm,
                                            const V& measured_speed_mps) const {
    return fin_angle_for_moment_value(elevator_coefficient_, measured_speed_mps, pitch_moment_Nm) /
           servo_gain_;
  }
  /// The largest pitch moment [N·m] the saturated elevator command delivers at the measured
  /// speed, by the same fin relation: ½ρ A C_L x V_m² δ_max (the elevator's limit; the servo
  /// settles at K·δ_d).
  AUVSIM_VALUE_INLINE V max_elevator_moment(const V& measured_speed_mps) const {
    const V speed = max_value(abs_value(measured_speed_mps), V{} + kSpeedFloor_mps);
    return elevator_coefficient_ * speed * speed * elevator_limit_rad_;
  }
  /// Saturates a fin command so that K·δ_d stays within the fin's ±δ_max.
  AUVSIM_VALUE_INLINE V saturate_rudder(const V& command_rad) const {
    return saturate_fin_value(rudder_command_limit_rad_, command_rad);
  }
  AUVSIM_VALUE_INLINE V saturate_elevator(const V& command_rad) const {
    return saturate_fin_value(elevator_command_limit_rad_, command_rad);
  }

  /// Its fields, for set_lane (core/value_type.hpp).
  static auto lane_fields(auto& a) {
    return std::tie(a.rudder_coefficient_, a.elevator_coefficient_, a.servo_gain_,
                    a.elevator_limit_rad_, a.rudder_command_limit_rad_,
                    a.elevator_command_limit_rad_);
  }

 private:
  V rudder_coefficient_{};          ///< ½ ρ A C_L x of the vertical fins [N·m/(rad·(m/s)²)]
  V elevator_coefficient_{};        ///< the same of the horizontal fins
  V servo_gain_{};                  ///< K
  V elevator_limit_rad_{};          ///< δ_max of the elevator
  V rudder_command_limit_rad_{};    ///< δ_max / K of the rudder
  V elevator_command_limit_rad_{};  ///< δ_max / K of the elevator
};

/// The fin allocation of one run.
using FinAllocation = FinAllocationOf<double>;

}  // namespace auvsim

#include "auvsim/actuators/fin_allocation.hpp"

#include <algorithm>
#include <cmath>

#include "auvsim/actuators/fins.hpp"

namespace auvsim {

double FinAllocation::rudder_for_moment(double yaw_moment_Nm, double measured_speed_mps) const {
  return fin_angle_for_moment(rudder_, rho_, measured_speed_mps, yaw_moment_Nm) / servo_.gain;
}

double FinAllocation::elevator_for_moment(double pitch_moment_Nm, double measured_speed_mps) const {
  return fin_angle_for_moment(elevator_, rho_, measured_speed_mps, pitch_moment_Nm) / servo_.gain;
}

double FinAllocation::max_elevator_moment(double measured_speed_mps) const {
  const double speed = std::max(std::abs(measured_speed_mps), kSpeedFloor_mps);
  return elevator_.moment_coefficient(rho_) * speed * speed * servo_.elevator_limit_rad();
}

double FinAllocation::saturate_rudder(double command_rad) const {
  return saturate_fin_command(servo_, servo_.rudder_limit_rad(), command_rad);
}

double FinAllocation::saturate_elevator(double command_rad) const {
  return saturate_fin_command(servo_, servo_.elevator_limit_rad(), command_rad);
}

}  // namespace auvsim

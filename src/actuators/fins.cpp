#include "auvsim/actuators/fins.hpp"

#include <algorithm>
#include <cmath>

#include "auvsim/core/numeric.hpp"

namespace auvsim {

double fin_moment(const FinParams& fin, double rho, double speed_mps, double angle_rad) {
  return fin.moment_coefficient(rho) * speed_mps * speed_mps * angle_rad;
}

double fin_angle_for_moment(const FinParams& fin, double rho, double speed_mps, double moment_Nm) {
  const double speed = std::max(std::abs(speed_mps), kSpeedFloor_mps);
  return moment_Nm / (fin.moment_coefficient(rho) * speed * speed);
}

double saturate_fin_command(const ServoParams& servo, double command_rad) {
  const double limit = servo.max_angle_rad / servo.gain;
  return std::clamp(command_rad, -limit, limit);
}

double servo_rate(const ServoParams& servo, double command_rad, double angle_rad) {
  const double rate = (servo.gain * command_rad - angle_rad) / servo.time_constant_s;
  if (angle_rad >= servo.max_angle_rad && rate > 0) return 0.0;
  if (angle_rad <= -servo.max_angle_rad && rate < 0) return 0.0;
  return rate;
}

double thrust_N(const ThrusterParams& thruster, double rpm) {
  const double n = std::clamp(rpm, -thruster.max_rpm, thruster.max_rpm);
  return thruster.thrust_coefficient_N_per_rpm2 * n * std::abs(n);
}

}  // namespace auvsim

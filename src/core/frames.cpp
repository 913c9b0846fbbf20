#include "auvsim/core/frames.hpp"

#include <cmath>

namespace auvsim {

Vector3 inertial_to_body(double theta_rad, double psi_rad, const Vector3& v_I) {
  return inertial_to_body(sin_cos(theta_rad), sin_cos(psi_rad), v_I);
}

Vector3 body_to_inertial(double theta_rad, double psi_rad, const Vector3& v_B) {
  const double ct = std::cos(theta_rad), st = std::sin(theta_rad);
  const double cp = std::cos(psi_rad), sp = std::sin(psi_rad);
  return {v_B.x * cp * ct - v_B.y * sp + v_B.z * cp * st,  //
          v_B.x * sp * ct + v_B.y * cp + v_B.z * sp * st,  //
          -v_B.x * st + v_B.z * ct};
}

}  // namespace auvsim

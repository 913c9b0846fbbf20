#include "auvsim/core/frames.hpp"

#include <cmath>

#include "auvsim/core/sincos.hpp"

namespace auvsim {

Vector3 inertial_to_body(double theta_rad, double psi_rad, const Vector3& v_I) {
  return inertial_to_body(sin_cos(theta_rad), sin_cos(psi_rad), v_I);
}

Vector3 body_to_inertial(double theta_rad, double psi_rad, const Vector3& v_B) {
  const SinCos theta = trig::sincos_of(theta_rad), psi = trig::sincos_of(psi_rad);
  const double ct = theta.cos, st = theta.sin;
  const double cp = psi.cos, sp = psi.sin;
  return {v_B.x * cp * ct - v_B.y * sp + v_B.z * cp * st,  //
          v_B.x * sp * ct + v_B.y * cp + v_B.z * sp * st,  //
          -v_B.x * st + v_B.z * ct};
}

}  // namespace auvsim

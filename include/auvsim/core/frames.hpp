// Vectors and frame rotations. Frames: {I} North-East-Down inertial; {B} body (x forward,
// y starboard, z down). Names carry the frame: v_I is in {I}, v_B in {B}.
#pragma once

#include "auvsim/core/trig.hpp"

namespace auvsim {

/// A vector of three components [m/s for velocities, m for positions].
struct Vector3 {
  double x = 0, y = 0, z = 0;
};

/// Body components from inertial ones with roll zero: R(θ, ψ)ᵀ v_I, R = R_z(ψ) R_y(θ).
Vector3 inertial_to_body(double theta_rad, double psi_rad, const Vector3& v_I);
/// The same from the sines and cosines of θ and ψ, over the value type (core/value_type.hpp:
/// a double, or lanes of runs in lockstep): out = the body components of (x, y, z)_I.
template <class V>
inline void inertial_to_body_value(const V& sin_theta, const V& cos_theta, const V& sin_psi,
                                   const V& cos_psi, const V& x_I, const V& y_I, const V& z_I,
                                   V& x_B, V& y_B, V& z_B) {
  const V &ct = cos_theta, &st = sin_theta, &cp = cos_psi, &sp = sin_psi;
  x_B = x_I * cp * ct + y_I * sp * ct - z_I * st;
  y_B = -x_I * sp + y_I * cp;
  z_B = x_I * cp * st + y_I * sp * st + z_I * ct;
}
/// The same from the sines and cosines of θ and ψ.
inline Vector3 inertial_to_body(const SinCos& theta, const SinCos& psi, const Vector3& v_I) {
  Vector3 v_B;
  inertial_to_body_value(theta.sin, theta.cos, psi.sin, psi.cos, v_I.x, v_I.y, v_I.z, v_B.x, v_B.y,
                         v_B.z);
  return v_B;
}
/// Inertial components from body ones with roll zero: R(θ, ψ) v_B.
Vector3 body_to_inertial(double theta_rad, double psi_rad, const Vector3& v_B);

}  // namespace auvsim

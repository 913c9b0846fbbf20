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
/// The same from the sines and cosines of θ and ψ.
inline Vector3 inertial_to_body(const SinCos& theta, const SinCos& psi, const Vector3& v_I) {
  const double ct = theta.cos, st = theta.sin, cp = psi.cos, sp = psi.sin;
  return {v_I.x * cp * ct + v_I.y * sp * ct - v_I.z * st,  //
          -v_I.x * sp + v_I.y * cp,                        //
          v_I.x * cp * st + v_I.y * sp * st + v_I.z * ct};
}
/// Inertial components from body ones with roll zero: R(θ, ψ) v_B.
Vector3 body_to_inertial(double theta_rad, double psi_rad, const Vector3& v_B);

}  // namespace auvsim

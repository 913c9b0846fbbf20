// Stability of straight and level motion of a 6-DOF vehicle: the eigenvalues of the motion
// linearised about u = speed, all else zero, in each plane (Prestero 2001, Ch. 6, and the
// classic controls-fixed stability of submarines). The Jacobian is taken from the model's own
// derivative by central differences, so it is the model as simulated, not a separate
// linear model. A positive real part is an unstable mode.
#pragma once

#include <complex>
#include <vector>

#include "auvsim/model/prestero6dof.hpp"

namespace auvsim {

struct PlaneStability {
  std::vector<std::complex<double>> eigenvalues;  ///< [1/s], sorted by real part, largest first
  bool stable = false;                            ///< every real part < 0
};

struct StraightLineStability {
  double speed_mps = 0;
  /// Sway, roll rate, yaw rate, roll (v, p, r, φ); with roll locked, v and r. Heading and
  /// position are neutral and left out.
  PlaneStability horizontal;
  /// Heave, pitch rate, pitch (w, q, θ), fins fixed at zero.
  PlaneStability vertical;
  /// The same with the stern planes on a pitch hold δs = k_θ θ + k_q q.
  PlaneStability vertical_with_pitch_hold;
};

/// Throws InvalidParameterError for a speed that is not > 0.
StraightLineStability straight_line_stability(const SixDofRigidBody& body, double speed_mps,
                                              double pitch_hold_kp = 3, double pitch_hold_kd = 2);

}  // namespace auvsim

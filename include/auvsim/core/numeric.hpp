// Small numeric helpers shared by every part: angle units and wrapping, sat and sign.
#pragma once

#include <cmath>
#include <numbers>

namespace auvsim {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

/// Wraps an angle to (−π, π].
inline double wrap_angle(double rad) {
  // Already in (−π, π]: std::remainder would return it unchanged (it is exact), so skip the
  // library call that otherwise costs more than the rest of a controller update.
  if (rad > -kPi && rad <= kPi) return rad;
  double wrapped = std::remainder(rad, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

/// The saturation function sat(x) = x for |x| ≤ 1, sign(x) otherwise.
inline double sat(double x) { return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x); }

/// The true sign function (sign(0) = 0).
inline double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

/// Relative tolerance for "is a whole multiple of" and "is within a limit" checks on numbers
/// read from files (0.1 written in a file is not exactly a tenth).
inline constexpr double kRelativeTolerance = 1e-9;

/// Below this speed, laws and inverses that divide by the speed (the inverse fin relation,
/// the depth kinematics ż ≈ −u θ) use this value instead, so a slow or stopped vehicle is
/// never asked for an unbounded fin angle or pitch [m/s].
inline constexpr double kSpeedFloor_mps = 0.5;

}  // namespace auvsim

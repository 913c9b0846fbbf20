// Sine and cosine of an angle near one whose sine and cosine are known. The four stages of an
// RK4 step turn the attitude by a few milliradians from the step's start; the angle-addition
// formulas with the increment's Taylor series give the stage's sine and cosine to round-off
// for a fraction of the cost of a full sine and cosine (docs/performance.md). The full ones are
// auvsim's own (core/sincos.hpp), not the C library's.
#pragma once

#include <cmath>

#include "auvsim/core/sincos.hpp"

namespace auvsim {

/// sin and cos of an angle [rad]: trig::sincos_of (core/sincos.hpp).
inline SinCos sin_cos(double angle_rad) { return trig::sincos_of(angle_rad); }

/// The increment beyond which sin_cos_near calls sin_cos [rad] (an RK4 stage of 10 ms turns the
/// vehicle by about 0.01 rad at its fastest).
inline constexpr double kSinCosNearMaxIncrement_rad = 1.0 / 32;

/// sin d and cos d of a small increment d by their Taylor series to d⁹ and d¹⁰ in Horner form
/// (for |d| ≤ 1/32 the first term left out is below 1e-24).
inline SinCos sin_cos_of_small(double d) {
  const double d2 = d * d;
  return {
      d + d * d2 * (-1.0 / 6 + d2 * (1.0 / 120 + d2 * (-1.0 / 5040 + d2 * (1.0 / 362880)))),
      1 + d2 * (-1.0 / 2 +
                d2 * (1.0 / 24 + d2 * (-1.0 / 720 + d2 * (1.0 / 40320 + d2 * (-1.0 / 3628800)))))};
}

/// sin(b + d) = sin b cos d + cos b sin d and cos(b + d) = cos b cos d − sin b sin d.
inline SinCos sin_cos_of_sum(const SinCos& b, const SinCos& d) {
  return {b.sin * d.cos + b.cos * d.sin, b.cos * d.cos - b.sin * d.sin};
}

/// sin and cos of `angle_rad` from those of `base_rad`: with d = angle − base, the sum of base
/// and the series of d (sin_cos_of_small). Farther than 1/32 rad from the base: sin_cos. At
/// angle == base it returns `base` itself, bit for bit.
inline SinCos sin_cos_near(double angle_rad, double base_rad, const SinCos& base) {
  const double d = angle_rad - base_rad;
  if (d == 0) return base;
  if (!(std::abs(d) <= kSinCosNearMaxIncrement_rad)) return sin_cos(angle_rad);
  return sin_cos_of_sum(base, sin_cos_of_small(d));
}

}  // namespace auvsim

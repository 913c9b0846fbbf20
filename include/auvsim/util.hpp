// Small numeric and text helpers shared across the library.
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

namespace auvsim {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

/// Wraps an angle to (−π, π].
inline double wrap_angle(double rad) {
  double wrapped = std::remainder(rad, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

/// The saturation function sat(x) = x for |x| ≤ 1, sign(x) otherwise.
inline double sat(double x) { return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x); }

/// The true sign function (sign(0) = 0).
inline double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

inline double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

/// The candidate closest to `word` by edit distance, or "" when none is reasonably close.
/// Used for "did you mean" in error messages.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

/// "did you mean 'x'?" or a list of the valid names when nothing is close.
std::string suggestion_text(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace auvsim

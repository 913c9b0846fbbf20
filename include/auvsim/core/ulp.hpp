// Error in units in the last place of a double against a more precise reference, for accuracy
// tests and tables (tests/trig_test.cpp, bench/trig_accuracy.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace auvsim {

/// |got − exact| in units in the last place of the double nearest `exact` (subnormals counted in
/// the smallest normal's ulp; infinite where exact rounds to 0 and got does not).
inline double ulp_error(double got, long double exact) {
  const double nearest = static_cast<double>(exact);
  if (nearest == 0) return got == 0 ? 0 : std::numeric_limits<double>::infinity();
  const int exponent = std::max(std::ilogb(nearest), std::numeric_limits<double>::min_exponent - 1);
  const long double ulp = std::ldexp(1.0L, exponent - (std::numeric_limits<double>::digits - 1));
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

}  // namespace auvsim

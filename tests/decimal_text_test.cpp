// The fast fixed-precision writers must give exactly std::to_chars's text (printf's): random
// values over every magnitude, the rounding ties and the boundaries where the exponent or the
// notation changes.
#include "auvsim/io/decimal_text.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace auvsim {
namespace {

std::string general_reference(double x, int digits) {
  char buffer[64];
  return {buffer,
          std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::general, digits).ptr};
}
std::string fixed_reference(double x, int decimals) {
  char buffer[400];
  return {buffer,
          std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::fixed, decimals).ptr};
}
std::string general_fast(double x, int digits) {
  char buffer[64];
  return {buffer, write_general(buffer, buffer + sizeof buffer, x, digits)};
}
std::string fixed_fast(double x, int decimals) {
  char buffer[400];
  return {buffer, write_fixed(buffer, buffer + sizeof buffer, x, decimals)};
}

/// Values a trace holds and values that are hard to round: ties, neighbours of powers of ten,
/// signed zeros, the extremes, non-finite values.
std::vector<double> hard_values() {
  std::vector<double> values{0.0,
                             -0.0,
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::max(),
                             0.5,
                             1.5,
                             2.5,
                             1234565,
                             1234575,
                             12345650,
                             123456.5,
                             999999.5,
                             9999995,
                             0.00012345650000000001,
                             8.92498,
                             0.01,
                             0.0001,
                             0.00001,
                             0.000099999950000000001,
                             0.00009999995,
                             0.00005,
                             0.00015,
                             0.00025,
                             199.99995,
                             200.0,
                             30.00005,
                             -0.00004,
                             -0.00005,
                             1e15,
                             1e16,
                             1e22,
                             1e23,
                             1e-300};
  for (int e = -30; e <= 30; ++e) {
    const double p = std::pow(10.0, e);
    for (double x : {p, std::nextafter(p, 0.0), std::nextafter(p, 1e300), 9.999995 * p,
                     9.9999995 * p, 0.5 * p, 1.00000050 * p, 9.99999949999 * p}) {
      values.push_back(x);
      values.push_back(-x);
    }
  }
  return values;
}

TEST(DecimalTextTest, GeneralMatchesToCharsOnHardValues) {
  for (int digits : {1, 2, 6, 9, 12, 15}) {
    for (double x : hard_values()) {
      ASSERT_EQ(general_fast(x, digits), general_reference(x, digits))
          << "value " << general_reference(x, 17) << ", " << digits << " digits";
    }
  }
}

TEST(DecimalTextTest, FixedMatchesToCharsOnHardValues) {
  for (int decimals : {0, 1, 4, 9, 12}) {
    for (double x : hard_values()) {
      ASSERT_EQ(fixed_fast(x, decimals), fixed_reference(x, decimals))
          << "value " << general_reference(x, 17) << ", " << decimals << " decimals";
    }
  }
}

TEST(DecimalTextTest, MatchesToCharsOnRandomValuesOfEveryMagnitude) {
  std::mt19937_64 generator(20261216);
  std::uniform_real_distribution<double> exponent(-25, 25);
  std::uniform_real_distribution<double> uniform(-1000, 1000);
  for (int i = 0; i < 300000; ++i) {
    const double x = (i % 2 ? 1 : -1) * std::pow(10.0, exponent(generator));
    const double y = uniform(generator);
    // Values on the trace's time grid (k · 0.01 s) and short decimals, which sit near ties.
    const double on_grid = static_cast<double>(i) * 0.01;
    const double short_decimal = static_cast<double>(i % 20000) / 10000.0 + 0.00005;
    for (double v : {x, y, on_grid, short_decimal}) {
      ASSERT_EQ(general_fast(v, 6), general_reference(v, 6)) << general_reference(v, 17);
      ASSERT_EQ(general_fast(v, 9), general_reference(v, 9)) << general_reference(v, 17);
      ASSERT_EQ(fixed_fast(v, 4), fixed_reference(v, 4)) << general_reference(v, 17);
    }
  }
}

}  // namespace
}  // namespace auvsim

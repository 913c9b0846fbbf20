// Text and angle helpers.
#include <gtest/gtest.h>

#include <cmath>

#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/core/trig.hpp"

namespace auvsim {
namespace {

TEST(UtilTest, ClosestMatchFindsTyposIncludingSwappedLetters) {
  const std::vector<std::string> gains = {"k1", "tau", "c1", "E", "P", "M"};
  EXPECT_EQ(closest_match("tua", gains), "tau");  // a swap counts as one edit
  EXPECT_EQ(closest_match("taus", gains), "tau");
  EXPECT_EQ(closest_match("zzzzzz", gains), "");
  EXPECT_NE(suggestion("zzzzzz", gains).find("valid: k1, tau"), std::string::npos);
  EXPECT_EQ(suggestion("TAU", gains), "did you mean 'tau'?");
}

TEST(UtilTest, WrapAngleMapsIntoHalfOpenInterval) {
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);  // (−π, π]
  EXPECT_NEAR(wrap_angle(kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(deg_to_rad(358)), deg_to_rad(-2), 1e-12);
}

}  // namespace
}  // namespace auvsim

namespace auvsim {
namespace {

TEST(SinCosNearTest, EqualsTheLibraryToRoundOffNearTheBaseAndIsExactAtIt) {
  for (double base : {0.0, 0.3, -1.2, 2.9, 3.14159, -7.5, 40.0}) {
    const SinCos at_base = sin_cos(base);
    const SinCos same = sin_cos_near(base, base, at_base);
    EXPECT_EQ(same.sin, at_base.sin);
    EXPECT_EQ(same.cos, at_base.cos);
    for (double d : {1e-12, -3e-7, 1e-4, -2.5e-3, 0.01, -0.03, 0.031, 0.05, -0.4}) {
      const SinCos near = sin_cos_near(base + d, base, at_base);
      EXPECT_NEAR(near.sin, std::sin(base + d), 4e-16) << base << " + " << d;
      EXPECT_NEAR(near.cos, std::cos(base + d), 4e-16) << base << " + " << d;
    }
  }
}

}  // namespace
}  // namespace auvsim

namespace auvsim {
namespace {

TEST(UtilTest, WrapAngleIsTheExactIeeeRemainderInsideAndOutsideItsInterval) {
  const auto reference = [](double x) {
    double r = std::remainder(x, 2.0 * kPi);
    return r <= -kPi ? r + 2.0 * kPi : r;
  };
  for (double x : {0.0, -0.0, kPi, -kPi, std::nextafter(kPi, 0.0), std::nextafter(-kPi, 0.0),
                   std::nextafter(kPi, 4.0), 1.0, -3.0, 7.0, -40.0, 1e6}) {
    EXPECT_EQ(wrap_angle(x), reference(x)) << x;
  }
  for (int i = -2000; i <= 2000; ++i) {
    const double x = i * 0.01234567;
    EXPECT_EQ(wrap_angle(x), reference(x)) << x;
  }
}

}  // namespace
}  // namespace auvsim

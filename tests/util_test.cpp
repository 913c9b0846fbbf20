// Text and angle helpers.
#include <gtest/gtest.h>

#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"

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

// auvsim's sine and cosine (core/sincos.hpp): accuracy against long double, the symmetries it
// keeps exactly, the special arguments, and every lane body equal to the scalar function bit for
// bit on hard arguments (one test per body; a body the processor cannot run is skipped).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "auvsim/core/sincos.hpp"
#include "auvsim/core/ulp.hpp"

namespace {

using auvsim::ulp_error;
using auvsim::trig::LaneBody;
using auvsim::trig::sincos_of;

/// Arguments that stress the reduction and the kernels: tiny ones, the neighbours of multiples
/// of π/2 and of odd multiples of π/4 (where the quadrant changes), and uniform draws up to the
/// reduction's limit (seeded).
std::vector<double> hard_arguments() {
  std::vector<double> x;
  for (int k = 0; k <= 1074; k += 3) {
    x.push_back(std::ldexp(1.0, -k));
    x.push_back(-std::ldexp(1.0, -k));
  }
  const long double half_pi = std::numbers::pi_v<long double> / 2;
  const auto neighbours = [&x](long double centre) {
    double v = static_cast<double>(centre);
    for (int i = 0; i < 4; ++i) v = std::nextafter(v, -1e300);
    for (int i = 0; i < 9; ++i) {
      x.push_back(v);
      x.push_back(-v);
      v = std::nextafter(v, 1e300);
    }
  };
  for (long k = 1; k <= 3000; ++k) {
    neighbours(k * half_pi);
    neighbours(k * half_pi - half_pi / 2);
  }
  for (long k = 3000; k < (1L << 21); k = k * 5 / 4 + 7) neighbours(k * half_pi);
  std::mt19937_64 random(20261224);
  for (double limit : {1.0, 10.0, 1e3, 1e5, 0x1p20}) {
    std::uniform_real_distribution<double> draw(-limit, limit);
    for (int i = 0; i < 20000; ++i) x.push_back(draw(random));
  }
  return x;
}

struct Accuracy {
  double sin_ulp = 0;
  double cos_ulp = 0;
};

Accuracy accuracy_over(const std::vector<double>& arguments) {
  Accuracy worst;
  for (double x : arguments) {
    if (!(std::abs(x) <= auvsim::trig::kSinCosReductionLimit_rad)) continue;
    const auvsim::SinCos s = sincos_of(x);
    worst.sin_ulp = std::max(worst.sin_ulp, ulp_error(s.sin, sinl(static_cast<long double>(x))));
    worst.cos_ulp = std::max(worst.cos_ulp, ulp_error(s.cos, cosl(static_cast<long double>(x))));
  }
  return worst;
}

TEST(TrigTest, WithinOneUlpOfLongDoubleOnHardArguments) {
  if (std::numeric_limits<long double>::digits < 64) GTEST_SKIP() << "no extended long double";
  const Accuracy a = accuracy_over(hard_arguments());
  EXPECT_LT(a.sin_ulp, 1.0);
  EXPECT_LT(a.cos_ulp, 1.0);
  RecordProperty("max_sin_ulp", std::to_string(a.sin_ulp));
  RecordProperty("max_cos_ulp", std::to_string(a.cos_ulp));
}

TEST(TrigTest, OddSineEvenCosineExactly) {
  for (double x : hard_arguments()) {
    const auvsim::SinCos plus = sincos_of(x), minus = sincos_of(-x);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(minus.sin), std::bit_cast<std::uint64_t>(-plus.sin))
        << x;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(minus.cos), std::bit_cast<std::uint64_t>(plus.cos)) << x;
  }
}

TEST(TrigTest, BoundedAndOnTheUnitCircle) {
  for (double x : hard_arguments()) {
    const auvsim::SinCos s = sincos_of(x);
    ASSERT_LE(std::abs(s.sin), 1.0) << x;
    ASSERT_LE(std::abs(s.cos), 1.0) << x;
    ASSERT_NEAR(s.sin * s.sin + s.cos * s.cos, 1.0, 4e-16) << x;
  }
}

TEST(TrigTest, SineAloneAndCosineAloneEqualTheirPairBitForBit) {
  std::vector<double> x = hard_arguments();
  x.insert(x.end(),
           {0.0, -0.0, 1e-310, -1e-310, 1e7, -1e300, std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::quiet_NaN()});
  for (double v : x) {
    const auvsim::SinCos pair = sincos_of(v);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(auvsim::trig::sin(v)),
              std::bit_cast<std::uint64_t>(pair.sin))
        << v;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(auvsim::trig::cos(v)),
              std::bit_cast<std::uint64_t>(pair.cos))
        << v;
  }
}

TEST(TrigTest, SpecialArguments) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(auvsim::trig::sin(0.0)), 0u);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(auvsim::trig::sin(-0.0)),
            std::bit_cast<std::uint64_t>(-0.0));
  EXPECT_EQ(auvsim::trig::cos(0.0), 1.0);
  EXPECT_EQ(auvsim::trig::cos(-0.0), 1.0);
  const double tiny = 1e-300;
  EXPECT_EQ(auvsim::trig::sin(tiny), tiny);
  EXPECT_EQ(auvsim::trig::cos(tiny), 1.0);
  EXPECT_TRUE(std::isnan(auvsim::trig::sin(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(auvsim::trig::cos(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(auvsim::trig::sin(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(auvsim::trig::cos(-std::numeric_limits<double>::infinity())));
  // Beyond the reduction's limit: the C library's values.
  EXPECT_EQ(auvsim::trig::sin(1e7), std::sin(1e7));
  EXPECT_EQ(auvsim::trig::cos(-1e300), std::cos(-1e300));
  // Exact quarter turns land on the nearest of the true values.
  EXPECT_EQ(auvsim::trig::sin(std::numbers::pi / 2), 1.0);
  EXPECT_EQ(auvsim::trig::cos(std::numbers::pi), -1.0);
  EXPECT_NEAR(auvsim::trig::sin(std::numbers::pi), 1.2246467991473532e-16, 1e-31);
}

class TrigLaneBodyTest : public ::testing::TestWithParam<LaneBody> {};

TEST_P(TrigLaneBodyTest, EveryLaneEqualsTheScalarFunctionBitForBit) {
  if (!auvsim::trig::lane_body_available(GetParam())) {
    GTEST_SKIP() << "this processor cannot run the body";
  }
  std::vector<double> x = hard_arguments();
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double v : {0.0, -0.0, 1e-310, -1e-310, inf, -inf, nan, -nan, 0x1p20, -0x1p20,
                   std::nextafter(0x1p20, inf), 1e7, -1e300, std::numeric_limits<double>::max()}) {
    x.push_back(v);
  }
  x.push_back(0.5);  // an odd count: the bodies' remainders too
  if (x.size() % 2 == 0) x.push_back(0.25);
  std::vector<double> sin_out(x.size()), cos_out(x.size());
  auvsim::trig::sin_cos_batch(GetParam(), x.data(), sin_out.data(), cos_out.data(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auvsim::SinCos s = sincos_of(x[i]);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(sin_out[i]), std::bit_cast<std::uint64_t>(s.sin))
        << "sin of " << x[i] << " (index " << i << ")";
    ASSERT_EQ(std::bit_cast<std::uint64_t>(cos_out[i]), std::bit_cast<std::uint64_t>(s.cos))
        << "cos of " << x[i] << " (index " << i << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(Bodies, TrigLaneBodyTest,
                         ::testing::Values(LaneBody::scalar, LaneBody::sse2, LaneBody::avx2,
                                           LaneBody::avx512),
                         [](const ::testing::TestParamInfo<LaneBody>& info) {
                           return std::string(auvsim::lane_body_name(info.param));
                         });

}  // namespace

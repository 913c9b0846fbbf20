// Current models: eq. (4), the start time, and the Gauss–Markov speed's statistics.
#include "auvsim/environment/current.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/environment/current_lanes.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

/// One config of each model, and a varying one whose ω t leaves the sine's reduction range.
std::vector<CurrentConfig> one_of_each_model() {
  std::vector<CurrentConfig> configs;
  CurrentConfig c;
  configs.push_back(c);  // none
  c.model = CurrentModel::constant;
  c.speed_mps = 0.5;
  c.heading_rad = deg_to_rad(-135);
  c.elevation_rad = deg_to_rad(10);
  configs.push_back(c);
  c.model = CurrentModel::varying_direction;
  c.heading_amplitude_rad = deg_to_rad(20);
  c.elevation_amplitude_rad = deg_to_rad(5);
  c.angular_frequency_radps = 0.05;
  configs.push_back(c);
  c.model = CurrentModel::random_speed;
  c.start_s = 30;
  c.speed_std_mps = 0.2;
  c.correlation_time_s = 20;
  c.sample_period_s = 0.5;
  configs.push_back(c);
  CurrentConfig changing;
  changing.model = CurrentModel::changing;
  changing.speed_mps = 0.3;
  changing.final_speed_mps = 0.6;
  changing.speed_change_s = 50;
  changing.speed_time_constant_s = 20;
  changing.heading_rad = 1;
  changing.final_heading_rad = -2;
  changing.heading_change_s = 80;
  configs.push_back(changing);
  c.model = CurrentModel::varying_direction;
  c.start_s = 0;
  c.angular_frequency_radps = 5e4;  // ω t beyond 2^20 rad after 21 s
  configs.push_back(c);
  c.speed_mps = 0;  // a varying direction of no speed
  configs.push_back(c);
  return configs;
}

TEST(CurrentTest, LanesEqualEachRunsVelocityBitForBit) {
  std::vector<CurrentField> fields;
  for (const CurrentConfig& c : one_of_each_model()) fields.emplace_back(c, 7, 400);
  ASSERT_LE(fields.size(), kCurrentLanes);
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  for (double t = 0; t <= 400; t += 0.37) {
    CurrentLanes lanes;
    for (std::size_t l = 0; l < kCurrentLanes; ++l) {
      if (l < fields.size()) {
        set_current_lane(lanes, l, fields[l].parts(t + 0.001 * static_cast<double>(l)));
      } else {
        clear_current_lane(lanes, l);
      }
    }
    for (LaneBody body : test::available_lane_bodies()) {
      SCOPED_TRACE(std::string(lane_body_name(body)));
      CurrentLanes evaluated = lanes;
      evaluate_current_lanes(evaluated, body);
      for (std::size_t l = 0; l < kCurrentLanes; ++l) {
        const Vector3 v = l < fields.size()
                              ? fields[l].velocity_I(t + 0.001 * static_cast<double>(l))
                              : Vector3{};
        ASSERT_EQ(bits(evaluated.x_mps[l]), bits(v.x)) << "lane " << l << " at " << t << " s";
        ASSERT_EQ(bits(evaluated.y_mps[l]), bits(v.y)) << "lane " << l << " at " << t << " s";
        ASSERT_EQ(bits(evaluated.z_mps[l]), bits(v.z)) << "lane " << l << " at " << t << " s";
      }
    }
  }
}

TEST(CurrentTest, ConstantCurrentFollowsEquationFour) {
  CurrentConfig c;
  c.model = CurrentModel::constant;
  c.speed_mps = 0.3;
  c.heading_rad = deg_to_rad(45);
  c.elevation_rad = deg_to_rad(45);
  c.start_s = 30;
  const CurrentField field(c, 1, 200);
  const Vector3 before = field.velocity_I(29.99);
  EXPECT_EQ(before.x, 0.0);
  EXPECT_EQ(before.z, 0.0);
  const Vector3 v = field.velocity_I(100);
  EXPECT_NEAR(v.x, 0.15, 1e-12);  // 0.3 cos45 cos45
  EXPECT_NEAR(v.y, 0.15, 1e-12);
  EXPECT_NEAR(v.z, 0.3 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z), 0.3, 1e-12);
}

TEST(CurrentTest, ChangingCurrentApproachesItsNewSpeedAndDirectionFirstOrder) {
  CurrentConfig c;
  c.model = CurrentModel::changing;
  c.speed_mps = 0.5;
  c.heading_rad = deg_to_rad(150);
  c.elevation_rad = deg_to_rad(10);
  c.final_speed_mps = 0.65;
  c.speed_change_s = 800;
  c.speed_time_constant_s = 20;
  c.final_heading_rad = deg_to_rad(160);
  c.heading_change_s = 500;
  c.heading_time_constant_s = 10;
  const CurrentField field(c, 1, 2000);
  EXPECT_EQ(field.speed_mps(799.9), 0.5);
  EXPECT_EQ(field.heading_rad(499.9), deg_to_rad(150));
  // One time constant after each change: 1/e of the step is left.
  EXPECT_NEAR(field.speed_mps(820), 0.65 - 0.15 * std::exp(-1.0), 1e-15);
  EXPECT_NEAR(field.heading_rad(510), deg_to_rad(160) - deg_to_rad(10) * std::exp(-1.0), 1e-15);
  EXPECT_NEAR(field.speed_mps(2000), 0.65, 1e-12);
  // The velocity is eq. (4) of the speed and direction at that time, the elevation kept.
  const Vector3 v = field.velocity_I(900);
  const double u = field.speed_mps(900), psi = field.heading_rad(900);
  EXPECT_NEAR(v.x, u * std::cos(deg_to_rad(10)) * std::cos(psi), 1e-15);
  EXPECT_NEAR(v.y, u * std::cos(deg_to_rad(10)) * std::sin(psi), 1e-15);
  EXPECT_NEAR(v.z, u * std::sin(deg_to_rad(10)), 1e-15);
  // τ = 0: a step at the change.
  c.speed_time_constant_s = 0;
  EXPECT_EQ(CurrentField(c, 1, 2000).speed_mps(800), 0.65);
  c.heading_change_s = -1;
  ASSERT_TRUE(c.validate());
  EXPECT_EQ(c.validate()->key, "heading_change_s");
  c.heading_change_s = 500;
  c.final_speed_mps = 6;
  EXPECT_EQ(c.validate()->key, "final_speed_mps");
}

TEST(CurrentTest, VaryingDirectionOscillatesAroundTheMean) {
  CurrentConfig c;
  c.model = CurrentModel::varying_direction;
  c.speed_mps = 0.3;
  c.heading_rad = c.elevation_rad = deg_to_rad(45);
  c.heading_amplitude_rad = c.elevation_amplitude_rad = deg_to_rad(10);
  c.angular_frequency_radps = 0.2;
  const CurrentField field(c, 1, 200);
  const double quarter_period = kPi / 2 / 0.2;
  EXPECT_NEAR(rad_to_deg(field.heading_rad(quarter_period)), 55.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(field.elevation_rad(3 * quarter_period)), 35.0, 1e-9);
  EXPECT_DOUBLE_EQ(field.speed_mps(50), 0.3);
}

CurrentConfig random_config(double sample_period) {
  CurrentConfig c;
  c.model = CurrentModel::random_speed;
  c.speed_mps = 1.0;  // far from 0 so the clamp never acts and the statistics are Gaussian
  c.speed_std_mps = 0.1;
  c.correlation_time_s = 2.0;
  c.sample_period_s = sample_period;
  return c;
}

// The exact discretisation makes the process's statistics independent of the sample grid:
// the same stationary mean and spread, and autocorrelation e^{−τ/T_c}, at two grids.
TEST(CurrentTest, GaussMarkovStatisticsDoNotDependOnTheSampleGrid) {
  for (double dt : {0.01, 0.2}) {
    const double duration = 20000;
    const CurrentField field(random_config(dt), 7, duration);
    double sum = 0, sum2 = 0, lagged = 0;
    int n = 0;
    const double lag = 2.0;
    for (double t = 0; t + lag < duration; t += 0.5) {
      const double a = field.speed_mps(t) - 1.0, b = field.speed_mps(t + lag) - 1.0;
      sum += a;
      sum2 += a * a;
      lagged += a * b;
      ++n;
    }
    const double mean = sum / n, variance = sum2 / n - mean * mean;
    // Sampling errors: ~ σ √(2 T_c / duration) ≈ 0.0014 for the mean; tolerances are ~4σ.
    EXPECT_NEAR(mean, 0.0, 0.006) << "dt " << dt;
    EXPECT_NEAR(std::sqrt(variance), 0.1, 0.006) << "dt " << dt;
    EXPECT_NEAR(lagged / n / variance, std::exp(-1.0), 0.05) << "dt " << dt;
  }
}

TEST(CurrentTest, RandomSpeedIsSeededAndReproducible) {
  const CurrentField a(random_config(0.05), 42, 100), b(random_config(0.05), 42, 100),
      c(random_config(0.05), 43, 100);
  EXPECT_EQ(a.speed_mps(37.3), b.speed_mps(37.3));
  EXPECT_NE(a.speed_mps(37.3), c.speed_mps(37.3));
}

TEST(CurrentTest, RandomSpeedNeverNegative) {
  CurrentConfig c = random_config(0.05);
  c.speed_mps = 0.05;
  c.speed_std_mps = 0.2;
  const CurrentField field(c, 3, 500);
  for (double t = 0; t < 500; t += 0.01) ASSERT_GE(field.speed_mps(t), 0.0);
}

}  // namespace
}  // namespace auvsim

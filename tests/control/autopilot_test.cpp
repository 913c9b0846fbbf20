// The Autopilot: the same object on a vehicle and in the simulator.
#include "auvsim/control/autopilot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../test_support.hpp"
#include "auvsim/actuators/fins.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"

namespace auvsim {
namespace {

AutopilotConfig heading_only(ControllerType type) {
  AutopilotConfig config;
  config.heading.type = type;
  config.depth.type = ControllerType::none;
  config.guidance.heading =
      ReferenceSchedule(ReferenceSchedule::Kind::steps, {0.0}, {deg_to_rad(20)});
  config.propeller_rpm = 1200;
  return config;
}

TEST(AutopilotTest, FinCommandIsTheInverseFinRelationAtTheMeasuredSpeed) {
  const Vehicle vehicle = test::sprite200();
  Autopilot autopilot(heading_only(ControllerType::bismc), vehicle);
  Measurement m;
  m.u_mps = 2.0;
  m.v_mps = 0.3;  // the speed is |ν|, not u
  m.psi_rad = deg_to_rad(19.0);
  const AutopilotOutput out = autopilot.update(m);
  const double speed = std::hypot(2.0, 0.3);
  const double expected =
      saturate_fin_command(vehicle.servo, vehicle.servo.rudder_limit_rad(),
                           fin_angle_for_moment(vehicle.rudder, vehicle.body.water_density_kg_m3,
                                                speed, out.yaw_moment_Nm) /
                               vehicle.servo.gain);
  EXPECT_DOUBLE_EQ(out.command.rudder_rad, expected);
  EXPECT_GT(out.command.rudder_rad, 0);  // turn towards the reference (starboard)
  EXPECT_EQ(out.command.propeller_rpm, 1200);
  EXPECT_TRUE(std::isnan(out.pitch_moment_Nm));
  EXPECT_DOUBLE_EQ(out.heading_reference.value, deg_to_rad(20));
}

TEST(AutopilotTest, CommandsSaturateAndFixedFinsHold) {
  const Vehicle vehicle = test::sprite200();
  Autopilot bismc(heading_only(ControllerType::bismc), vehicle);
  Measurement far_off;
  far_off.u_mps = 2.0;
  far_off.psi_rad = deg_to_rad(-150);
  const double limit = vehicle.servo.max_angle_rad / vehicle.servo.gain;
  EXPECT_DOUBLE_EQ(std::abs(bismc.update(far_off).command.rudder_rad), limit);

  AutopilotConfig fixed = heading_only(ControllerType::fixed);
  fixed.heading.fixed_fin_rad = deg_to_rad(10);
  Autopilot held(fixed, vehicle);
  EXPECT_DOUBLE_EQ(held.update(far_off).command.rudder_rad, deg_to_rad(10));
  EXPECT_EQ(held.heading_controller(), nullptr);
}

/// A user's own heading law: a constant moment, counting its resets and updates.
class ConstantMomentHeading final : public HeadingController {
 public:
  explicit ConstantMomentHeading(double moment_Nm) : moment_Nm_(moment_Nm) {}
  void reset() override { ++resets; }
  double update(const Measurement&, const ReferenceSample&, double) override {
    ++updates;
    return moment_Nm_;
  }
  std::string_view name() const override { return "constant"; }
  int resets = 0, updates = 0;

 private:
  double moment_Nm_;
};

TEST(AutopilotTest, AUsersControllerReplacesTheConfiguredOneThroughTheSameAllocation) {
  const Vehicle vehicle = test::sprite200();
  Autopilot autopilot(heading_only(ControllerType::none), vehicle);
  auto own = std::make_unique<ConstantMomentHeading>(2.0);
  ConstantMomentHeading* law = own.get();
  autopilot.set_heading_controller(std::move(own));
  EXPECT_EQ(law->resets, 1);
  Measurement m;
  m.u_mps = 2.0;
  const AutopilotOutput out = autopilot.update(m);
  EXPECT_EQ(law->updates, 1);
  EXPECT_EQ(out.yaw_moment_Nm, 2.0);
  const double expected = saturate_fin_command(
      vehicle.servo, vehicle.servo.rudder_limit_rad(),
      fin_angle_for_moment(vehicle.rudder, vehicle.body.water_density_kg_m3, 2.0, 2.0) /
          vehicle.servo.gain);
  EXPECT_DOUBLE_EQ(out.command.rudder_rad, expected);
  autopilot.reset();
  EXPECT_EQ(law->resets, 2);
  autopilot.set_heading_controller(nullptr);  // back to no law: the rudder held at zero
  EXPECT_EQ(autopilot.update(m).command.rudder_rad, 0.0);
}

TEST(AutopilotTest, ResetReturnsToTheFirstUpdate) {
  const Vehicle vehicle = test::sprite200();
  AutopilotConfig config = heading_only(ControllerType::bismc);
  config.guidance.heading_prefilter.time_constant_s = 2.0;
  Autopilot autopilot(config, vehicle);
  Measurement m;
  m.u_mps = 2.0;
  const double first = autopilot.update(m).command.rudder_rad;
  for (int k = 1; k < 50; ++k) {
    m.time_s = k * 0.01;
    autopilot.update(m);
  }
  autopilot.reset();
  m.time_s = 0;
  EXPECT_EQ(autopilot.update(m).command.rudder_rad, first);
}

TEST(AutopilotTest, InvalidGainsAreRefusedAtConstruction) {
  AutopilotConfig config = heading_only(ControllerType::bc);
  config.heading.gains.of<control::BcHeadingGains>().k1 = -1;
  EXPECT_THROW(Autopilot(config, test::sprite200()), InvalidParameterError);
}

}  // namespace
}  // namespace auvsim

// Physics of the plant by invariants and limits: steady states, symmetry, frame changes.
#include <gtest/gtest.h>

#include <cmath>

#include "auvsim/actuators/fins.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/environment/current.hpp"
#include "auvsim/model/sprite200.hpp"
#include "auvsim/sim/simulate.hpp"
#include "auvsim/sim/simulator.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

TEST(PlantTest, RotationRoundTripsBetweenFrames) {
  for (double theta : {-0.7, -0.1, 0.0, 0.3, 1.2}) {
    for (double psi : {-3.0, -1.0, 0.0, 0.5, 2.5}) {
      const Vector3 v{0.3, -1.2, 2.0};
      const Vector3 back = body_to_inertial(theta, psi, inertial_to_body(theta, psi, v));
      EXPECT_NEAR(back.x, v.x, 1e-12);
      EXPECT_NEAR(back.y, v.y, 1e-12);
      EXPECT_NEAR(back.z, v.z, 1e-12);
    }
  }
}

// Eq. (5) subtracts the current in {B}; eq. (6) adds it in {I}. Together, the kinematics of the
// relative velocity plus the current equal the rotated absolute velocity.
TEST(PlantTest, RelativeVelocityRoundTripsWithKinematics) {
  const Vehicle vehicle = test::sprite200();
  PlantState s{};
  s[kTheta] = 0.2;
  s[kPsi] = -0.8;
  s[kUr] = 2.1;
  s[kVr] = -0.3;
  s[kWr] = 0.15;
  const Vector3 current{0.2, -0.1, 0.05};
  const PlantState d = plant_derivative(vehicle, s, PlantInput{}, current);
  const Vector3 absolute_B = absolute_body_velocity(s, current);
  const Vector3 absolute_I = body_to_inertial(s[kTheta], s[kPsi], absolute_B);
  EXPECT_NEAR(d[kX], absolute_I.x, 1e-12);
  EXPECT_NEAR(d[kY], absolute_I.y, 1e-12);
  EXPECT_NEAR(d[kZ], absolute_I.z, 1e-12);
}

TEST(PlantTest, ThrustBalancesDragAt2p5MetresPerSecondAt1200Rpm) {
  const Vehicle vehicle = test::sprite200();
  // The calibration the vehicle file documents: c_T n² = −X_uu u².
  EXPECT_NEAR(rpm_for_steady_speed(vehicle, 2.5), 1200.0, 0.5);
}

TEST(PlantTest, StraightRunSettlesAt2p5MetresPerSecond) {
  Scenario s = test::open_loop_scenario(60.0);
  const SimulationResult r = simulate(s);
  // The surge time constant is (m − X_u̇)/(2|X_uu| u) ≈ 1.6 s: after 60 s it has settled.
  EXPECT_NEAR(r.trace.back().vehicle.u_r_mps, 2.5, 0.002);
}

TEST(PlantTest, ZeroFinsAndNoCurrentGiveAStraightLevelPath) {
  const SimulationResult r = simulate(test::open_loop_scenario(100.0));
  for (const LogRecord& sample : r.trace) {
    EXPECT_EQ(sample.vehicle.y_m, 0.0);
    EXPECT_EQ(sample.vehicle.psi_rad, 0.0);
    // The physical restoring moment and no net buoyancy keep the vehicle level to rounding.
    EXPECT_NEAR(sample.vehicle.z_m, 0.0, 1e-9);
    EXPECT_NEAR(sample.vehicle.theta_rad, 0.0, 1e-12);
  }
  EXPECT_GT(r.trace.back().vehicle.x_m, 200.0);
}

TEST(PlantTest, ZeroThrustVehicleDriftsWithTheCurrent) {
  Scenario s = test::open_loop_scenario(400.0, 0, 0, 0.0);
  s.current.model = CurrentModel::constant;
  s.current.speed_mps = 0.3;
  s.current.heading_rad = deg_to_rad(45);
  s.current.elevation_rad = deg_to_rad(20);
  const SimulationResult r = simulate(s);
  // After the transient the water-relative velocity has decayed, so the vehicle moves with the
  // water: over-ground velocity = current velocity. Quadratic drag decays slowly (1/t), hence
  // the loose tolerance.
  const LogRecord& a = r.trace[r.trace.size() - 1001];
  const LogRecord& b = r.trace.back();
  const double dt = b.time_s - a.time_s;
  const Vector3 c = CurrentField(s.current, 1, 400).velocity_I(399);
  EXPECT_NEAR((b.vehicle.x_m - a.vehicle.x_m) / dt, c.x, 0.01);
  EXPECT_NEAR((b.vehicle.y_m - a.vehicle.y_m) / dt, c.y, 0.01);
  EXPECT_NEAR((b.vehicle.z_m - a.vehicle.z_m) / dt, c.z, 0.01);
  EXPECT_LT(std::hypot(b.vehicle.u_r_mps, b.vehicle.v_r_mps, b.vehicle.w_r_mps), 0.01);
}

// A vehicle at rest in the water moves with it: with velocity synthesis its over-ground
// position is ∫ v_c dt, so x(t) = U · max(0, t − t_on) exactly (RK4 integrates a piecewise
// constant current without error once the switch-on is a step boundary). The switch-on is put
// on a tick, inside a step and inside a substep.
TEST(PlantTest, CurrentStartsExactlyAtItsStartTime) {
  for (auto [start_s, plant_step_s] : {std::pair{1.0, 0.01}, std::pair{1.005, 0.01},
                                       std::pair{1.0025, 0.005}, std::pair{1.005, 0.005}}) {
    SCOPED_TRACE(::testing::Message() << "start " << start_s << " s, step " << plant_step_s);
    Scenario s = test::open_loop_scenario(2.0, 0, 0, 0.0);
    s.timing.plant_step_s = plant_step_s;
    s.current.model = CurrentModel::constant;
    s.current.start_s = start_s;
    s.current.speed_mps = 0.3;
    const SimulationResult r = simulate(s);
    for (const LogRecord& record : r.trace) {
      const double expected = 0.3 * std::max(0.0, record.time_s - start_s);
      if (record.time_s <= start_s) {
        ASSERT_EQ(record.vehicle.x_m, 0.0) << "at " << record.time_s << " s";
      } else {
        ASSERT_NEAR(record.vehicle.x_m, expected, 1e-12) << "at " << record.time_s << " s";
      }
      ASSERT_EQ(record.vehicle.y_m, 0.0);
      ASSERT_EQ(record.vehicle.z_m, 0.0);
    }
  }
}

TEST(PlantTest, MirroredRudderGivesMirroredPath) {
  const SimulationResult left = simulate(test::open_loop_scenario(60.0, -15.0));
  const SimulationResult right = simulate(test::open_loop_scenario(60.0, 15.0));
  ASSERT_EQ(left.trace.size(), right.trace.size());
  for (std::size_t k = 0; k < left.trace.size(); k += 100) {
    const VehicleLog& l = left.trace[k].vehicle;
    const VehicleLog& r = right.trace[k].vehicle;
    EXPECT_NEAR(l.x_m, r.x_m, 1e-9);
    EXPECT_NEAR(l.y_m, -r.y_m, 1e-9);
    EXPECT_NEAR(l.psi_rad, -r.psi_rad, 1e-12);
    EXPECT_NEAR(l.z_m, r.z_m, 1e-9);
  }
}

TEST(PlantTest, PhysicalRestoringMomentRightsThePitch) {
  Vehicle v = test::sprite200();
  EXPECT_LT(pitch_restoring_moment(v, 0.2), 0.0);
  EXPECT_GT(pitch_restoring_moment(v, -0.2), 0.0);
  v.model.pitch_restoring_sign = PitchRestoringSign::paper_literal;
  EXPECT_GT(pitch_restoring_moment(v, 0.2), 0.0);
}

TEST(PlantTest, NetBuoyancyOptionMakesTheVehicleRiseWhenStill) {
  Scenario s = test::open_loop_scenario(30.0, 0, 0, 0.0);
  s.vehicle.model.include_net_buoyancy = true;  // B > W by 1.9 N
  const SimulationResult r = simulate(s);
  EXPECT_LT(r.trace.back().vehicle.z_m, -0.1);  // NED: negative z is up
  s.vehicle.model.include_net_buoyancy = false;
  EXPECT_EQ(simulate(s).trace.back().vehicle.z_m, 0.0);
}

TEST(ActuatorTest, FinInverseRoundTrips) {
  const Vehicle v = test::sprite200();
  for (double speed : {0.8, 2.5, 4.0}) {
    const double tau = fin_moment(v.rudder, 1000, speed, 0.2);
    EXPECT_NEAR(fin_angle_for_moment(v.rudder, 1000, speed, tau), 0.2, 1e-12);
  }
  // Below the floor the inverse uses the floor speed, so it stays finite at rest.
  EXPECT_TRUE(std::isfinite(fin_angle_for_moment(v.rudder, 1000, 0.0, 1.0)));
}

TEST(ActuatorTest, ServoIsFirstOrderAndSaturates) {
  ServoParams servo;
  servo.gain = 1;
  servo.time_constant_s = 0.1;
  servo.max_angle_rad = 0.5;
  const double limit = servo.rudder_limit_rad();
  EXPECT_EQ(limit, 0.5);  // no limit of its own: the shared one
  EXPECT_DOUBLE_EQ(servo_rate(servo, limit, 0.2, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(servo_rate(servo, limit, 1.0, 0.5), 0.0);  // at the limit, pushing out
  EXPECT_LT(servo_rate(servo, limit, -1.0, 0.5), 0.0);        // at the limit, coming back
  EXPECT_DOUBLE_EQ(saturate_fin_command(servo, limit, 2.0), 0.5);
  // Closed-loop step: after one time constant 63.2 % of the step is reached.
  Scenario s = test::open_loop_scenario(1.0, 10.0);
  const SimulationResult r = simulate(s);
  const double at_tau = r.trace[10].vehicle.rudder_rad;  // t = 0.1 s
  EXPECT_NEAR(at_tau / deg_to_rad(10.0), 1.0 - std::exp(-1.0), 1e-3);
}

TEST(ActuatorTest, AServoRateLimitBoundsTheFinRateAndIsOffByDefault) {
  ServoParams servo;
  servo.max_angle_rad = deg_to_rad(30.0);
  const double limit = servo.rudder_limit_rad();
  // Off (0): the first-order rate, every bit (a clamp by ±∞).
  EXPECT_EQ(servo_rate(servo, limit, 0.2, 0.0), (servo.gain * 0.2 - 0.0) / servo.time_constant_s);
  servo.rate_limit_rad_per_s = deg_to_rad(40.0);
  EXPECT_DOUBLE_EQ(servo_rate(servo, limit, 0.2, 0.0), deg_to_rad(40.0));
  EXPECT_DOUBLE_EQ(servo_rate(servo, limit, -0.2, 0.0), -deg_to_rad(40.0));
  EXPECT_DOUBLE_EQ(servo_rate(servo, limit, 0.001, 0.0), 0.01);  // slow enough: unchanged
  // In a run: a 20° rudder step moves at most 40°/s per tick, so it takes 0.5 s, where the
  // first-order servo is within 1 % of it after 0.46 s (4.6 T) and moves 200°/s at first.
  for (double rate_degps : {0.0, 40.0}) {
    Scenario s = test::open_loop_scenario(1.0, 20.0);
    s.vehicle.servo.rate_limit_rad_per_s = deg_to_rad(rate_degps);
    const SimulationResult r = simulate(s);
    double fastest = 0;
    for (std::size_t k = 1; k < r.trace.size(); ++k) {
      const double step = r.trace[k].vehicle.rudder_rad - r.trace[k - 1].vehicle.rudder_rad;
      fastest = std::max(fastest, std::abs(step) / s.timing.control_period_s);
    }
    if (rate_degps > 0) {
      EXPECT_LE(rad_to_deg(fastest), 40.0 * (1 + 1e-9));
      EXPECT_NEAR(rad_to_deg(r.trace[25].vehicle.rudder_rad), 10.0, 1e-9);  // 40°/s × 0.25 s
    } else {
      EXPECT_GT(rad_to_deg(fastest), 150.0);
    }
  }
}

TEST(ActuatorTest, EachFinMayHaveItsOwnAngleLimit) {
  Scenario s = test::open_loop_scenario(2.0, 25.0, 25.0);
  s.vehicle.servo.max_angle_rad = deg_to_rad(30.0);
  s.vehicle.servo.rudder_max_angle_rad = deg_to_rad(15.0);
  // A fixed command beyond the rudder's own limit is refused, naming that limit.
  const auto refused = s.validate();
  ASSERT_TRUE(refused.has_value());
  EXPECT_EQ(refused->key, "heading.fixed_fin_deg");
  EXPECT_NE(refused->message.find("servo.rudder_max_angle_deg"), std::string::npos);
  s.heading.fixed_fin_rad = deg_to_rad(15.0);
  ASSERT_FALSE(s.validate().has_value());
  s.heading.type = ControllerType::bismc;  // the autopilot saturates its command at 15°
  const SimulationResult r = simulate(s);
  double rudder = 0, elevator = 0;
  for (const LogRecord& x : r.trace) {
    rudder = std::max(rudder, std::abs(x.vehicle.rudder_rad));
    elevator = std::max(elevator, std::abs(x.vehicle.elevator_rad));
    EXPECT_LE(std::abs(x.rudder_command_rad), deg_to_rad(15.0) * (1 + 1e-12));
  }
  EXPECT_LE(rudder, deg_to_rad(15.0) * (1 + 1e-12));
  EXPECT_NEAR(rad_to_deg(elevator), 25.0, 1e-6);  // the elevator keeps the shared 30°
}

TEST(ActuatorTest, ThrustIsQuadraticAndClamped) {
  ThrusterParams t;
  t.thrust_coefficient_N_per_rpm2 = 1e-6;
  t.max_rpm = 2000;
  EXPECT_DOUBLE_EQ(thrust_N(t, 1000), 1.0);
  EXPECT_DOUBLE_EQ(thrust_N(t, -1000), -1.0);
  EXPECT_DOUBLE_EQ(thrust_N(t, 5000), 4.0);
}

}  // namespace
}  // namespace auvsim

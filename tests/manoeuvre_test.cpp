// The standard manoeuvres on the 6-DOF REMUS-100 (sim/manoeuvre.hpp): exact mirror symmetry of
// turns and zig-zags, exactly located switch instants, step convergence of every figure, the
// depth change and spiral, and settings refused with what is valid.
#include "auvsim/sim/manoeuvre.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "auvsim/analysis/manoeuvre_figures.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/io/six_dof_vehicle_file.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

using test::source_path;

const SixDofRigidBody& remus() {
  static const SixDofRigidBody body(
      load_six_dof_vehicle(source_path("data/vehicles/remus100.toml")));
  return body;
}

ManoeuvreSettings reference_with_step(double step_s) {
  ManoeuvreSettings s = ManoeuvreSettings::reference();
  s.step_s = step_s;
  return s;
}

/// Expects |a − b| ≤ 0.1 % of |b| (figures of a step and of its half).
void expect_converged(double a, double b, const char* what) {
  EXPECT_LE(std::abs(a - b), 1e-3 * std::abs(b)) << what << ": " << a << " vs " << b;
}

TEST(ManoeuvreTest, WithTheRudderAtZeroThePitchHoldKeepsItStraightAndLevel) {
  for (const ManoeuvreSettings& settings :
       {ManoeuvreSettings::reference(), ManoeuvreSettings::realistic()}) {
    const ManoeuvreRun run = run_turning_circle(remus(), 0, 300, settings);
    const ManoeuvreSample& end = run.trace.back();
    EXPECT_NEAR(end.x_m, 450.0, 1e-6);
    EXPECT_NEAR(end.u_mps, 1.5, 1e-9);
    EXPECT_NEAR(end.z_m, 10.0, 1e-9);
    EXPECT_NEAR(end.theta_rad, 0.0, 1e-12);
    EXPECT_EQ(end.y_m, 0.0);
    EXPECT_EQ(end.psi_rad, 0.0);
  }
}

TEST(ManoeuvreTest, PortAndStarboardTurnsAreExactMirrorImages) {
  const ManoeuvreSettings settings = ManoeuvreSettings::reference();
  const ManoeuvreRun port = run_turning_circle(remus(), deg_to_rad(20), 120, settings);
  const ManoeuvreRun starboard = run_turning_circle(remus(), deg_to_rad(-20), 120, settings);
  ASSERT_EQ(port.trace.size(), starboard.trace.size());
  for (std::size_t k = 0; k < port.trace.size(); k += 97) {
    const ManoeuvreSample& a = port.trace[k];
    const ManoeuvreSample& b = starboard.trace[k];
    EXPECT_EQ(a.x_m, b.x_m);
    EXPECT_EQ(a.y_m, -b.y_m);
    EXPECT_EQ(a.z_m, b.z_m);
    EXPECT_EQ(a.phi_rad, -b.phi_rad);
    EXPECT_EQ(a.theta_rad, b.theta_rad);
    EXPECT_EQ(a.psi_rad, -b.psi_rad);
    EXPECT_EQ(a.v_mps, -b.v_mps);
    EXPECT_EQ(a.r_radps, -b.r_radps);
    EXPECT_EQ(a.u_mps, b.u_mps);
  }
  const TurningCircleFigures fp = turning_circle_figures(port.trace, 60, 120);
  const TurningCircleFigures fs = turning_circle_figures(starboard.trace, 60, 120);
  EXPECT_EQ(fp.tactical_diameter_m, fs.tactical_diameter_m);
  EXPECT_EQ(fp.transfer_m, fs.transfer_m);
  EXPECT_EQ(fp.advance_m, fs.advance_m);
  EXPECT_EQ(fp.t90_s, fs.t90_s);
  EXPECT_EQ(fp.turning_radius_m, fs.turning_radius_m);
  EXPECT_GT(fp.transfer_m, 0) << "positive toward the turn";
  EXPECT_LT(fp.steady_yaw_rate_radps, 0) << "a positive rudder turns to port";
}

TEST(ManoeuvreTest, TurningFiguresConvergeOnHalvingTheStep) {
  const auto figures = [](double h) {
    const ManoeuvreRun run =
        run_turning_circle(remus(), deg_to_rad(-20), 300, reference_with_step(h));
    return turning_circle_figures(run.trace, 240, 300);
  };
  const TurningCircleFigures a = figures(0.01), b = figures(0.005);
  expect_converged(a.turning_radius_m, b.turning_radius_m, "turning radius");
  expect_converged(a.circle.radius_m, b.circle.radius_m, "fitted radius");
  expect_converged(a.t90_s, b.t90_s, "t90");
  expect_converged(a.t180_s, b.t180_s, "t180");
  expect_converged(a.advance_m, b.advance_m, "advance");
  expect_converged(a.transfer_m, b.transfer_m, "transfer");
  expect_converged(a.tactical_diameter_m, b.tactical_diameter_m, "tactical diameter");
  expect_converged(a.steady_heading_rate_radps, b.steady_heading_rate_radps, "heading rate");
  expect_converged(a.steady_bank_angle_rad, b.steady_bank_angle_rad, "bank angle");
  // The steady circle is a circle: the fit agrees with speed / rate.
  EXPECT_NEAR(a.circle.radius_m, a.turning_radius_m, 0.01 * a.turning_radius_m);
  EXPECT_LT(a.circle.rms_residual_m, 0.01 * a.circle.radius_m);
}

TEST(ManoeuvreTest, ZigZagSwitchesExactlyAtTheSwitchAngle) {
  const double angle = deg_to_rad(20);
  const ManoeuvreRun run = run_zigzag(remus(), deg_to_rad(20), angle, ZigZagPlane::horizontal, 150,
                                      ManoeuvreSettings::reference());
  ASSERT_GE(run.switch_times_s.size(), 5U);
  std::size_t found = 0;
  for (const ManoeuvreSample& s : run.trace) {
    for (std::size_t k = 0; k < run.switch_times_s.size(); ++k) {
      if (s.t_s != run.switch_times_s[k]) continue;
      ++found;
      const double expected = k % 2 == 0 ? angle : -angle;  // +20° first (starboard)
      EXPECT_NEAR(s.psi_rad, expected, 1e-9) << "switch " << k;
      EXPECT_EQ(s.rudder_rad, k % 2 == 0 ? angle : -angle) << "reversed at the switch";
    }
  }
  EXPECT_EQ(found, run.switch_times_s.size()) << "each switch instant is a sample";
  const ZigZagFigures z =
      zigzag_figures(run.trace, run.switch_times_s, angle, ZigZagPlane::horizontal);
  EXPECT_GT(z.first_overshoot_rad, 0);
  EXPECT_GT(z.period_s, 0);
  EXPECT_NEAR(z.initial_turning_time_s, run.switch_times_s[0], 1e-12);
}

TEST(ManoeuvreTest, ZigZagMirrorImageIsExact) {
  const double angle = deg_to_rad(10);
  const ManoeuvreRun a = run_zigzag(remus(), deg_to_rad(10), angle, ZigZagPlane::horizontal, 60,
                                    ManoeuvreSettings::reference());
  const ManoeuvreRun b = run_zigzag(remus(), deg_to_rad(-10), angle, ZigZagPlane::horizontal, 60,
                                    ManoeuvreSettings::reference());
  ASSERT_EQ(a.switch_times_s, b.switch_times_s);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t k = 0; k < a.trace.size(); ++k) {
    EXPECT_EQ(a.trace[k].psi_rad, -b.trace[k].psi_rad);
    EXPECT_EQ(a.trace[k].y_m, -b.trace[k].y_m);
  }
}

TEST(ManoeuvreTest, ZigZagStartsToStarboardWhateverTheVehiclesRudderSign) {
  // The same vehicle with the rudder's sign the other way round (δr > 0 to starboard): the
  // same manoeuvre, bit for bit, with the fin angle of the opposite sign.
  SixDofVehicle mirrored = remus().vehicle();
  mirrored.fins.N_uudr = -mirrored.fins.N_uudr;
  mirrored.fins.Y_uudr = -mirrored.fins.Y_uudr;
  const SixDofRigidBody other(mirrored);
  const double angle = deg_to_rad(10);
  const ManoeuvreRun a = run_zigzag(remus(), angle, angle, ZigZagPlane::horizontal, 60,
                                    ManoeuvreSettings::reference());
  const ManoeuvreRun b =
      run_zigzag(other, angle, angle, ZigZagPlane::horizontal, 60, ManoeuvreSettings::reference());
  ASSERT_EQ(a.switch_times_s, b.switch_times_s);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t k = 0; k < a.trace.size(); ++k) {
    EXPECT_EQ(a.trace[k].psi_rad, b.trace[k].psi_rad);
    EXPECT_EQ(a.trace[k].rudder_rad, -b.trace[k].rudder_rad);
  }
  EXPECT_GT(a.trace[50].psi_rad, 0);  // to starboard first
}

TEST(ManoeuvreTest, ZigZagFiguresConvergeOnHalvingTheStep) {
  for (const auto& [plane_case, fin_case_deg] :
       {std::pair{ZigZagPlane::horizontal, 20.0}, std::pair{ZigZagPlane::horizontal, 10.0},
        std::pair{ZigZagPlane::vertical, 10.0}}) {
    // Copies: a lambda may not capture a structured binding before Clang 16 (the sanitizer
    // build's compiler is Clang 14).
    const ZigZagPlane plane = plane_case;
    const double fin_deg = fin_case_deg;
    const auto figures = [&](double h) {
      const double angle = deg_to_rad(fin_deg);
      const double duration = plane == ZigZagPlane::horizontal ? 150 : 60;
      const ManoeuvreRun run =
          run_zigzag(remus(), angle, angle, plane, duration, reference_with_step(h));
      return zigzag_figures(run.trace, run.switch_times_s, angle, plane);
    };
    const ZigZagFigures a = figures(0.01), b = figures(0.005);
    SCOPED_TRACE(plane == ZigZagPlane::horizontal ? "horizontal" : "vertical");
    expect_converged(a.initial_turning_time_s, b.initial_turning_time_s, "t1");
    expect_converged(a.first_overshoot_rad, b.first_overshoot_rad, "first overshoot");
    expect_converged(a.second_overshoot_rad, b.second_overshoot_rad, "second overshoot");
    expect_converged(a.period_s, b.period_s, "period");
    expect_converged(a.late_period_s, b.late_period_s, "late period");
  }
}

TEST(ManoeuvreTest, DepthChangeReachesTheTargetWithBoundedPitch) {
  DepthChangeSettings depth;
  depth.target_depth_m = 15;
  depth.duration_s = 120;
  for (const ManoeuvreSettings& settings :
       {ManoeuvreSettings::reference(), ManoeuvreSettings::realistic()}) {
    const ManoeuvreRun run = run_depth_change(remus(), depth, settings);
    const DepthChangeFigures f = depth_change_figures(run.trace, depth.target_depth_m);
    EXPECT_NEAR(run.trace.back().z_m, 15, 0.05);
    EXPECT_GT(f.rise_time_s, 0);
    EXPECT_LE(f.max_pitch_rad, depth.max_pitch_rad + deg_to_rad(3));
    EXPECT_TRUE(std::isfinite(f.settling_time_s));
  }
}

TEST(ManoeuvreTest, RealisticFinsStayWithinTheServoLimit) {
  const ManoeuvreRun run =
      run_turning_circle(remus(), deg_to_rad(-30), 30, ManoeuvreSettings::realistic());
  const double limit = remus().vehicle().servo.max_angle_rad;
  double largest = 0;
  for (const ManoeuvreSample& s : run.trace) largest = std::max(largest, std::abs(s.rudder_rad));
  EXPECT_LE(largest, limit);
  EXPECT_NEAR(largest, limit, 1e-12) << "a 30° command saturates at the limit";
  // The servo lags: 0.1 s after the step the rudder is not yet at the limit.
  EXPECT_LT(std::abs(run.trace[10].rudder_rad), 0.7 * limit);
}

TEST(ManoeuvreTest, SpiralRatesOpposeTheRudderAndGrowWithIt) {
  std::vector<double> rudders;
  for (double d : {-20.0, -10.0, -5.0, 5.0, 10.0, 20.0}) rudders.push_back(deg_to_rad(d));
  const std::vector<SpiralPoint> points =
      run_spiral(remus(), rudders, 60, 20, ManoeuvreSettings::reference());
  ASSERT_EQ(points.size(), rudders.size());
  for (const SpiralPoint& p : points) {
    EXPECT_LT(p.yaw_rate_radps * p.rudder_rad, 0) << "rudder " << rad_to_deg(p.rudder_rad);
  }
  EXPECT_GT(points[0].yaw_rate_radps, points[1].yaw_rate_radps);
  EXPECT_LT(points[5].yaw_rate_radps, points[4].yaw_rate_radps);
}

TEST(ManoeuvreTest, BadSettingsAreRefusedWithWhatIsValid) {
  ManoeuvreSettings s = ManoeuvreSettings::reference();
  s.step_s = 0;
  EXPECT_THROW(run_turning_circle(remus(), 0.1, 10, s), InvalidParameterError);
  s = ManoeuvreSettings::realistic();
  s.control_period_s = 0.015;
  try {
    (void)run_turning_circle(remus(), 0.1, 10, s);
    FAIL() << "did not throw";
  } catch (const InvalidParameterError& error) {
    EXPECT_EQ(error.error().key, "control_period_s");
    EXPECT_NE(std::string(error.what()).find("multiple of step_s"), std::string::npos);
  }
  EXPECT_THROW(run_turning_circle(remus(), 0.1, -5, ManoeuvreSettings::reference()),
               InvalidParameterError);
  EXPECT_THROW(
      run_zigzag(remus(), 0.1, 0, ZigZagPlane::horizontal, 10, ManoeuvreSettings::reference()),
      InvalidParameterError);
  EXPECT_THROW(run_spiral(remus(), {0.1}, 10, 20, ManoeuvreSettings::reference()),
               InvalidParameterError);
}

}  // namespace
}  // namespace auvsim

// Manoeuvre figures on synthetic traces whose figures are known in closed form: points of a
// circle, an ideal constant-rate turn, and a zig-zag angle made of sine half-cycles.
#include "auvsim/analysis/manoeuvre_figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "auvsim/core/numeric.hpp"

namespace auvsim {
namespace {

// ---------------------------------------------------------------------------------------------
// fit_circle

struct Points {
  std::vector<double> x_m, y_m;
};

/// `count` points on the arc from `start_rad` to `end_rad` of the given circle, each moved
/// radially by `noise_m` × a standard normal draw from `seed` (0: exact).
Points arc_points(double centre_x_m, double centre_y_m, double radius_m, double start_rad,
                  double end_rad, int count, double noise_m = 0, unsigned seed = 1) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Points points;
  for (int k = 0; k < count; ++k) {
    const double angle = start_rad + (end_rad - start_rad) * k / (count - 1);
    const double r = radius_m + (noise_m > 0 ? noise_m * normal(generator) : 0.0);
    points.x_m.push_back(centre_x_m + r * std::cos(angle));
    points.y_m.push_back(centre_y_m + r * std::sin(angle));
  }
  return points;
}

/// Root mean square of (distance to the centre − radius): the geometric fit's objective.
double rms_geometric_residual(const Points& p, double centre_x_m, double centre_y_m,
                              double radius_m) {
  double sum = 0;
  for (std::size_t i = 0; i < p.x_m.size(); ++i) {
    const double d = std::hypot(p.x_m[i] - centre_x_m, p.y_m[i] - centre_y_m) - radius_m;
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(p.x_m.size()));
}

void expect_nan_circle(const CircleFit& fit) {
  EXPECT_TRUE(std::isnan(fit.centre_x_m));
  EXPECT_TRUE(std::isnan(fit.centre_y_m));
  EXPECT_TRUE(std::isnan(fit.radius_m));
  EXPECT_TRUE(std::isnan(fit.rms_residual_m));
}

TEST(FitCircleTest, ExactPointsOfAPartialArcGiveTheCircle) {
  const Points p = arc_points(12.5, -7.25, 40.0, deg_to_rad(10), deg_to_rad(70), 50);
  const CircleFit fit = fit_circle(p.x_m, p.y_m);
  EXPECT_NEAR(fit.centre_x_m, 12.5, 1e-9);
  EXPECT_NEAR(fit.centre_y_m, -7.25, 1e-9);
  EXPECT_NEAR(fit.radius_m, 40.0, 1e-9);
  EXPECT_NEAR(fit.rms_residual_m, 0.0, 1e-9);
}

TEST(FitCircleTest, ThreePointsAreEnoughAndFarFromTheOriginIsFine) {
  // Three points determine the circle; 1e5 m from the origin tests the centring.
  const Points p = arc_points(1e5, -2e5, 25.0, deg_to_rad(-20), deg_to_rad(100), 3);
  const CircleFit fit = fit_circle(p.x_m, p.y_m);
  EXPECT_NEAR(fit.centre_x_m, 1e5, 1e-7);
  EXPECT_NEAR(fit.centre_y_m, -2e5, 1e-7);
  EXPECT_NEAR(fit.radius_m, 25.0, 1e-7);
}

TEST(FitCircleTest, NoisyPointsStayNearTheCircle) {
  // 200 points on a quarter circle of 40 m, radial noise σ = 5 cm.
  const double sigma_m = 0.05;
  const Points p = arc_points(3.0, 4.0, 40.0, deg_to_rad(30), deg_to_rad(120), 200, sigma_m, 7);
  const CircleFit fit = fit_circle(p.x_m, p.y_m);
  // About 5 standard deviations of each estimate over seeds (σ_R ≈ 3.6 cm, σ_centre ≈ 2.9 cm,
  // σ_rms ≈ 5 % of σ), so another library's normal_distribution passes too.
  EXPECT_NEAR(fit.radius_m, 40.0, 0.18);
  EXPECT_NEAR(fit.centre_x_m, 3.0, 0.15);
  EXPECT_NEAR(fit.centre_y_m, 4.0, 0.15);
  EXPECT_NEAR(fit.rms_residual_m, sigma_m, 0.25 * sigma_m);
  // The reported residual is that of the reported circle.
  EXPECT_NEAR(fit.rms_residual_m,
              rms_geometric_residual(p, fit.centre_x_m, fit.centre_y_m, fit.radius_m), 1e-12);
}

TEST(FitCircleTest, GeometricRefinementReachesTheGeometricMinimum) {
  // A short, very noisy arc: the algebraic (Kåsa) circle is biased here, so only the
  // Gauss–Newton refinement makes the fit a minimum of the geometric residual.
  const Points p = arc_points(0.0, 0.0, 40.0, deg_to_rad(0), deg_to_rad(45), 120, 0.5, 11);
  const CircleFit fit = fit_circle(p.x_m, p.y_m);
  ASSERT_TRUE(std::isfinite(fit.radius_m));
  const double best = rms_geometric_residual(p, fit.centre_x_m, fit.centre_y_m, fit.radius_m);
  const double step_m = 1e-3;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double direction : {-1.0, 1.0}) {
      const double dx = axis == 0 ? direction * step_m : 0.0;
      const double dy = axis == 1 ? direction * step_m : 0.0;
      const double dr = axis == 2 ? direction * step_m : 0.0;
      EXPECT_GE(
          rms_geometric_residual(p, fit.centre_x_m + dx, fit.centre_y_m + dy, fit.radius_m + dr),
          best - 1e-12)
          << "axis " << axis << " direction " << direction;
    }
  }
  // And it beats the true circle, which is not the least-squares one for these draws.
  EXPECT_LE(best, rms_geometric_residual(p, 0.0, 0.0, 40.0));
}

TEST(FitCircleTest, CollinearPointsGiveNaN) {
  std::vector<double> x, y;
  for (int k = 0; k < 20; ++k) {
    x.push_back(1.0 + 2.0 * 0.37 * k);
    y.push_back(-3.0 + 0.5 * 0.37 * k);
  }
  expect_nan_circle(fit_circle(x, y));
}

TEST(FitCircleTest, FewerThanThreePointsOrOnePointRepeatedGiveNaN) {
  expect_nan_circle(fit_circle({}, {}));
  const std::vector<double> two_x{0.0, 1.0}, two_y{0.0, 1.0};
  expect_nan_circle(fit_circle(two_x, two_y));
  const std::vector<double> same_x(5, 2.0), same_y(5, -1.0);
  expect_nan_circle(fit_circle(same_x, same_y));
}

// ---------------------------------------------------------------------------------------------
// turning_circle_figures

constexpr double kSpeed_mps = 1.5;
constexpr double kRate_radps = 0.05;
constexpr double kRadius_m = kSpeed_mps / kRate_radps;  // 30 m
constexpr double kStep_s = 0.01;

/// An ideal turn from the origin, heading north, at constant speed and heading rate, through
/// `turn_rad` of heading: ψ = ωt, x = R sin ωt, y = R (1 − cos ωt). `direction` −1 mirrors it
/// into a port turn (ψ, y, v, r, ψ̇ negated).
ManoeuvreTrace ideal_turn(double turn_rad, double direction = 1.0) {
  ManoeuvreTrace trace;
  const double end_s = turn_rad / kRate_radps;
  for (int k = 0; k * kStep_s <= end_s + 1e-12; ++k) {
    const double t = k * kStep_s;
    ManoeuvreSample s;
    s.t_s = t;
    s.x_m = kRadius_m * std::sin(kRate_radps * t);
    s.y_m = direction * kRadius_m * (1.0 - std::cos(kRate_radps * t));
    s.psi_rad = direction * kRate_radps * t;
    s.u_mps = kSpeed_mps;
    s.r_radps = s.heading_rate_radps = direction * kRate_radps;
    s.horizontal_speed_mps = kSpeed_mps;
    s.rudder_rad = direction * deg_to_rad(15);
    trace.push_back(s);
  }
  return trace;
}

/// The same manoeuvre started at another place and heading: positions rotated by `psi0_rad`
/// about the start and moved to (x0, y0); ψ offset by psi0_rad.
ManoeuvreTrace moved(ManoeuvreTrace trace, double psi0_rad, double x0_m, double y0_m) {
  const double c = std::cos(psi0_rad), s = std::sin(psi0_rad);
  for (ManoeuvreSample& sample : trace) {
    const double x = sample.x_m, y = sample.y_m;
    sample.x_m = x0_m + c * x - s * y;
    sample.y_m = y0_m + s * x + c * y;
    sample.psi_rad += psi0_rad;
  }
  return trace;
}

// Interpolation on the 0.01 s grid: a chord of the 30 m circle is within
// R (ωΔt)²/8 ≈ 1e-6 m of it; without interpolation, the transfer would be off by up to
// U Δt / 2 = 7.5 mm.
constexpr double kPositionTolerance_m = 5e-6;

void expect_ideal_circle_figures(const TurningCircleFigures& f) {
  EXPECT_NEAR(f.t90_s, 0.5 * kPi / kRate_radps, 1e-9);
  EXPECT_NEAR(f.t180_s, kPi / kRate_radps, 1e-9);
  EXPECT_NEAR(f.advance_m, kRadius_m, kPositionTolerance_m);
  EXPECT_NEAR(f.transfer_m, kRadius_m, kPositionTolerance_m);
  EXPECT_NEAR(f.tactical_diameter_m, 2.0 * kRadius_m, kPositionTolerance_m);
  EXPECT_NEAR(f.max_advance_m, kRadius_m, kPositionTolerance_m);
  EXPECT_NEAR(f.turning_radius_m, kRadius_m, 1e-9);
  EXPECT_NEAR(f.circle.radius_m, kRadius_m, 1e-9);
  EXPECT_NEAR(f.circle.rms_residual_m, 0.0, 1e-9);
  EXPECT_NEAR(f.steady_speed_mps, kSpeed_mps, 1e-12);
  EXPECT_NEAR(f.steady_drift_angle_rad, 0.0, 1e-12);
}

TEST(TurningCircleFiguresTest, IdealStarboardTurnHasTheCircleFigures) {
  const TurningCircleFigures f = turning_circle_figures(ideal_turn(2.2 * kPi), 40.0, 130.0);
  expect_ideal_circle_figures(f);
  EXPECT_NEAR(f.circle.centre_x_m, 0.0, 1e-9);
  EXPECT_NEAR(f.circle.centre_y_m, kRadius_m, 1e-9);
  EXPECT_NEAR(f.steady_heading_rate_radps, kRate_radps, 1e-12);
  EXPECT_NEAR(f.steady_yaw_rate_radps, kRate_radps, 1e-12);
  EXPECT_DOUBLE_EQ(f.rudder_rad, deg_to_rad(15));
}

TEST(TurningCircleFiguresTest, PortTurnHasTheSameFiguresPositiveTowardTheTurn) {
  const TurningCircleFigures f = turning_circle_figures(ideal_turn(2.2 * kPi, -1.0), 40.0, 130.0);
  expect_ideal_circle_figures(f);
  EXPECT_NEAR(f.circle.centre_y_m, -kRadius_m, 1e-9);
  // Steady rates and the rudder keep the run's signs.
  EXPECT_NEAR(f.steady_heading_rate_radps, -kRate_radps, 1e-12);
  EXPECT_NEAR(f.steady_yaw_rate_radps, -kRate_radps, 1e-12);
  EXPECT_DOUBLE_EQ(f.rudder_rad, -deg_to_rad(15));
}

TEST(TurningCircleFiguresTest, FiguresDoNotDependOnTheStartingPlaceOrHeading) {
  for (const double direction : {1.0, -1.0}) {
    const double psi0_rad = 2.3, x0_m = 100.0, y0_m = -50.0;
    const TurningCircleFigures f = turning_circle_figures(
        moved(ideal_turn(2.2 * kPi, direction), psi0_rad, x0_m, y0_m), 40.0, 130.0);
    expect_ideal_circle_figures(f);
    // The centre is R to the turn's side of the start.
    EXPECT_NEAR(f.circle.centre_x_m, x0_m - direction * kRadius_m * std::sin(psi0_rad), 1e-8);
    EXPECT_NEAR(f.circle.centre_y_m, y0_m + direction * kRadius_m * std::cos(psi0_rad), 1e-8);
  }
}

TEST(TurningCircleFiguresTest, TurnShortOf180DegreesHasNoTacticalDiameter) {
  const TurningCircleFigures f = turning_circle_figures(ideal_turn(deg_to_rad(150)), 5.0, 50.0);
  EXPECT_TRUE(std::isnan(f.t180_s));
  EXPECT_TRUE(std::isnan(f.tactical_diameter_m));
  EXPECT_NEAR(f.t90_s, 0.5 * kPi / kRate_radps, 1e-9);
  EXPECT_NEAR(f.advance_m, kRadius_m, kPositionTolerance_m);
  EXPECT_NEAR(f.transfer_m, kRadius_m, kPositionTolerance_m);
  // Max advance over the whole trace: reached at 90°.
  EXPECT_NEAR(f.max_advance_m, kRadius_m, kPositionTolerance_m);
}

TEST(TurningCircleFiguresTest, TurnShortOf90DegreesHasNoAdvanceOrTransfer) {
  const ManoeuvreTrace trace = ideal_turn(deg_to_rad(60));
  const TurningCircleFigures f = turning_circle_figures(trace, 5.0, 20.0);
  EXPECT_TRUE(std::isnan(f.t90_s));
  EXPECT_TRUE(std::isnan(f.advance_m));
  EXPECT_TRUE(std::isnan(f.transfer_m));
  EXPECT_TRUE(std::isnan(f.t180_s));
  EXPECT_TRUE(std::isnan(f.tactical_diameter_m));
  // Along-track displacement still grows at the end: the last sample's.
  EXPECT_NEAR(f.max_advance_m, trace.back().x_m, 1e-12);
}

TEST(TurningCircleFiguresTest, MaxAdvanceCountsOnlyUpTo180Degrees) {
  // A full circle, then straight on north for 100 s: far beyond the circle's advance, but
  // after t180.
  ManoeuvreTrace trace = ideal_turn(2.0 * kPi);
  const ManoeuvreSample end = trace.back();
  for (int k = 1; k <= 10000; ++k) {
    ManoeuvreSample s = end;
    s.t_s = end.t_s + k * kStep_s;
    s.x_m = end.x_m + kSpeed_mps * k * kStep_s;
    s.r_radps = s.heading_rate_radps = 0;
    trace.push_back(s);
  }
  const TurningCircleFigures f = turning_circle_figures(trace, 40.0, 120.0);
  EXPECT_NEAR(f.max_advance_m, kRadius_m, kPositionTolerance_m);
  EXPECT_NEAR(f.tactical_diameter_m, 2.0 * kRadius_m, kPositionTolerance_m);
  EXPECT_NEAR(f.circle.radius_m, kRadius_m, 1e-9);
}

TEST(TurningCircleFiguresTest, SteadyValuesAreMeansOverTheWindowBoundsIncluded) {
  ManoeuvreTrace trace = ideal_turn(2.2 * kPi);
  const std::size_t first = 4000, last = 12000;  // window [40 s, 120 s], on samples
  const double from_s = trace[first].t_s, to_s = trace[last].t_s;
  for (std::size_t k = 0; k < trace.size(); ++k) {
    ManoeuvreSample& s = trace[k];
    const bool inside = k >= first && k <= last;
    s.u_mps = inside ? 1.2 : 5.0;
    s.v_mps = inside ? -0.1 : 3.0;
    s.w_mps = inside ? 0.05 : 2.0;
    s.phi_rad = inside ? 0.1 : 1.0;
    s.theta_rad = inside ? -0.02 : 1.0;
    s.r_radps = inside ? 0.048 : 1.0;
    s.heading_rate_radps = inside ? 0.05 : 1.0;
    s.horizontal_speed_mps = inside ? 1.5 : 10.0;
  }
  // The two samples on the bounds differ in u, so the mean shows they are counted.
  trace[first].u_mps = trace[last].u_mps = 2.2;
  const double count = static_cast<double>(last - first + 1);
  const double mean_u = (1.2 * (count - 2) + 2 * 2.2) / count;
  const double mean_speed = (std::sqrt(1.2 * 1.2 + 0.01 + 0.0025) * (count - 2) +
                             2 * std::sqrt(2.2 * 2.2 + 0.01 + 0.0025)) /
                            count;
  const double mean_drift =
      (std::atan2(-0.1, 1.2) * (count - 2) + 2 * std::atan2(-0.1, 2.2)) / count;

  const TurningCircleFigures f = turning_circle_figures(trace, from_s, to_s);
  EXPECT_NEAR(f.steady_u_mps, mean_u, 1e-12);
  EXPECT_NEAR(f.steady_v_mps, -0.1, 1e-12);
  EXPECT_NEAR(f.steady_speed_mps, mean_speed, 1e-12);
  EXPECT_NEAR(f.steady_drift_angle_rad, mean_drift, 1e-12);
  EXPECT_NEAR(f.steady_bank_angle_rad, 0.1, 1e-12);
  EXPECT_NEAR(f.steady_pitch_angle_rad, -0.02, 1e-12);
  EXPECT_NEAR(f.steady_yaw_rate_radps, 0.048, 1e-12);
  EXPECT_NEAR(f.steady_heading_rate_radps, 0.05, 1e-12);
  // U_h / |ψ̇| (not / r): 1.5 / 0.05.
  EXPECT_NEAR(f.turning_radius_m, 30.0, 1e-9);
}

TEST(TurningCircleFiguresTest, EmptyWindowOrTraceGivesNaN) {
  const TurningCircleFigures f = turning_circle_figures(ideal_turn(2.2 * kPi), 500.0, 600.0);
  EXPECT_TRUE(std::isnan(f.steady_speed_mps));
  EXPECT_TRUE(std::isnan(f.steady_heading_rate_radps));
  EXPECT_TRUE(std::isnan(f.turning_radius_m));
  EXPECT_TRUE(std::isnan(f.circle.radius_m));
  EXPECT_NEAR(f.tactical_diameter_m, 2.0 * kRadius_m, kPositionTolerance_m);  // still there

  const TurningCircleFigures none = turning_circle_figures({}, 0.0, 1.0);
  EXPECT_TRUE(std::isnan(none.rudder_rad));
  EXPECT_TRUE(std::isnan(none.t90_s));
  EXPECT_TRUE(std::isnan(none.advance_m));
  EXPECT_TRUE(std::isnan(none.max_advance_m));
  EXPECT_TRUE(std::isnan(none.steady_speed_mps));
  EXPECT_TRUE(std::isnan(none.circle.radius_m));
}

// ---------------------------------------------------------------------------------------------
// zigzag_figures

/// A zig-zag angle: 0 until `start_s`, then half-cycles of a sine of angular frequency ω,
/// half-cycle k scaled by amplitudes[k] (sign (−1)^k), and 0 after the last. The switch after
/// which half-cycle k peaks is where it crosses the switch angle going outward,
/// start + (kπ + asin(ψs / A_k)) / ω; its overshoot is A_k − ψs, at start + (k + ½) π / ω.
struct ZigZagSignal {
  double start_s = 0.5037;  // not on the 0.01 s grid, so the peaks fall between samples
  double omega_radps = 2.0 * kPi / 6.0;
  std::vector<double> amplitudes_rad;
  double switch_angle_rad = deg_to_rad(20);

  double angle(double t) const {
    const double phase = omega_radps * (t - start_s);
    if (phase <= 0) return 0;
    const auto half_cycle = static_cast<std::size_t>(phase / kPi);
    if (half_cycle >= amplitudes_rad.size()) return 0;
    return amplitudes_rad[half_cycle] * std::sin(phase);
  }
  double switch_time(std::size_t k) const {
    return start_s + (k * kPi + std::asin(switch_angle_rad / amplitudes_rad[k])) / omega_radps;
  }
  double peak_time(std::size_t k) const { return start_s + (k + 0.5) * kPi / omega_radps; }
  std::vector<double> switch_times() const {
    std::vector<double> times;
    for (std::size_t k = 0; k < amplitudes_rad.size(); ++k) times.push_back(switch_time(k));
    return times;
  }
};

/// Samples every 0.01 s from 0 to end_s, each moved by up to ± jitter × 0.01 s (seeded), plus
/// a sample at each switch instant (so the spacing is not uniform). The angle goes into ψ
/// (offset by psi0_rad) or θ; the other one carries a decoy: a large ramp.
ManoeuvreTrace zigzag_trace(const ZigZagSignal& signal, double end_s, ZigZagPlane plane,
                            double psi0_rad = 0.0, double jitter = 0.0) {
  std::mt19937 generator(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> times;
  const std::vector<double> switches = signal.switch_times();
  std::size_t next_switch = 0;
  for (int k = 0; k * kStep_s <= end_s + 1e-12; ++k) {
    const double t = k == 0 ? 0.0 : (k + jitter * unit(generator)) * kStep_s;
    while (next_switch < switches.size() && switches[next_switch] < t) {
      if (t - switches[next_switch] > 1e-9) times.push_back(switches[next_switch]);
      ++next_switch;
    }
    times.push_back(t);
  }
  ManoeuvreTrace trace;
  for (const double t : times) {
    ManoeuvreSample s;
    s.t_s = t;
    const double decoy = 0.3 * t;
    if (plane == ZigZagPlane::horizontal) {
      s.psi_rad = psi0_rad + signal.angle(t);
      s.theta_rad = decoy;
    } else {
      s.theta_rad = signal.angle(t);
      s.psi_rad = psi0_rad + decoy;
    }
    trace.push_back(s);
  }
  return trace;
}

// With the peaks up to 5 ms from a sample, the largest sample of a 0.6 rad peak at ω ≈ 1 rad/s
// is up to A ω² δ² / 2 ≈ 4e-6 rad short of it; the parabola is within ~1e-10 rad and ~2e-8 s.
constexpr double kOvershootTolerance_rad = 1e-8;
constexpr double kPeakTimeTolerance_s = 1e-6;

TEST(ZigZagFiguresTest, OvershootsPeriodsAndInitialTurningTimeOfAKnownSignal) {
  ZigZagSignal signal;
  signal.amplitudes_rad = {0.60, 0.55, 0.50, 0.46, 0.43};
  const double end_s = signal.start_s + 5 * kPi / signal.omega_radps + 1.0;
  const std::vector<double> switches = signal.switch_times();
  const ZigZagFigures z =
      zigzag_figures(zigzag_trace(signal, end_s, ZigZagPlane::horizontal, 1.2), switches,
                     signal.switch_angle_rad, ZigZagPlane::horizontal);

  EXPECT_DOUBLE_EQ(z.switch_angle_rad, signal.switch_angle_rad);
  EXPECT_EQ(z.switch_times_s, switches);
  ASSERT_EQ(z.overshoot_rad.size(), 5u);
  ASSERT_EQ(z.overshoot_time_s.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_NEAR(z.overshoot_rad[k], signal.amplitudes_rad[k] - signal.switch_angle_rad,
                kOvershootTolerance_rad)
        << "overshoot " << k;
    EXPECT_NEAR(z.overshoot_time_s[k], signal.peak_time(k), kPeakTimeTolerance_s)
        << "overshoot " << k;
  }
  EXPECT_NEAR(z.initial_turning_time_s, switches[0], 1e-12);  // the trace starts at t = 0
  EXPECT_NEAR(z.first_overshoot_rad, 0.60 - signal.switch_angle_rad, kOvershootTolerance_rad);
  EXPECT_NEAR(z.second_overshoot_rad, 0.55 - signal.switch_angle_rad, kOvershootTolerance_rad);
  EXPECT_NEAR(z.late_overshoot_rad, 0.5 * (0.46 + 0.43) - signal.switch_angle_rad,
              kOvershootTolerance_rad);
  EXPECT_NEAR(z.period_s, switches[2] - switches[0], 1e-12);
  EXPECT_NEAR(z.late_period_s, switches[4] - switches[2], 1e-12);
}

TEST(ZigZagFiguresTest, SteadySinusoidHasItsPeriod) {
  ZigZagSignal signal;
  signal.amplitudes_rad.assign(6, 0.5);
  const double period_s = 2.0 * kPi / signal.omega_radps;
  const double end_s = signal.start_s + 6 * kPi / signal.omega_radps;
  const ZigZagFigures z =
      zigzag_figures(zigzag_trace(signal, end_s, ZigZagPlane::horizontal), signal.switch_times(),
                     signal.switch_angle_rad, ZigZagPlane::horizontal);
  EXPECT_NEAR(z.period_s, period_s, 1e-9);
  EXPECT_NEAR(z.late_period_s, period_s, 1e-9);
  EXPECT_NEAR(z.initial_turning_time_s,
              signal.start_s + std::asin(signal.switch_angle_rad / 0.5) / signal.omega_radps,
              1e-12);
  ASSERT_EQ(z.overshoot_rad.size(), 6u);
  for (const double overshoot : z.overshoot_rad) {
    EXPECT_NEAR(overshoot, 0.5 - signal.switch_angle_rad, kOvershootTolerance_rad);
  }
}

TEST(ZigZagFiguresTest, ParabolaHandlesUnevenlySpacedSamples) {
  // Sample instants moved by up to ±40 % of the step: a vertex formula that assumes equal
  // spacing is off by ~1e-6 rad here.
  ZigZagSignal signal;
  signal.amplitudes_rad = {0.60, 0.55, 0.50, 0.46};
  const double end_s = signal.start_s + 4 * kPi / signal.omega_radps + 0.5;
  const ZigZagFigures z =
      zigzag_figures(zigzag_trace(signal, end_s, ZigZagPlane::horizontal, 0.0, 0.4),
                     signal.switch_times(), signal.switch_angle_rad, ZigZagPlane::horizontal);
  ASSERT_EQ(z.overshoot_rad.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(z.overshoot_rad[k], signal.amplitudes_rad[k] - signal.switch_angle_rad,
                kOvershootTolerance_rad)
        << "overshoot " << k;
    EXPECT_NEAR(z.overshoot_time_s[k], signal.peak_time(k), kPeakTimeTolerance_s)
        << "overshoot " << k;
  }
}

TEST(ZigZagFiguresTest, VerticalPlaneUsesPitchAngle) {
  ZigZagSignal signal;
  signal.amplitudes_rad = {0.45, 0.40, 0.38};
  signal.switch_angle_rad = deg_to_rad(15);
  const double end_s = signal.start_s + 3 * kPi / signal.omega_radps + 0.5;
  const std::vector<double> switches = signal.switch_times();
  const ManoeuvreTrace trace = zigzag_trace(signal, end_s, ZigZagPlane::vertical, 0.7);
  const ZigZagFigures z =
      zigzag_figures(trace, switches, signal.switch_angle_rad, ZigZagPlane::vertical);
  ASSERT_EQ(z.overshoot_rad.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(z.overshoot_rad[k], signal.amplitudes_rad[k] - signal.switch_angle_rad,
                kOvershootTolerance_rad);
  }
  EXPECT_NEAR(z.period_s, switches[2] - switches[0], 1e-12);
  // The heading (here a ramp) is not what the vertical zig-zag measures.
  const ZigZagFigures wrong_plane =
      zigzag_figures(trace, switches, signal.switch_angle_rad, ZigZagPlane::horizontal);
  EXPECT_NE(wrong_plane.overshoot_rad.size(), 3u);
}

TEST(ZigZagFiguresTest, ExtremumNotReachedBeforeTheTraceEndsIsNotCounted) {
  ZigZagSignal signal;
  signal.amplitudes_rad = {0.60, 0.55, 0.50};
  const std::vector<double> switches = signal.switch_times();
  // Ends 0.3 s after the third switch, while the angle is still growing toward its peak.
  ASSERT_LT(switches[2] + 0.3, signal.peak_time(2));
  const ManoeuvreTrace trace = zigzag_trace(signal, switches[2] + 0.3, ZigZagPlane::horizontal);
  const ZigZagFigures z =
      zigzag_figures(trace, switches, signal.switch_angle_rad, ZigZagPlane::horizontal);
  ASSERT_EQ(z.overshoot_rad.size(), 2u);
  EXPECT_EQ(z.overshoot_time_s.size(), 2u);
  EXPECT_NEAR(z.late_overshoot_rad, 0.5 * (0.60 + 0.55) - signal.switch_angle_rad,
              kOvershootTolerance_rad);
  EXPECT_NEAR(z.period_s, switches[2] - switches[0], 1e-12);  // switches still count

  // One switch and no extremum: no overshoots at all.
  const std::vector<double> one_switch{switches[0]};
  const ZigZagFigures early =
      zigzag_figures(zigzag_trace(signal, switches[0] + 0.2, ZigZagPlane::horizontal), one_switch,
                     signal.switch_angle_rad, ZigZagPlane::horizontal);
  EXPECT_TRUE(early.overshoot_rad.empty());
  EXPECT_TRUE(std::isnan(early.first_overshoot_rad));
  EXPECT_TRUE(std::isnan(early.second_overshoot_rad));
  EXPECT_TRUE(std::isnan(early.late_overshoot_rad));
  EXPECT_TRUE(std::isnan(early.period_s));
  EXPECT_TRUE(std::isnan(early.late_period_s));
  EXPECT_NEAR(early.initial_turning_time_s, switches[0], 1e-12);
}

TEST(ZigZagFiguresTest, TraceRunningOnPastTheOppositePeakKeepsTheRightExtremum) {
  // The trace goes on past the next (larger) opposite peak without a recorded switch: the
  // extremum after the last switch is still the one on the switch's side.
  ZigZagSignal signal;
  signal.amplitudes_rad = {0.50, 0.70};
  const std::vector<double> first_switch{signal.switch_time(0)};
  const double end_s = signal.start_s + 2 * kPi / signal.omega_radps + 0.5;
  const ZigZagFigures z =
      zigzag_figures(zigzag_trace(signal, end_s, ZigZagPlane::horizontal), first_switch,
                     signal.switch_angle_rad, ZigZagPlane::horizontal);
  ASSERT_EQ(z.overshoot_rad.size(), 1u);
  EXPECT_NEAR(z.overshoot_rad[0], 0.50 - signal.switch_angle_rad, kOvershootTolerance_rad);
}

TEST(ZigZagFiguresTest, EmptyTraceGivesNaN) {
  const std::vector<double> switches{1.0, 2.0, 3.0};
  const ZigZagFigures z = zigzag_figures({}, switches, 0.3, ZigZagPlane::horizontal);
  EXPECT_TRUE(z.overshoot_rad.empty());
  EXPECT_TRUE(z.overshoot_time_s.empty());
  EXPECT_TRUE(std::isnan(z.initial_turning_time_s));
  EXPECT_TRUE(std::isnan(z.first_overshoot_rad));
  EXPECT_TRUE(std::isnan(z.late_overshoot_rad));
  const ZigZagFigures no_switches = zigzag_figures({}, {}, 0.3, ZigZagPlane::vertical);
  EXPECT_TRUE(no_switches.switch_times_s.empty());
  EXPECT_TRUE(std::isnan(no_switches.period_s));
  EXPECT_TRUE(std::isnan(no_switches.initial_turning_time_s));
}

}  // namespace
}  // namespace auvsim

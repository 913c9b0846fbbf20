#include "auvsim/analysis/manoeuvre_figures.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "auvsim/core/numeric.hpp"
#include "auvsim/core/sincos.hpp"

namespace auvsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Points whose spread across their principal axis is below this fraction of the spread along
/// it are taken as collinear (round-off in a straight track is ~1e-16 of its length).
constexpr double kCollinearSpreadRatio = 1e-9;
/// Gauss–Newton stops after this many steps, or when a step moves the centre and radius by
/// less than this (in units of the points' RMS distance from their centroid).
constexpr int kMaxGaussNewtonSteps = 20;
constexpr double kGaussNewtonStepTolerance = 1e-13;

CircleFit nan_circle() { return {kNaN, kNaN, kNaN, kNaN}; }

/// Geometric circle parameters (centre a, b and radius R) in the scaled, centred coordinates.
struct Circle {
  double a = 0, b = 0, radius = 0;
};

/// Sum of squared geometric residuals (distance to the centre − radius) of the points.
double geometric_cost(const Eigen::ArrayXd& u, const Eigen::ArrayXd& v, const Circle& c) {
  const Eigen::ArrayXd distance = ((u - c.a).square() + (v - c.b).square()).sqrt();
  return (distance - c.radius).square().sum();
}

/// Index of the sample whose time is nearest to t_s (trace sorted by time, not empty).
std::size_t nearest_sample(const ManoeuvreTrace& trace, double t_s) {
  const auto later =
      std::lower_bound(trace.begin(), trace.end(), t_s,
                       [](const ManoeuvreSample& sample, double t) { return sample.t_s < t; });
  if (later == trace.begin()) return 0;
  if (later == trace.end()) return trace.size() - 1;
  const auto earlier = later - 1;
  const bool earlier_is_nearer = (t_s - earlier->t_s) <= (later->t_s - t_s);
  return static_cast<std::size_t>((earlier_is_nearer ? earlier : later) - trace.begin());
}

/// Where the heading change first reaches `target_rad` in magnitude: time and position,
/// interpolated linearly between the two bracketing samples. NaN if it never does.
struct HeadingCrossing {
  double t_s = kNaN, x_m = kNaN, y_m = kNaN;
};

HeadingCrossing first_heading_crossing(const ManoeuvreTrace& trace, double target_rad) {
  const double psi0 = trace.front().psi_rad;
  for (std::size_t k = 1; k < trace.size(); ++k) {
    const double change_before = std::abs(trace[k - 1].psi_rad - psi0);
    const double change_after = std::abs(trace[k].psi_rad - psi0);
    if (change_before < target_rad && change_after >= target_rad) {
      const double fraction = (target_rad - change_before) / (change_after - change_before);
      const ManoeuvreSample& a = trace[k - 1];
      const ManoeuvreSample& b = trace[k];
      return {a.t_s + fraction * (b.t_s - a.t_s), a.x_m + fraction * (b.x_m - a.x_m),
              a.y_m + fraction * (b.y_m - a.y_m)};
    }
  }
  return {};
}

}  // namespace

CircleFit fit_circle(std::span<const double> x_m, std::span<const double> y_m) {
  if (x_m.size() != y_m.size() || x_m.size() < 3) return nan_circle();
  const auto n = static_cast<Eigen::Index>(x_m.size());
  const Eigen::ArrayXd x = Eigen::Map<const Eigen::ArrayXd>(x_m.data(), n);
  const Eigen::ArrayXd y = Eigen::Map<const Eigen::ArrayXd>(y_m.data(), n);

  // Centred and scaled to unit RMS distance from the centroid, for conditioning.
  const double centroid_x = x.mean(), centroid_y = y.mean();
  const double scale_m = std::sqrt(((x - centroid_x).square() + (y - centroid_y).square()).mean());
  if (!(scale_m > 0) || !std::isfinite(scale_m)) return nan_circle();
  const Eigen::ArrayXd u = (x - centroid_x) / scale_m;
  const Eigen::ArrayXd v = (y - centroid_y) / scale_m;

  // Collinear: the smaller principal spread of the points is negligible beside the larger.
  const double suu = (u * u).mean(), svv = (v * v).mean(), suv = (u * v).mean();
  const double spread_major =
      0.5 * (suu + svv) + std::sqrt(0.25 * (suu - svv) * (suu - svv) + suv * suv);
  const double spread_minor = (suu * svv - suv * suv) / spread_major;
  if (!(std::sqrt(std::max(spread_minor, 0.0) / spread_major) > kCollinearSpreadRatio)) {
    return nan_circle();
  }

  // Kåsa: least squares on u² + v² + D u + E v + F = 0, linear in (D, E, F).
  Eigen::MatrixXd design(n, 3);
  design.col(0) = u.matrix();
  design.col(1) = v.matrix();
  design.col(2).setOnes();
  const Eigen::VectorXd squared_norm = (u.square() + v.square()).matrix();
  const Eigen::Vector3d kasa = design.colPivHouseholderQr().solve(-squared_norm);
  Circle circle;
  circle.a = -0.5 * kasa(0);
  circle.b = -0.5 * kasa(1);
  circle.radius = std::sqrt(std::max(circle.a * circle.a + circle.b * circle.b - kasa(2), 0.0));

  // Gauss–Newton on the geometric residuals r_i = d_i − R, with step halving so the cost
  // never grows.
  double cost = geometric_cost(u, v, circle);
  Eigen::MatrixXd jacobian(n, 3);
  Eigen::VectorXd residual(n);
  for (int step = 0; step < kMaxGaussNewtonSteps && std::isfinite(cost); ++step) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double du = u(i) - circle.a, dv = v(i) - circle.b;
      const double distance = std::hypot(du, dv);
      residual(i) = distance - circle.radius;
      // A point on the centre has no defined direction; it only pulls on the radius.
      jacobian(i, 0) = distance > 0 ? -du / distance : 0.0;
      jacobian(i, 1) = distance > 0 ? -dv / distance : 0.0;
      jacobian(i, 2) = -1.0;
    }
    Eigen::Vector3d delta = jacobian.colPivHouseholderQr().solve(-residual);
    bool improved = false;
    for (int halving = 0; halving < 30 && !improved; ++halving, delta *= 0.5) {
      const Circle trial{circle.a + delta(0), circle.b + delta(1), circle.radius + delta(2)};
      const double trial_cost = geometric_cost(u, v, trial);
      if (trial_cost < cost) {
        circle = trial;
        cost = trial_cost;
        improved = true;
      }
    }
    if (!improved || delta.lpNorm<Eigen::Infinity>() < kGaussNewtonStepTolerance) break;
  }

  CircleFit fit;
  fit.centre_x_m = centroid_x + scale_m * circle.a;
  fit.centre_y_m = centroid_y + scale_m * circle.b;
  fit.radius_m = scale_m * circle.radius;
  fit.rms_residual_m = scale_m * std::sqrt(cost / static_cast<double>(n));
  return fit;
}

TurningCircleFigures turning_circle_figures(const ManoeuvreTrace& trace, double steady_from_s,
                                            double steady_to_s) {
  TurningCircleFigures out;
  out.rudder_rad = out.steady_speed_mps = out.steady_u_mps = out.steady_v_mps = kNaN;
  out.steady_yaw_rate_radps = out.steady_heading_rate_radps = out.steady_drift_angle_rad = kNaN;
  out.steady_bank_angle_rad = out.steady_pitch_angle_rad = out.turning_radius_m = kNaN;
  out.circle = nan_circle();
  out.t90_s = out.t180_s = out.advance_m = out.transfer_m = kNaN;
  out.tactical_diameter_m = out.max_advance_m = kNaN;
  if (trace.empty()) return out;
  out.rudder_rad = trace.front().rudder_rad;

  // Steady values: plain means over the samples in [steady_from_s, steady_to_s].
  double speed_sum = 0, u_sum = 0, v_sum = 0, yaw_rate_sum = 0, heading_rate_sum = 0;
  double drift_sum = 0, bank_sum = 0, pitch_sum = 0, horizontal_speed_sum = 0;
  std::vector<double> steady_x_m, steady_y_m;
  for (const ManoeuvreSample& s : trace) {
    if (!(s.t_s >= steady_from_s && s.t_s <= steady_to_s)) continue;
    speed_sum += std::sqrt(s.u_mps * s.u_mps + s.v_mps * s.v_mps + s.w_mps * s.w_mps);
    u_sum += s.u_mps;
    v_sum += s.v_mps;
    yaw_rate_sum += s.r_radps;
    heading_rate_sum += s.heading_rate_radps;
    drift_sum += std::atan2(s.v_mps, s.u_mps);
    bank_sum += s.phi_rad;
    pitch_sum += s.theta_rad;
    horizontal_speed_sum += s.horizontal_speed_mps;
    steady_x_m.push_back(s.x_m);
    steady_y_m.push_back(s.y_m);
  }
  if (!steady_x_m.empty()) {
    const auto count = static_cast<double>(steady_x_m.size());
    out.steady_speed_mps = speed_sum / count;
    out.steady_u_mps = u_sum / count;
    out.steady_v_mps = v_sum / count;
    out.steady_yaw_rate_radps = yaw_rate_sum / count;
    out.steady_heading_rate_radps = heading_rate_sum / count;
    out.steady_drift_angle_rad = drift_sum / count;
    out.steady_bank_angle_rad = bank_sum / count;
    out.steady_pitch_angle_rad = pitch_sum / count;
    const double heading_rate_magnitude = std::abs(out.steady_heading_rate_radps);
    // No steady turn (ψ̇ = 0): no finite radius to report.
    if (heading_rate_magnitude > 0) {
      out.turning_radius_m = (horizontal_speed_sum / count) / heading_rate_magnitude;
    }
    out.circle = fit_circle(steady_x_m, steady_y_m);
  }

  // The turn's direction (+1 starboard, −1 port): the sign of the heading change at the end of
  // the trace, else of the steady heading rate.
  const ManoeuvreSample& first = trace.front();
  double turn_direction = sign(trace.back().psi_rad - first.psi_rad);
  if (turn_direction == 0 && std::isfinite(out.steady_heading_rate_radps)) {
    turn_direction = sign(out.steady_heading_rate_radps);
  }
  if (turn_direction == 0) turn_direction = 1.0;

  // Displacement from the first sample along the initial heading and across it (starboard +).
  const SinCos psi0 = trig::sincos_of(first.psi_rad);
  const double cos_psi0 = psi0.cos, sin_psi0 = psi0.sin;
  const auto along_m = [&](double x, double y) {
    return (x - first.x_m) * cos_psi0 + (y - first.y_m) * sin_psi0;
  };
  const auto across_starboard_m = [&](double x, double y) {
    return -(x - first.x_m) * sin_psi0 + (y - first.y_m) * cos_psi0;
  };

  const HeadingCrossing at90 = first_heading_crossing(trace, 0.5 * kPi);
  const HeadingCrossing at180 = first_heading_crossing(trace, kPi);
  out.t90_s = at90.t_s;
  out.t180_s = at180.t_s;
  if (std::isfinite(at90.t_s)) {
    out.advance_m = along_m(at90.x_m, at90.y_m);
    out.transfer_m = turn_direction * across_starboard_m(at90.x_m, at90.y_m);
  }
  if (std::isfinite(at180.t_s)) {
    out.tactical_diameter_m = turn_direction * across_starboard_m(at180.x_m, at180.y_m);
  }

  // Max advance: over the samples up to t180 (the whole trace if 180° is never reached).
  double max_advance_m = -std::numeric_limits<double>::infinity();
  for (const ManoeuvreSample& s : trace) {
    if (std::isfinite(at180.t_s) && s.t_s > at180.t_s) break;
    max_advance_m = std::max(max_advance_m, along_m(s.x_m, s.y_m));
  }
  out.max_advance_m = max_advance_m;
  return out;
}

ZigZagFigures zigzag_figures(const ManoeuvreTrace& trace, std::span<const double> switch_times_s,
                             double switch_angle_rad, ZigZagPlane plane) {
  ZigZagFigures out;
  out.switch_angle_rad = switch_angle_rad;
  out.switch_times_s.assign(switch_times_s.begin(), switch_times_s.end());
  out.initial_turning_time_s = out.first_overshoot_rad = out.second_overshoot_rad = kNaN;
  out.period_s = out.late_period_s = out.late_overshoot_rad = kNaN;

  const std::size_t switches = switch_times_s.size();
  if (switches >= 3) {
    out.period_s = switch_times_s[2] - switch_times_s[0];
    out.late_period_s = switch_times_s[switches - 1] - switch_times_s[switches - 3];
  }
  if (trace.empty()) return out;
  if (switches >= 1) out.initial_turning_time_s = switch_times_s[0] - trace.front().t_s;

  // The switching angle: heading change from the first sample, or pitch angle [rad].
  const double psi0 = trace.front().psi_rad;
  const auto angle_rad = [&](std::size_t k) {
    return plane == ZigZagPlane::horizontal ? trace[k].psi_rad - psi0 : trace[k].theta_rad;
  };

  const std::size_t last = trace.size() - 1;
  for (std::size_t k = 0; k < switches; ++k) {
    const std::size_t begin = nearest_sample(trace, switch_times_s[k]);
    const std::size_t end = k + 1 < switches ? nearest_sample(trace, switch_times_s[k + 1]) : last;
    if (end <= begin + 1) continue;  // no sample strictly inside

    // The extremum lies on the side the angle is on at the switch (it keeps going that way
    // before the reversed fin turns it back); search that side, so a trace that runs on past
    // the opposite peak after the last switch does not pick that peak.
    double side = sign(angle_rad(begin));
    if (side == 0) {
      std::size_t largest = begin;
      for (std::size_t i = begin; i <= end; ++i) {
        if (std::abs(angle_rad(i)) > std::abs(angle_rad(largest))) largest = i;
      }
      side = sign(angle_rad(largest));
      if (side == 0) continue;
    }
    std::size_t peak = begin;
    for (std::size_t i = begin; i <= end; ++i) {
      if (side * angle_rad(i) > side * angle_rad(peak)) peak = i;
    }
    // Reached only if the angle turned back before the interval ended.
    if (peak == begin || peak == end) continue;

    // Refine with the quadratic through the peak sample and its neighbours (any spacing):
    // p(t) = g0 + slope01 (t − t0) + curvature (t − t0)(t − t1), g = side × angle.
    const double t0 = trace[peak - 1].t_s, t1 = trace[peak].t_s, t2 = trace[peak + 1].t_s;
    const double g0 = side * angle_rad(peak - 1), g1 = side * angle_rad(peak),
                 g2 = side * angle_rad(peak + 1);
    double peak_t_s = t1, peak_value_rad = g1;
    if (t0 < t1 && t1 < t2) {
      const double slope01 = (g1 - g0) / (t1 - t0);
      const double slope12 = (g2 - g1) / (t2 - t1);
      const double curvature = (slope12 - slope01) / (t2 - t0);
      if (curvature < 0) {  // a maximum of g
        const double vertex_t_s = 0.5 * (t0 + t1) - slope01 / (2.0 * curvature);
        if (vertex_t_s >= t0 && vertex_t_s <= t2) {
          peak_t_s = vertex_t_s;
          peak_value_rad =
              g0 + slope01 * (vertex_t_s - t0) + curvature * (vertex_t_s - t0) * (vertex_t_s - t1);
        }
      }
    }
    out.overshoot_rad.push_back(std::abs(peak_value_rad) - switch_angle_rad);
    out.overshoot_time_s.push_back(peak_t_s);
  }

  const std::size_t reached = out.overshoot_rad.size();
  if (reached >= 1) out.first_overshoot_rad = out.overshoot_rad[0];
  if (reached >= 2) {
    out.second_overshoot_rad = out.overshoot_rad[1];
    out.late_overshoot_rad =
        0.5 * (out.overshoot_rad[reached - 1] + out.overshoot_rad[reached - 2]);
  }
  return out;
}

}  // namespace auvsim

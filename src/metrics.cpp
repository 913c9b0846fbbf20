#include "auvsim/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "auvsim/simulation.hpp"
#include "auvsim/util.hpp"

namespace auvsim {

namespace {
/// ∫ f over [a, b] ∩ [t_0, t_n] of the piecewise-linear interpolant of (t_k, f_k).
double integrate(const std::vector<double>& t, const std::vector<double>& f, double a, double b) {
  double sum = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double lo = std::max(a, t[k - 1]), hi = std::min(b, t[k]);
    if (hi <= lo) continue;
    const double span = t[k] - t[k - 1];
    const auto at = [&](double x) { return f[k - 1] + (f[k] - f[k - 1]) * (x - t[k - 1]) / span; };
    sum += 0.5 * (at(lo) + at(hi)) * (hi - lo);
  }
  return sum;
}
}  // namespace

TrackingMetrics tracking_metrics(const std::vector<double>& t, const std::vector<double>& error,
                                 double start_s, double end_s,
                                 const std::vector<double>& segment_starts,
                                 double asse_tail_fraction) {
  TrackingMetrics out;
  if (!(end_s > start_s)) return out;  // empty window (a run shorter than the window start)
  std::vector<double> magnitude(error.size()), weighted(error.size());
  for (std::size_t k = 0; k < error.size(); ++k) {
    magnitude[k] = std::abs(error[k]);
    weighted[k] = t[k] * magnitude[k];
  }
  out.IAE = integrate(t, magnitude, start_s, end_s);
  out.AVE = out.IAE / (end_s - start_s);
  out.ITAE = integrate(t, weighted, start_s, end_s);

  // Segments of constant reference inside the window; the steady part of each is its tail.
  std::vector<double> bounds;
  bounds.reserve(segment_starts.size() + 2);
  bounds.push_back(start_s);
  for (double s : segment_starts) {
    if (s > start_s && s < end_s) bounds.push_back(s);
  }
  bounds.push_back(end_s);
  double tail_integral = 0, tail_time = 0;
  for (std::size_t i = 1; i < bounds.size(); ++i) {
    const double length = bounds[i] - bounds[i - 1];
    const double tail_start = bounds[i] - asse_tail_fraction * length;
    tail_integral += integrate(t, magnitude, tail_start, bounds[i]);
    tail_time += bounds[i] - tail_start;
  }
  out.ASSE = tail_time > 0 ? tail_integral / tail_time : 0.0;
  return out;
}

FinMetrics fin_metrics(const std::vector<double>& t, const std::vector<double>& angle,
                       double max_angle_rad) {
  FinMetrics out;
  if (t.size() < 2) return out;
  const double duration = t.back() - t.front();
  constexpr double kCutoffHz = 1.0;
  const double lowpass_tau = 1.0 / (2.0 * kPi * kCutoffHz);
  double total = 0, high = 0, saturated_time = 0;
  double lowpass = angle.front();
  double previous_high = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double dt = t[k] - t[k - 1];
    total += std::abs(angle[k] - angle[k - 1]);
    lowpass += (1.0 - std::exp(-dt / lowpass_tau)) * (angle[k] - lowpass);
    const double high_part = angle[k] - lowpass;
    high += std::abs(high_part - previous_high);
    previous_high = high_part;
    if (std::abs(angle[k]) >= 0.99 * max_angle_rad) saturated_time += dt;
  }
  out.total_variation_degps = rad_to_deg(total) / duration;
  out.high_frequency_share = total > 0 ? std::min(1.0, high / total) : 0.0;
  out.saturated_fraction = saturated_time / duration;
  return out;
}

namespace {
/// The error series of one axis, with a step reference treated as a discontinuity: where the
/// reference changes between two samples, the sample at the later time is preceded by its
/// left limit (same time, error against the previous reference). Without it the trapezoid
/// rule would turn each step into a one-tick ramp and add Σ|Δref|·dt/2 of error that the
/// vehicle never had (most of a converged run's ASSE).
struct ErrorSeries {
  std::vector<double> t, e;
};
template <typename Error>
ErrorSeries error_series(const std::vector<TraceSample>& trace, const Error& error,
                         double (*reference)(const TraceSample&), bool reference_steps) {
  ErrorSeries out;
  out.t.reserve(trace.size() + 16);
  out.e.reserve(trace.size() + 16);
  for (std::size_t k = 0; k < trace.size(); ++k) {
    const TraceSample& s = trace[k];
    if (reference_steps && k > 0 && reference(s) != reference(trace[k - 1])) {
      out.t.push_back(s.time_s);
      out.e.push_back(error(s, reference(trace[k - 1])));
    }
    out.t.push_back(s.time_s);
    out.e.push_back(error(s, reference(s)));
  }
  return out;
}
double psi_reference(const TraceSample& s) { return s.psi_reference_rad; }
double z_reference(const TraceSample& s) { return s.z_reference_m; }
}  // namespace

RunMetrics compute_metrics(const Scenario& scenario, const std::vector<TraceSample>& trace) {
  const std::size_t n = trace.size();
  std::vector<double> t(n), rudder(n), elevator(n);
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = trace[k].time_s;
    rudder[k] = trace[k].state[kRudder];
    elevator[k] = trace[k].state[kElevator];
  }
  const auto heading_error = [](const TraceSample& s, double reference) {
    return rad_to_deg(wrap_angle(s.state[kPsi] - reference));
  };
  const auto depth_error = [](const TraceSample& s, double reference) {
    return s.state[kZ] - reference;
  };
  // Only step references jump; breakpoint references are continuous and need no left limit.
  const ErrorSeries heading =
      error_series(trace, heading_error, psi_reference,
                   scenario.heading_reference.kind() == ReferenceSchedule::Kind::steps);
  const ErrorSeries depth =
      error_series(trace, depth_error, z_reference,
                   scenario.depth_reference.kind() == ReferenceSchedule::Kind::steps);
  const MetricWindows& w = scenario.metrics;
  const double end = n ? t.back() : 0.0;
  RunMetrics out;
  out.heading_deg =
      tracking_metrics(heading.t, heading.e, w.heading_start_s, std::min(w.heading_end_s, end),
                       scenario.heading_reference.times_s(), w.asse_tail_fraction);
  out.depth_m = tracking_metrics(depth.t, depth.e, w.depth_start_s, std::min(w.depth_end_s, end),
                                 scenario.depth_reference.times_s(), w.asse_tail_fraction);
  const double limit = scenario.vehicle.servo.max_angle_rad;
  out.rudder = fin_metrics(t, rudder, limit);
  out.elevator = fin_metrics(t, elevator, limit);
  return out;
}

}  // namespace auvsim

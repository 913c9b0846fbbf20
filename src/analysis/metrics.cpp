#include "auvsim/analysis/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "auvsim/core/lane_body.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/value_type.hpp"

namespace auvsim {

template <class V>
inline AUVSIM_VALUE_INLINE void TrackingAccumulatorOf<V>::Window::add(double t0, const V& f0,
                                                                      double t1, const V& f1) {
  // ∫ f over [lo, hi] ∩ [t0, t1] of the linear interpolant of (t0, f0), (t1, f1).
  const double a = std::max(lo, t0), b = std::min(hi, t1);
  if (b <= a) return;
  const double span = t1 - t0;
  const auto at = [&](double x) { return f0 + (f1 - f0) * (x - t0) / span; };
  sum = sum + 0.5 * (at(a) + at(b)) * (b - a);
}

template <class V>
TrackingAccumulatorOf<V>::TrackingAccumulatorOf(double start_s, double end_s,
                                                const std::vector<double>& segment_starts,
                                                double asse_tail_fraction)
    : empty_(!(end_s > start_s)), start_s_(start_s), end_s_(end_s) {
  iae_.lo = itae_.lo = start_s;
  iae_.hi = itae_.hi = end_s;
  if (empty_) return;
  // Segments of constant reference inside the window; the steady part of each is its tail.
  std::vector<double> bounds;
  bounds.reserve(segment_starts.size() + 2);
  bounds.push_back(start_s);
  for (double s : segment_starts) {
    if (s > start_s && s < end_s) bounds.push_back(s);
  }
  bounds.push_back(end_s);
  tails_.reserve(bounds.size() - 1);
  for (std::size_t i = 1; i < bounds.size(); ++i) {
    const double length = bounds[i] - bounds[i - 1];
    Window tail;
    tail.lo = bounds[i] - asse_tail_fraction * length;
    tail.hi = bounds[i];
    tails_.push_back(tail);
  }
}

template <class V>
inline AUVSIM_VALUE_INLINE void TrackingAccumulatorOf<V>::add(double t_s, const V& error) {
  const V magnitude = abs_value(error);
  const V weighted = t_s * magnitude;
  if (has_previous_ && !empty_) {
    iae_.add(previous_t_, previous_magnitude_, t_s, magnitude);
    itae_.add(previous_t_, previous_weighted_, t_s, weighted);
    // Tails are in time order: skip those that ended before this interval, stop at the first
    // that starts after it (neither would add anything).
    while (first_open_tail_ < tails_.size() && tails_[first_open_tail_].hi <= previous_t_) {
      ++first_open_tail_;
    }
    for (std::size_t i = first_open_tail_; i < tails_.size() && tails_[i].lo < t_s; ++i) {
      tails_[i].add(previous_t_, previous_magnitude_, t_s, magnitude);
    }
  }
  has_previous_ = true;
  previous_t_ = t_s;
  previous_magnitude_ = magnitude;
  previous_weighted_ = weighted;
}

template <class V>
TrackingMetrics TrackingAccumulatorOf<V>::result(std::size_t lane) const {
  TrackingMetrics out;
  if (empty_) return out;  // empty window (a run shorter than the window start)
  out.IAE = lane_value(iae_.sum, lane);
  out.AVE = out.IAE / (end_s_ - start_s_);
  out.ITAE = lane_value(itae_.sum, lane);
  double tail_integral = 0, tail_time = 0;
  for (const Window& tail : tails_) {
    tail_integral += lane_value(tail.sum, lane);
    tail_time += tail.hi - tail.lo;
  }
  out.ASSE = tail_time > 0 ? tail_integral / tail_time : 0.0;
  return out;
}

template <class V>
inline AUVSIM_VALUE_INLINE void FinAccumulatorOf<V>::add(double t_s, const V& angle_rad) {
  if (count_++ == 0) {
    first_t_ = previous_t_ = t_s;
    previous_angle_ = lowpass_ = angle_rad;
    return;
  }
  const double lowpass_tau = 1.0 / (2.0 * kPi * FinMetrics::kHighFrequencyCutoff_Hz);
  const double dt = t_s - previous_t_;
  total_ = total_ + abs_value(angle_rad - previous_angle_);
  // The tick's length repeats, up to the rounding of k·T − (k−1)·T: one exp per length, lengths
  // within 1e-9 relative of the last counted as it.
  if (!(std::abs(dt - lowpass_dt_) <= 1e-9 * lowpass_dt_)) {
    lowpass_dt_ = dt;
    lowpass_alpha_ = 1.0 - std::exp(-dt / lowpass_tau);
  }
  lowpass_ = lowpass_ + lowpass_alpha_ * (angle_rad - lowpass_);
  const V high_part = angle_rad - lowpass_;
  high_ = high_ + abs_value(high_part - previous_high_);
  previous_high_ = high_part;
  const Mask<V> saturated =
      mask_of<V>(abs_value(angle_rad) >= FinMetrics::kSaturationShare * max_angle_rad_);
  saturated_time_ = select(saturated, saturated_time_ + dt, saturated_time_);
  previous_t_ = t_s;
  previous_angle_ = angle_rad;
}

template <class V>
FinMetrics FinAccumulatorOf<V>::result(std::size_t lane) const {
  FinMetrics out;
  if (count_ < 2) return out;
  const double duration = previous_t_ - first_t_;
  const double total = lane_value(total_, lane);
  out.total_variation_degps = rad_to_deg(total) / duration;
  out.high_frequency_share = total > 0 ? std::min(1.0, lane_value(high_, lane) / total) : 0.0;
  out.saturated_fraction = lane_value(saturated_time_, lane) / duration;
  return out;
}

template <class V>
MetricsAccumulatorOf<V>::MetricsAccumulatorOf(const MetricsSpec& spec, double run_end_s)
    : spec_(spec),
      run_end_s_(run_end_s),
      heading_(spec.heading_start_s, std::min(spec.heading_end_s, run_end_s),
               spec.heading_reference_times_s, spec.asse_tail_fraction),
      depth_(spec.depth_start_s, std::min(spec.depth_end_s, run_end_s),
             spec.depth_reference_times_s, spec.asse_tail_fraction),
      rudder_(spec.rudder_max_angle_rad),
      elevator_(spec.elevator_max_angle_rad) {}

template <class V>
inline AUVSIM_VALUE_INLINE void MetricsAccumulatorOf<V>::add(double t,
                                                             const MetricsSampleOf<V>& r) {
  const auto heading_error = [&](const V& reference) {
    return rad_to_deg_value(wrap_angle_value(r.psi_rad - reference));
  };
  const auto depth_error = [&](const V& reference) { return r.z_m - reference; };
  if (has_previous_ && spec_.heading_reference_steps &&
      any_of(mask_of<V>(r.psi_reference_rad != previous_psi_reference_))) {
    heading_.add(t, heading_error(previous_psi_reference_));
  }
  heading_.add(t, heading_error(r.psi_reference_rad));
  if (has_previous_ && spec_.depth_reference_steps &&
      any_of(mask_of<V>(r.z_reference_m != previous_z_reference_))) {
    depth_.add(t, depth_error(previous_z_reference_));
  }
  depth_.add(t, depth_error(r.z_reference_m));
  rudder_.add(t, r.rudder_rad);
  elevator_.add(t, r.elevator_rad);
  has_previous_ = true;
  previous_psi_reference_ = r.psi_reference_rad;
  previous_z_reference_ = r.z_reference_m;
}

template <class V>
RunMetrics MetricsAccumulatorOf<V>::result(std::size_t lane) const {
  return {heading_.result(lane), depth_.result(lane), rudder_.result(lane), elevator_.result(lane),
          PathSummary{}};
}

template class TrackingAccumulatorOf<double>;
template class FinAccumulatorOf<double>;
template class MetricsAccumulatorOf<double>;
template class TrackingAccumulatorOf<trig::f64x8>;
template class FinAccumulatorOf<trig::f64x8>;
template class MetricsAccumulatorOf<trig::f64x8>;

namespace {
using Lanes = trig::f64x8;
void add_sse2(MetricsAccumulatorOf<Lanes>& m, double t, const MetricsSampleOf<Lanes>& s) {
  m.add(t, s);
}
AUVSIM_LANE_TARGET("avx2")
void add_avx2(MetricsAccumulatorOf<Lanes>& m, double t, const MetricsSampleOf<Lanes>& s) {
  m.add(t, s);
}
AUVSIM_LANE_TARGET("avx512f")
void add_avx512(MetricsAccumulatorOf<Lanes>& m, double t, const MetricsSampleOf<Lanes>& s) {
  m.add(t, s);
}
}  // namespace

void add_in_lanes(MetricsAccumulatorOf<trig::f64x8>& metrics, double t_s,
                  const MetricsSampleOf<trig::f64x8>& sample, LaneBody body) {
  run_lane_body(
      body, "add_in_lanes", [&] { add_sse2(metrics, t_s, sample); },
      [&] { add_avx2(metrics, t_s, sample); }, [&] { add_avx512(metrics, t_s, sample); });
}

TrackingMetrics tracking_metrics(const std::vector<double>& t, const std::vector<double>& error,
                                 double start_s, double end_s,
                                 const std::vector<double>& segment_starts,
                                 double asse_tail_fraction) {
  TrackingAccumulator accumulator(start_s, end_s, segment_starts, asse_tail_fraction);
  for (std::size_t k = 0; k < t.size() && k < error.size(); ++k) accumulator.add(t[k], error[k]);
  return accumulator.result();
}

FinMetrics fin_metrics(const std::vector<double>& t, const std::vector<double>& angle,
                       double max_angle_rad) {
  FinAccumulator accumulator(max_angle_rad);
  for (std::size_t k = 0; k < t.size() && k < angle.size(); ++k) accumulator.add(t[k], angle[k]);
  return accumulator.result();
}

namespace {
#define AUVSIM_METRIC(name, unit, member)                     \
  RunMetricField {                                            \
    name, unit, [](const RunMetrics& m) { return m.member; }, \
        [](RunMetrics& m, double value) { m.member = value; } \
  }
const RunMetricField kRunMetricFields[] = {
    AUVSIM_METRIC("heading_IAE", "deg·s", heading_deg.IAE),
    AUVSIM_METRIC("heading_AVE", "deg", heading_deg.AVE),
    AUVSIM_METRIC("heading_ITAE", "deg·s²", heading_deg.ITAE),
    AUVSIM_METRIC("heading_ASSE", "deg", heading_deg.ASSE),
    AUVSIM_METRIC("depth_IAE", "m·s", depth_m.IAE),
    AUVSIM_METRIC("depth_AVE", "m", depth_m.AVE),
    AUVSIM_METRIC("depth_ITAE", "m·s²", depth_m.ITAE),
    AUVSIM_METRIC("depth_ASSE", "m", depth_m.ASSE),
    AUVSIM_METRIC("rudder_TV", "deg/s", rudder.total_variation_degps),
    AUVSIM_METRIC("rudder_saturated", "-", rudder.saturated_fraction),
    AUVSIM_METRIC("rudder_hf_share", "-", rudder.high_frequency_share),
    AUVSIM_METRIC("elevator_TV", "deg/s", elevator.total_variation_degps),
    AUVSIM_METRIC("elevator_saturated", "-", elevator.saturated_fraction),
    AUVSIM_METRIC("elevator_hf_share", "-", elevator.high_frequency_share),
};
const RunMetricField kPathMetricFields[] = {
    AUVSIM_METRIC("path_cross_track_RMS", "m", path.cross_track_rms_m),
    AUVSIM_METRIC("path_cross_track_max", "m", path.cross_track_max_m),
    AUVSIM_METRIC("path_vertical_RMS", "m", path.vertical_track_rms_m),
    AUVSIM_METRIC("path_completion_time", "s", path.completion_time_s),
};
#undef AUVSIM_METRIC
}  // namespace

std::span<const RunMetricField> path_metric_fields() { return kPathMetricFields; }

std::span<const RunMetricField> run_metric_fields() { return kRunMetricFields; }

std::vector<double> run_metric_values(const RunMetrics& metrics) {
  std::vector<double> out;
  out.reserve(std::size(kRunMetricFields));
  for (const RunMetricField& field : kRunMetricFields) out.push_back(field.get(metrics));
  return out;
}

RunMetrics compute_metrics(const MetricsSpec& spec, const std::vector<LogRecord>& trace) {
  MetricsAccumulator accumulator(spec, trace.empty() ? 0.0 : trace.back().time_s);
  for (const LogRecord& record : trace) accumulator.on_tick(record);
  return accumulator.result();
}

}  // namespace auvsim

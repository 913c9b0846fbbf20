// Tracking and actuator metrics (paper Section 4.3 plus fin activity and saturation), computed
// as streaming accumulators: a run feeds them tick by tick and needs no stored trace.
// Definitions in docs/metrics.md. Heading errors are in degrees, depth errors in metres.
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "auvsim/core/lane_body.hpp"
#include "auvsim/core/value_type.hpp"
#include "auvsim/sim/record.hpp"

namespace auvsim {

struct TrackingMetrics {
  double IAE = 0;   ///< ∫|e| dt over the window [unit·s]
  double AVE = 0;   ///< IAE / window length [unit]
  double ITAE = 0;  ///< ∫ t|e| dt, absolute time [unit·s²]
  double ASSE = 0;  ///< mean |e| over the steady tail of each reference segment [unit]
};

struct FinMetrics {
  /// A fin counts as saturated at |δ| ≥ this share of δ_max.
  static constexpr double kSaturationShare = 0.99;
  /// The split between slow and fast fin motion of high_frequency_share [Hz].
  static constexpr double kHighFrequencyCutoff_Hz = 1.0;

  double total_variation_degps = 0;  ///< Σ|Δδ| / duration [deg/s]
  /// Share of the fin signal's variation above 1 Hz: TV(δ − lowpass₁Hz(δ)) / TV(δ), in [0, 1].
  /// High for chattering, but also for a few quick servo steps: read it with the total variation.
  double high_frequency_share = 0;
  double saturated_fraction = 0;  ///< fraction of time with |δ| ≥ 0.99 δ_max
};

/// The scalar path-following metrics of a run (analysis/path_metrics.hpp has the whole set);
/// NaN, all of them, for a run that followed no path.
struct PathSummary {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  double cross_track_rms_m = kNone;
  double cross_track_max_m = kNone;
  double vertical_track_rms_m = kNone;
  double waypoints_reached = kNone;  ///< of the waypoints after the first
  double completion_time_s = kNone;  ///< NaN also where the last waypoint was not reached
};

struct RunMetrics {
  TrackingMetrics heading_deg;
  TrackingMetrics depth_m;
  FinMetrics rudder;
  FinMetrics elevator;
  /// Filled where the run's law follows a path (simulate(), simulate_lockstep()).
  PathSummary path;
};

/// One number of RunMetrics by name: the flat view that campaign stores, reports, the Python
/// store columns and the step-convergence checks share, so the list is written once.
struct RunMetricField {
  std::string_view name;  ///< "heading_IAE", …, "elevator_hf_share" (store columns, campaign files)
  std::string_view unit;
  double (*get)(const RunMetrics&);
  void (*set)(RunMetrics&, double);
};
/// Heading IAE/AVE/ITAE/ASSE, depth the same, then rudder and elevator: total variation,
/// saturated fraction, high-frequency share.
std::span<const RunMetricField> run_metric_fields();
/// The path-following ones (path_cross_track_RMS [m], path_cross_track_max [m],
/// path_vertical_RMS [m], path_completion_time [s], NaN where the last waypoint was not
/// reached): NaN for a run that followed no path, so kept apart from the list above, which
/// every run fills. Lower is better for each, as for the others.
std::span<const RunMetricField> path_metric_fields();
/// The metrics as numbers, in the order of run_metric_fields().
std::vector<double> run_metric_values(const RunMetrics& metrics);

/// IAE, AVE, ITAE and ASSE of an error signal e(t_k) fed in time order: trapezoidal rule over
/// [start, end] on the piecewise-linear interpolant of the samples. `segment_starts` are the
/// times the reference changes (ASSE averages the last `asse_tail_fraction` of each segment).
///
/// Written over the value type of its errors (core/value_type.hpp): TrackingAccumulator for one
/// run, TrackingAccumulatorOf<V> for the runs of a lockstep block that share their window,
/// segments and tick times (a lane each; the times are the block's).
template <class V>
class alignas(sizeof(V)) TrackingAccumulatorOf {
 public:
  TrackingAccumulatorOf(double start_s, double end_s, const std::vector<double>& segment_starts,
                        double asse_tail_fraction);
  /// The next sample. A step reference is a discontinuity: feed the left limit (same time,
  /// error against the previous reference) before the sample itself.
  void add(double t_s, const V& error);
  /// The metrics of lane `lane` (of the run, for a double).
  TrackingMetrics result(std::size_t lane = 0) const;

 private:
  /// ∫ f over a window, one trapezoid at a time.
  struct alignas(sizeof(V)) Window {
    double lo = 0, hi = 0;
    V sum{};
    void add(double t0, const V& f0, double t1, const V& f1);
  };
  bool empty_;  ///< end ≤ start: all metrics are 0
  double start_s_, end_s_;
  Window iae_, itae_;
  std::vector<Window> tails_;
  std::size_t first_open_tail_ = 0;
  bool has_previous_ = false;
  double previous_t_ = 0;
  V previous_magnitude_{}, previous_weighted_{};
};
using TrackingAccumulator = TrackingAccumulatorOf<double>;

/// Fin activity of a fin angle series [rad] with limit max_angle_rad, fed in time order; over
/// the value type as TrackingAccumulatorOf (the tick times shared by the lanes).
template <class V>
class alignas(sizeof(V)) FinAccumulatorOf {
 public:
  explicit FinAccumulatorOf(double max_angle_rad) : max_angle_rad_(V{} + max_angle_rad) {}
  void add(double t_s, const V& angle_rad);
  FinMetrics result(std::size_t lane = 0) const;

 private:
  V max_angle_rad_;
  std::size_t count_ = 0;
  double first_t_ = 0, previous_t_ = 0;
  V previous_angle_{};
  V total_{}, high_{}, saturated_time_{};
  V lowpass_{}, previous_high_{};
  double lowpass_dt_ = -1, lowpass_alpha_ = 0;  ///< the low-pass factor of the last tick length
};
using FinAccumulator = FinAccumulatorOf<double>;

/// What the metrics of a run need to know before it starts.
struct MetricsSpec {
  double heading_start_s = 0, heading_end_s = 120;  ///< window; end clipped to the run
  double depth_start_s = 0, depth_end_s = 200;
  double asse_tail_fraction = 0.5;
  std::vector<double> heading_reference_times_s;  ///< segment starts of each reference
  std::vector<double> depth_reference_times_s;
  /// Only step references jump; breakpoint references are continuous and need no left limit.
  bool heading_reference_steps = true;
  bool depth_reference_steps = true;
  /// Each fin's angle limit [rad], for its saturated share.
  double rudder_max_angle_rad = 0;
  double elevator_max_angle_rad = 0;
  bool operator==(const MetricsSpec&) const = default;
};

/// What the metrics take from a tick's log record, over the value type.
template <class V>
struct alignas(sizeof(V)) MetricsSampleOf {
  V psi_rad{}, psi_reference_rad{};  ///< ψ (continuous) and the reported ψ_d
  V z_m{}, z_reference_m{};          ///< z and the reported z_d
  V rudder_rad{}, elevator_rad{};    ///< fin angles reached
  /// Its fields, for set_lane (core/value_type.hpp).
  static auto lane_fields(auto& s) {
    return std::tie(s.psi_rad, s.psi_reference_rad, s.z_m, s.z_reference_m, s.rudder_rad,
                    s.elevator_rad);
  }
};

/// All metrics of a run from its ticks, over the value type: MetricsAccumulator's arithmetic
/// for one run, or for the runs of a lockstep block with one MetricsSpec, run end and tick
/// times, a lane each. The heading error is wrap(ψ − ψ_d) in degrees, wrapped to
/// (−180°, 180°]; errors are measured against the scheduled reference (not a prefiltered one).
/// Where a step reference changes between two ticks, the later tick is preceded by its left
/// limit (same time, error against the previous reference): without it the trapezoid rule
/// would turn each step into a one-tick ramp and add Σ|Δref|·dt/2 of error that the vehicle
/// never had. (In lanes the left limit is fed to every lane where one lane's reference
/// changes: in the others it is the sample itself, a zero-length interval, which adds nothing.)
template <class V>
class alignas(sizeof(V)) MetricsAccumulatorOf {
 public:
  MetricsAccumulatorOf(const MetricsSpec& spec, double run_end_s);
  void add(double t_s, const MetricsSampleOf<V>& sample);
  /// The metrics of lane `lane` (of the run, for a double); the path summary is left empty.
  RunMetrics result(std::size_t lane = 0) const;
  const MetricsSpec& spec() const { return spec_; }
  double run_end_s() const { return run_end_s_; }

 private:
  MetricsSpec spec_;
  double run_end_s_;
  TrackingAccumulatorOf<V> heading_, depth_;
  FinAccumulatorOf<V> rudder_, elevator_;
  bool has_previous_ = false;
  V previous_psi_reference_{}, previous_z_reference_{};
};

/// All metrics of a run as a sink (MetricsAccumulatorOf<double> fed from each LogRecord).
class MetricsAccumulator final : public TickSink {
 public:
  MetricsAccumulator(const MetricsSpec& spec, double run_end_s) : metrics_(spec, run_end_s) {}
  void on_tick(const LogRecord& record) override { metrics_.add(record.time_s, sample_of(record)); }
  RunMetrics result() const { return metrics_.result(); }
  const MetricsSpec& spec() const { return metrics_.spec(); }
  double run_end_s() const { return metrics_.run_end_s(); }
  /// What the metrics take from a log record.
  static MetricsSampleOf<double> sample_of(const LogRecord& r) {
    return {r.vehicle.psi_rad, r.psi_reference_rad,  r.vehicle.z_m,
            r.z_reference_m,   r.vehicle.rudder_rad, r.vehicle.elevator_rad};
  }

 private:
  MetricsAccumulatorOf<double> metrics_;
};

/// metrics.add(t_s, sample) compiled for the lane body `body` (core/lane_body.hpp): speed only,
/// every body gives the same bits.
void add_in_lanes(MetricsAccumulatorOf<trig::f64x8>& metrics, double t_s,
                  const MetricsSampleOf<trig::f64x8>& sample, LaneBody body);

extern template class TrackingAccumulatorOf<double>;
extern template class FinAccumulatorOf<double>;
extern template class MetricsAccumulatorOf<double>;

/// Tracking metrics of a whole error series (feeds a TrackingAccumulator).
TrackingMetrics tracking_metrics(const std::vector<double>& times_s,
                                 const std::vector<double>& error, double start_s, double end_s,
                                 const std::vector<double>& segment_starts,
                                 double asse_tail_fraction);

/// Activity metrics of a whole fin angle series [rad] (feeds a FinAccumulator).
FinMetrics fin_metrics(const std::vector<double>& times_s, const std::vector<double>& angle_rad,
                       double max_angle_rad);

/// All metrics of a stored trace (feeds a MetricsAccumulator; the run ends at the last record).
RunMetrics compute_metrics(const MetricsSpec& spec, const std::vector<LogRecord>& trace);

}  // namespace auvsim

// Tracking and actuator metrics (paper Section 4.3 plus fin activity and saturation).
// Definitions in docs/metrics.md. Heading errors are in degrees, depth errors in metres.
#pragma once

#include <vector>

#include "auvsim/scenario.hpp"

namespace auvsim {

struct TraceSample;

struct TrackingMetrics {
  double IAE = 0;   ///< ∫|e| dt over the window [unit·s]
  double AVE = 0;   ///< IAE / window length [unit]
  double ITAE = 0;  ///< ∫ t|e| dt, absolute time [unit·s²]
  double ASSE = 0;  ///< mean |e| over the steady tail of each reference segment [unit]
};

struct FinMetrics {
  double total_variation_degps = 0;  ///< Σ|Δδ| / duration [deg/s]
  /// Share of the fin signal's variation above 1 Hz: TV(δ − lowpass₁Hz(δ)) / TV(δ), in [0, 1].
  /// High for chattering, but also for a few quick servo steps: read it with the total variation.
  double high_frequency_share = 0;
  double saturated_fraction = 0;  ///< fraction of time with |δ| ≥ 0.99 δ_max
};

struct RunMetrics {
  TrackingMetrics heading_deg;
  TrackingMetrics depth_m;
  FinMetrics rudder;
  FinMetrics elevator;
};

/// Tracking metrics of an error series e(t_k) sampled at times t_k (trapezoidal rule), over
/// [start, end]. `segment_starts` are the times the reference changes (for ASSE).
TrackingMetrics tracking_metrics(const std::vector<double>& times_s,
                                 const std::vector<double>& error, double start_s, double end_s,
                                 const std::vector<double>& segment_starts,
                                 double asse_tail_fraction);

/// Activity metrics of a fin angle series [rad] with limit max_angle_rad.
FinMetrics fin_metrics(const std::vector<double>& times_s, const std::vector<double>& angle_rad,
                       double max_angle_rad);

/// All metrics of a run. The heading error is wrapped to (−180°, 180°]; errors are measured
/// against the scenario's reference (not a prefiltered one).
RunMetrics compute_metrics(const Scenario& scenario, const std::vector<TraceSample>& trace);

}  // namespace auvsim

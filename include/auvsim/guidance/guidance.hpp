// The guidance block of the loop: each control tick it takes what the vehicle measures (time,
// position, attitude, velocities) and says what the controllers track
//   ψ_d, ψ̇_d, ψ̈_d  (heading)      z_d, ż_d, z̈_d  (depth, NED)
// and what the vehicle is measured against (the reported references: logged as psi_ref/z_ref
// and used by the metrics), plus its own named log fields (a cross-track error, an active leg,
// a crab-angle estimate) that reach every LogRecord, the trace columns and Python.
//
//   Measurement ──▶ Guidance::update ──▶ GuidanceOutput ──▶ heading / depth controllers
//                                             └──▶ LogRecord (references, guidance_log)
//
// One Guidance object runs per Autopilot (control/autopilot.hpp). The reference schedules with
// their prefilters are one implementation (guidance/schedule_guidance.hpp); a user's own law,
// in C++ or in Python, is installed with Autopilot::set_guidance. A law must not allocate in
// update().
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/guidance/reference.hpp"
#include "auvsim/model/vehicle_model.hpp"

namespace auvsim {

/// One log field of a guidance law: its trace column name with the unit in it
/// ("cross_track_m", "leg"), the unit alone ("-" for none) and a one-line meaning.
struct GuidanceLogField {
  std::string name;
  std::string unit;
  std::string description;
};

/// The values of a guidance law's log fields at one tick, in the order of its log_fields().
/// Fixed capacity, so a LogRecord stays a plain value and the loop does not allocate.
struct GuidanceLogValues {
  static constexpr std::size_t kMaxFields = 8;
  std::array<double, kMaxFields> values{};
  std::size_t count = 0;

  std::span<const double> view() const { return {values.data(), count}; }
};

/// What the controllers track at one tick, and what the run is measured against.
struct GuidanceOutput {
  /// ψ_d [rad] and z_d [m, NED] with their rates as the controllers receive them (after any
  /// smoothing or prefilter the law applies).
  ReferenceSample heading_tracked;
  ReferenceSample depth_tracked;
  /// The references as the law reports them (before such a prefilter): logged as psi_ref /
  /// z_ref, and the errors of the heading and depth metrics are taken against them.
  ReferenceSample heading_reported;
  ReferenceSample depth_reported;
  /// θ_d [rad, nose up] with its rates, for a law that steers the pitch itself (3-D guidance):
  /// the depth controller then tracks it with its pitch loop (DepthController::update_pitch)
  /// instead of making its own θ_d from z_d. None for the other laws.
  std::optional<ReferenceSample> pitch_tracked;
  GuidanceLogValues log;
};

/// Where a law's references change, known before the run: the segment starts the metrics'
/// ASSE averages over (docs/metrics.md), and whether the changes are steps (a discontinuity,
/// whose left limit the metrics take) or continuous. No segments: one segment, the window.
struct ReferenceSegments {
  std::vector<double> heading_starts_s;
  std::vector<double> depth_starts_s;
  bool heading_steps = true;
  bool depth_steps = true;
};

/// Why a law's log fields cannot be trace columns, or "" when they can: at most
/// GuidanceLogValues::kMaxFields, each name a lower-case identifier ([a-z][a-z0-9_]*), no name
/// twice.
std::string guidance_log_fields_problem(std::span<const GuidanceLogField> fields);

class Guidance {
 public:
  virtual ~Guidance() = default;
  /// Back to the state before the first update (filters, integrals, the active leg).
  virtual void reset() = 0;
  /// One control tick at m.time_s of length dt_s. Must not allocate.
  virtual GuidanceOutput update(const Measurement& m, double dt_s) = 0;
  /// The law's own log fields (at most GuidanceLogValues::kMaxFields; none by default).
  virtual std::span<const GuidanceLogField> log_fields() const { return {}; }
  /// Where the references change (for the metrics); none by default.
  virtual ReferenceSegments reference_segments() const { return {}; }
  virtual std::string_view name() const = 0;
};

}  // namespace auvsim

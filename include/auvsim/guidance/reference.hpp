// Reference schedules for heading and depth: steps at given times, or a piecewise-linear
// breakpoint list, and the optional first-order prefilter. Values are in internal units (rad
// for heading, m NED for depth).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "auvsim/core/filters.hpp"
#include "auvsim/core/parameter_block.hpp"
#include "auvsim/core/parameters.hpp"
#include "auvsim/guidance/path.hpp"

namespace auvsim {

/// A reference signal and its first two time derivatives at the current tick.
struct ReferenceSample {
  double value = 0;  ///< ψ_d [rad] or z_d [m, NED]
  double rate = 0;   ///< first derivative [rad/s] or [m/s]
  double accel = 0;  ///< second derivative [rad/s²] or [m/s²]
};

class ReferenceSchedule {
 public:
  enum class Kind {
    steps,        ///< value[i] holds from times[i] until times[i+1]; rates are zero
    breakpoints,  ///< linear between (times[i], value[i]); held after the last
  };

  ReferenceSchedule() = default;
  /// Throws InvalidParameterError unless check() accepts the lists.
  ReferenceSchedule(Kind kind, std::vector<double> times_s, std::vector<double> values);

  /// The rules on the lists (keys "times_s" and "values"): at least one entry, as many values
  /// as times, times finite, ≥ 0 and strictly increasing, values finite.
  static std::optional<ParameterError> check(const std::vector<double>& times_s,
                                             const std::vector<double>& values);

  /// Value and derivatives at time t. Before the first time the first value holds.
  ReferenceSample sample(double t_s) const {
    std::size_t segment = kNoSegment;
    return sample(t_s, segment);
  }
  /// sample(t_s) for a caller whose times mostly stay in one segment (a run's ticks): `segment`
  /// is the breakpoint the last call found, checked first and updated (any value is valid: a
  /// wrong one costs a search, never a different result).
  ReferenceSample sample(double t_s, std::size_t& segment) const;
  static constexpr std::size_t kNoSegment = static_cast<std::size_t>(-1);
  Kind kind() const { return kind_; }
  const std::vector<double>& times_s() const { return times_; }
  const std::vector<double>& values() const { return values_; }

 private:
  Kind kind_ = Kind::steps;
  std::vector<double> times_{0.0};
  std::vector<double> values_{0.0};
};

/// An optional first-order prefilter on a reference (τ ṙ_f + r_f = r). It is not in the paper;
/// it exists as a named option so that its effect can be shown. 0 = off.
struct ReferencePrefilter {
  double time_constant_s = 0;
};

/// The prefilter at run time: at each tick the filtered value, rate and acceleration
///   r_f,  ṙ_f = (r − r_f)/τ,  r̈_f = (ṙ − ṙ_f)/τ
/// then r_f advanced over the tick with r held (FirstOrderFilter). Pass-through when τ = 0.
class ReferenceFilter {
 public:
  explicit ReferenceFilter(const ReferencePrefilter& config)
      : time_constant_s_(config.time_constant_s),
        filter_(config.time_constant_s > 0 ? config.time_constant_s : 1.0) {}
  void reset() { filter_.reset(); }
  ReferenceSample apply(const ReferenceSample& raw, double dt_s) {
    if (time_constant_s_ <= 0) return raw;
    const double value = filter_.sample(raw.value);
    const double rate = filter_.rate();
    filter_.advance(dt_s);
    return {value, rate, (raw.rate - rate) / time_constant_s_};
  }

 private:
  double time_constant_s_;
  FirstOrderFilter filter_;
};

/// The parameters of every registered guidance law, by law name (guidance/guidance_registry.hpp);
/// a law never written holds its registered defaults.
class GuidanceLawParameters : public NamedBlocks {
 public:
  GuidanceLawParameters();
};

/// What the guidance stage of the Autopilot (control/autopilot.hpp) runs: the law by name
/// (guidance/guidance_registry.hpp; "schedule", the paper's, by default) with its parameters,
/// and the heading and depth schedules with their prefilters, which the schedule law follows
/// and another law may use or ignore.
struct ReferenceGuidance {
  ReferenceSchedule heading;  ///< ψ_d [rad]
  ReferenceSchedule depth;    ///< z_d [m, NED]
  ReferencePrefilter heading_prefilter;
  ReferencePrefilter depth_prefilter;
  std::string law = "schedule";
  GuidanceLawParameters law_parameters;
  /// The waypoints a path-following law follows ([guidance.path]); empty for the schedules.
  Path path;
};

}  // namespace auvsim

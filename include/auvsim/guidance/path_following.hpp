// What every path-following law shares (docs/guidance.md): the active leg of the scenario's
// path (guidance/path.hpp) and its switching, the depth reference from the path, the heading
// reference kept continuous and optionally smoothed, and the log fields. Each tick:
//
//   geometry  s, y_e, π_k, z_p(s), z_e of the measured position against leg k
//   switch    while leg k is reached (circle or along-track rule) and k is not the last: k+1
//             (logged as `leg`; analysis/path_metrics.hpp takes the switch times from it); past
//             the last waypoint the last leg is held (its course)
//   heading   ψ_d = steer(...) from the law (LOS, ILOS, ALOS), unwrapped to within π of the
//             previous ψ_d, then through the scenario's heading prefilter (τ_ψ = 0: none) —
//             the smoother that keeps ψ_d from jumping at a switch
//   depth     z_d = z_p(s) on the active leg, through the depth prefilter
//
// Reported and tracked references: the reported ψ_d, z_d are the law's before the prefilters
// (logged as psi_ref, z_ref; the heading and depth metrics are taken against them), the tracked
// ones after. Rates are 0 unless a prefilter gives them (the laws' ψ_d moves slowly; MSS feeds
// a LOS observer instead, see docs/guidance.md).
#pragma once

#include <any>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "auvsim/guidance/guidance.hpp"
#include "auvsim/guidance/guidance_registry.hpp"
#include "auvsim/guidance/path.hpp"
#include "auvsim/guidance/reference.hpp"

namespace auvsim {

/// How many log fields every path-following law writes first (trace columns; the law's own
/// follow).
inline constexpr std::size_t kPathLogFieldCount = 6;

/// What a path-following law steers by: ψ_d [rad] (any branch) and, for a 3-D law, θ_d [rad,
/// nose up] (NaN: none, the depth law follows z_p(s)).
struct Steering {
  double heading_rad = 0;
  double pitch_rad = std::numeric_limits<double>::quiet_NaN();
};

class PathFollowingGuidance : public Guidance {
 public:
  /// Throws InvalidParameterError (keys "guidance.path.…") for a path check_path refuses.
  PathFollowingGuidance(const ReferenceGuidance& config, std::string_view name,
                        std::vector<GuidanceLogField> own_fields);

  void reset() final;
  GuidanceOutput update(const Measurement& m, double dt_s) final;
  std::span<const GuidanceLogField> log_fields() const final { return fields_; }
  ReferenceSegments reference_segments() const final;
  std::string_view name() const final { return name_; }

 protected:
  /// The law's ψ_d [rad] (any branch; it is unwrapped afterwards) and, for a 3-D law, θ_d, from
  /// the geometry against the active leg; writes its own log values into `own_log` (as many as its
  /// own fields). Called once per tick, after any switch. Must not allocate.
  virtual Steering steer(const LegGeometry& geometry, const Measurement& m, double dt_s,
                         std::span<double> own_log) = 0;
  /// Back to the law's state before the first tick.
  virtual void reset_law() = 0;

 private:
  Path path_;
  std::string name_;
  std::vector<GuidanceLogField> fields_;
  ReferenceFilter heading_prefilter_;
  ReferenceFilter depth_prefilter_;
  std::size_t leg_ = 0;
  bool started_ = false;
  double previous_psi_d_rad_ = 0;
};

/// The line-of-sight heading toward the point Δ ahead on the leg, the cross-track error shifted
/// by `shift_m`: π_k − atan((y_e + shift) / Δ) [rad].
inline double los_heading_rad(const LegGeometry& g, double lookahead_m, double shift_m = 0) {
  return g.path_angle_rad - std::atan((g.cross_track_m + shift_m) / lookahead_m);
}

/// The lookahead distance Δ of a LOS-family law's parameter struct P (its member lookahead_m),
/// one table entry for all of them.
template <class P>
constexpr Parameter<P> lookahead_parameter() {
  return real_parameter<&P::lookahead_m>("lookahead_m", "m", Range::positive(),
                                         "Δ, the lookahead distance along the leg");
}

/// Whether the steering rule `Law` gives a pitch reference: its steer returns a Steering, not a
/// heading alone.
template <class Law>
inline constexpr bool kLawGivesPitch =
    std::is_same_v<decltype(std::declval<Law&>().steer(
                       std::declval<const typename Law::Parameters&>(),
                       std::declval<const LegGeometry&>(), std::declval<const Measurement&>(), 0.0,
                       std::span<double>{})),
                   Steering>;

/// A path-following law from its steering rule `Law`: a struct of the law's state (its members'
/// initial values are the state before the first tick, so a reset is Law{}) with `Parameters` (a
/// parameter struct with a parameters() table) and `steer(parameters, geometry, m, dt_s,
/// own_log)` returning ψ_d [rad] or a Steering (as PathFollowingGuidance::steer).
template <class Law>
class PathLawGuidance final : public PathFollowingGuidance {
 public:
  PathLawGuidance(const ReferenceGuidance& config, std::string_view name,
                  std::vector<GuidanceLogField> own_fields,
                  const typename Law::Parameters& parameters)
      : PathFollowingGuidance(config, name, std::move(own_fields)), parameters_(parameters) {}

 private:
  Steering steer(const LegGeometry& g, const Measurement& m, double dt_s,
                 std::span<double> own_log) override {
    if constexpr (kLawGivesPitch<Law>) {
      return law_.steer(parameters_, g, m, dt_s, own_log);
    } else {
      return {law_.steer(parameters_, g, m, dt_s, own_log)};
    }
  }
  void reset_law() override { law_ = Law{}; }

  typename Law::Parameters parameters_;
  Law law_{};
};

/// The registration of the path-following law `Law` (see PathLawGuidance) as `name`, with its
/// own log fields after the shared ones.
template <class Law>
GuidanceLaw path_following_law(std::string name, std::string description,
                               std::vector<GuidanceLogField> own_fields = {}) {
  GuidanceLaw law;
  law.name = std::move(name);
  law.description = std::move(description);
  law.parameters = block_kind_of<typename Law::Parameters>();
  law.follows_path = true;
  law.gives_pitch = kLawGivesPitch<Law>;
  law.make = [name = law.name, own_fields](const ReferenceGuidance& config,
                                           const std::any& parameters) {
    return std::make_unique<PathLawGuidance<Law>>(
        config, name, own_fields, std::any_cast<const typename Law::Parameters&>(parameters));
  };
  return law;
}

}  // namespace auvsim

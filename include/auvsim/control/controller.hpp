// What every heading and depth controller sees and returns. A controller is a value with
// reset() and update(); it sees only what a real autopilot sees (model/vehicle_model.hpp's
// Measurement: attitude, depth, the absolute body velocity), never the current. It returns a
// demanded moment; the Autopilot (control/autopilot.hpp) turns moments into fin commands.
#pragma once

#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

#include "auvsim/guidance/reference.hpp"
#include "auvsim/model/vehicle_model.hpp"

namespace auvsim {

/// Heading (yaw) controller: returns the demanded yaw moment τ_r [N·m].
class HeadingController {
 public:
  virtual ~HeadingController() = default;
  virtual void reset() = 0;
  /// One control tick of length dt_s. Must not allocate.
  virtual double update(const Measurement& m, const ReferenceSample& psi_ref, double dt_s) = 0;
  virtual std::string_view name() const = 0;
};

/// Depth controller: returns the demanded pitch moment τ_q [N·m].
class DepthController {
 public:
  virtual ~DepthController() = default;
  virtual void reset() = 0;
  virtual double update(const Measurement& m, const ReferenceSample& z_ref, double dt_s) = 0;
  /// The pitch reference θ_d [rad] the last update used, or NaN for controllers without one.
  virtual double pitch_reference_rad() const { return std::numeric_limits<double>::quiet_NaN(); }
  /// Whether the law has a pitch loop that can track a θ_d given from outside (3-D guidance,
  /// update_pitch). False by default.
  virtual bool takes_pitch_reference() const { return false; }
  /// One tick tracking θ_d [rad] and its rates directly, the depth loop bypassed: the pitch
  /// moment [N·m]. Only where takes_pitch_reference(); throws std::logic_error otherwise.
  virtual double update_pitch(const Measurement& m, const ReferenceSample& theta_ref, double dt_s);
  virtual std::string_view name() const = 0;
};

inline double DepthController::update_pitch(const Measurement&, const ReferenceSample&, double) {
  throw std::logic_error("depth controller '" + std::string(name()) +
                         "' has no pitch loop to take a pitch reference");
}

}  // namespace auvsim

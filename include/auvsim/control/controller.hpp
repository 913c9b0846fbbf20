// What every autopilot sees and returns. A controller is a value with reset() and update();
// it sees only what a real autopilot sees (attitude, depth, and the absolute, over-ground body
// velocity a DVL with bottom lock measures), never the current.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/vehicle.hpp"

namespace auvsim {

/// Sensor picture handed to the controllers at each control tick. Frames: position in the
/// North-East-Down inertial frame {I}; velocities in the body frame {B}.
struct Measurement {
  double time_s = 0;
  double x_m = 0, y_m = 0, z_m = 0;        ///< {I}, z positive down
  double theta_rad = 0;                    ///< pitch, nose-up positive
  double psi_rad = 0;                      ///< yaw, wrapped to (−π, π]
  double u_mps = 0, v_mps = 0, w_mps = 0;  ///< absolute (over-ground) body velocity
  double q_radps = 0, r_radps = 0;         ///< body angular rates
};

/// A reference signal and its first two time derivatives at the current tick.
struct ReferenceSample {
  double value = 0;  ///< ψ_d [rad] or z_d [m, NED]
  double rate = 0;   ///< first derivative [rad/s] or [m/s]
  double accel = 0;  ///< second derivative [rad/s²] or [m/s²]
};

/// Heading (yaw) autopilot: returns the demanded yaw moment τ_r [N·m]; the simulation turns
/// it into a rudder command through the inverse fin relation (eq. 2).
class HeadingController {
 public:
  virtual ~HeadingController() = default;
  virtual void reset() = 0;
  /// One control tick of length dt_s. Must not allocate.
  virtual double update(const Measurement& m, const ReferenceSample& psi_ref, double dt_s) = 0;
  virtual std::string_view name() const = 0;
};

/// Depth autopilot: returns the demanded pitch moment τ_q [N·m].
class DepthController {
 public:
  virtual ~DepthController() = default;
  virtual void reset() = 0;
  virtual double update(const Measurement& m, const ReferenceSample& z_ref, double dt_s) = 0;
  /// The pitch reference θ_d [rad] the last update used, or NaN for controllers without one.
  virtual double pitch_reference_rad() const { return std::numeric_limits<double>::quiet_NaN(); }
  virtual std::string_view name() const = 0;
};

/// One gain as read from a scenario file, with its location for error messages.
struct GainEntry {
  std::string key;
  double value = 0;
  int line = 0;
};

/// A controller as a scenario names it: its type and any gain overrides. Gains not given take
/// the defaults of the paper's Tables 2 and 3.
struct ControllerSpec {
  std::string type;  ///< "none", "fixed", "bc", "smc", "bismc"
  std::vector<GainEntry> gains;
  std::string file;          ///< scenario file, for messages
  std::string table;         ///< e.g. "heading.controller", for messages
  int line = 0;              ///< line of the table
  double fixed_fin_rad = 0;  ///< for type "fixed": the open-loop fin angle command
};

/// Builds the heading controller a spec names. Returns nullptr for "none" and "fixed" (the
/// simulation then holds the fin command constant). Throws InputError for an unknown type, an
/// unknown gain (with a suggestion) or a gain out of range.
std::unique_ptr<HeadingController> make_heading_controller(const ControllerSpec& spec,
                                                           const Vehicle& vehicle);
std::unique_ptr<DepthController> make_depth_controller(const ControllerSpec& spec,
                                                       const Vehicle& vehicle);

/// The controller types the factories know, for messages and --help.
const std::vector<std::string>& controller_type_names();

}  // namespace auvsim

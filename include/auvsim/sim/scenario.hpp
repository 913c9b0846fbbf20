// A scenario: everything one run needs (vehicle, current, references, controllers, timing,
// seed) as plain structs. Read from a TOML file by io/scenario_file.hpp, or built in code.
// The file format is documented in docs/scenario-format.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "auvsim/control/autopilot.hpp"
#include "auvsim/control/factory.hpp"
#include "auvsim/control/families.hpp"  // the built-in families' gains, for of<Gains>()
#include "auvsim/core/error.hpp"
#include "auvsim/core/parameters.hpp"
#include "auvsim/environment/current.hpp"
#include "auvsim/guidance/reference.hpp"
#include "auvsim/model/prestero6dof.hpp"
#include "auvsim/model/vehicle.hpp"
#include "auvsim/model/vehicle_model.hpp"
#include "auvsim/sim/sensor_noise.hpp"

namespace auvsim {

struct Timing {
  /// The longest run a scenario may ask for [s].
  static constexpr double kMaxDuration_s = 1e6;
  double plant_step_s = 0.01;      ///< RK4 step
  double control_period_s = 0.01;  ///< the autopilot runs every this long (a multiple of the step)
  double duration_s = 200;
  double log_period_s = 0.01;  ///< trace rows every this long (a multiple of the control period)

  /// RK4 substeps per control period and control ticks per run (both rounded; validate()
  /// requires whole multiples).
  int substeps() const;
  std::size_t ticks() const;
  std::size_t log_stride() const;  ///< control ticks per logged row
};

/// Windows and rules of the tracking metrics (docs/metrics.md).
struct MetricWindows {
  double heading_start_s = 0, heading_end_s = 120;
  double depth_start_s = 0, depth_end_s = 200;
  /// ASSE: the steady part of each reference segment is its final `asse_tail_fraction`.
  double asse_tail_fraction = 0.5;
};

/// Largest |initial pitch| a scenario may start from [deg].
inline constexpr double kMaxInitialPitch_deg = 80;

struct Scenario {
  std::string name;
  std::string description;
  std::string file;  ///< where it was loaded from ("" when built in code)

  /// The Sprite 200 plant's parameters; with a 6-DOF plant, that plant's 5-DOF view
  /// (autopilot_view at the scenario's rpm): what the autopilot reads.
  Vehicle vehicle;
  /// The plant, where it is a 6-DOF rigid body (model/six_dof_model.hpp); unset: the Sprite 200
  /// 5-DOF model of `vehicle`. Every run (simulate, campaigns, Python) dispatches on it in
  /// simulate() alone.
  std::optional<SixDofVehicle> six_dof_plant;
  /// The vehicle the autopilot assumes (its model-based laws and fin allocation); unset: the
  /// plant's. Campaigns set it to the nominal vehicle when they vary the plant (model error).
  std::optional<Vehicle> autopilot_vehicle;
  CurrentConfig current;
  ReferenceGuidance guidance;  ///< heading (rad) and depth (m, NED) references, prefilters
  HeadingControlConfig heading;
  DepthControlConfig depth;
  double propeller_rpm = 1200;
  Timing timing;
  MetricWindows metrics;
  std::uint64_t seed = 1;
  InitialCondition initial;  ///< all zero: the paper starts from rest
  SensorNoise sensors;       ///< errors of the autopilot's measurement; none by default

  /// Everything checked before a run (keys as in the scenario file: "timing.plant_step_s",
  /// "heading.gains.bismc.k1", "current.speed_mps", "vehicle: body.mass_kg", ...): the vehicle,
  /// the timing against the vehicle's servo, the current, the gains of every family, the
  /// fixed fin commands and the propeller against the vehicle's limits.
  std::optional<ParameterError> validate() const;

  /// The autopilot this scenario runs.
  AutopilotConfig autopilot_config() const;
};

/// The guidance law against its path: a path-following law needs a path check_path accepts
/// (keys "guidance.path…"), any other law must not be given one (it would be ignored).
std::optional<ParameterError> validate_path_use(const ReferenceGuidance& guidance);

/// Throws InputError (the scenario's file, no line, the key) if validate() finds a problem.
/// The file loaders report the line themselves; this is for scenarios built or edited in code.
void validate_scenario(const Scenario& scenario);

/// Switches a scenario's heading and depth controllers to other types, keeping the gains the
/// scenario holds for every family.
void select_controller_family(Scenario& scenario, ControllerType heading, ControllerType depth);

}  // namespace auvsim

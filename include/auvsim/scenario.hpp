// A scenario: everything one run needs (vehicle, current, references, controllers, timing,
// seed), read from a TOML file under data/scenarios/ and validated before anything runs.
// The format is documented in docs/scenario-format.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "auvsim/control/controller.hpp"
#include "auvsim/current.hpp"
#include "auvsim/plant.hpp"
#include "auvsim/reference.hpp"
#include "auvsim/vehicle.hpp"

namespace auvsim {

struct Timing {
  double plant_step_s = 0.01;      ///< RK4 step
  double control_period_s = 0.01;  ///< controllers run every this long (a multiple of the step)
  double duration_s = 200;
  double log_period_s = 0.01;  ///< CSV rows every this long (a multiple of the control period)
};

/// Windows and rules of the tracking metrics (docs/metrics.md).
struct MetricWindows {
  double heading_start_s = 0, heading_end_s = 120;
  double depth_start_s = 0, depth_end_s = 200;
  /// ASSE: the steady part of each reference segment is its final `asse_tail_fraction`.
  double asse_tail_fraction = 0.5;
};

/// An optional first-order prefilter on a reference (τ ṙ_f + r_f = r). It is not in the paper;
/// it exists as a named option so that its effect can be shown. 0 = off.
struct ReferencePrefilter {
  double time_constant_s = 0;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string file;  ///< where it was loaded from ("" when built in code)

  Vehicle vehicle;
  CurrentConfig current;
  ReferenceSchedule heading_reference;  ///< rad
  ReferenceSchedule depth_reference;    ///< m, NED (z positive down)
  ReferencePrefilter heading_prefilter;
  ReferencePrefilter depth_prefilter;
  /// The controllers to run. Each spec holds the gains of its own type; `heading_gains` and
  /// `depth_gains` keep every family's overrides so a campaign can switch family.
  ControllerSpec heading_controller;
  ControllerSpec depth_controller;
  std::vector<ControllerSpec> heading_gains;  ///< one per [heading.gains.<type>] table
  std::vector<ControllerSpec> depth_gains;

  double propeller_rpm = 1200;
  Timing timing;
  MetricWindows metrics;
  std::uint64_t seed = 1;
  PlantState initial_state{};  ///< all zero: the paper starts from rest
};

/// Reads and validates a scenario file. The vehicle path inside is relative to the scenario
/// file. Throws InputError (file, line, key, what is valid).
Scenario load_scenario(const std::string& path);

/// Checks timing and references against the vehicle (e.g. the plant step against the servo
/// time constant). load_scenario calls it; code that builds a Scenario by hand should too.
void validate_scenario(const Scenario& scenario);

/// Switches a scenario's heading and depth controllers to one family ("bc", "smc", "bismc",
/// ...), taking that family's gain overrides from the scenario, if any.
void select_controller_family(Scenario& scenario, const std::string& heading_type,
                              const std::string& depth_type);

}  // namespace auvsim

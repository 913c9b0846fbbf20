// auvsim validate FILE: check a vehicle, scenario, profile, campaign or tuning file, run nothing.
#include <fmt/format.h>

#include "auvsim/campaign/campaign_file.hpp"
#include "auvsim/campaign/tuning.hpp"
#include "auvsim/io/file_kind.hpp"
#include "auvsim/io/profile_file.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/io/six_dof_vehicle_file.hpp"
#include "auvsim/io/vehicle_file.hpp"
#include "command.hpp"

namespace auvsim::cli {

int validate_command(const ValidateOptions& options) {
  const std::string& path = options.path;
  switch (detect_file_kind(path)) {
    case FileKind::vehicle: {
      if (is_six_dof_vehicle_file(path)) {
        const SixDofVehicle vehicle = load_six_dof_vehicle(path);
        fmt::print("{}: valid 6-DOF vehicle '{}'\n", path, vehicle.name);
        break;
      }
      const Vehicle vehicle = load_vehicle(path);
      fmt::print("{}: valid vehicle '{}'\n", path, vehicle.name);
      break;
    }
    case FileKind::scenario: {
      const Scenario scenario = load_scenario_with_plant(path);
      const std::string vehicle = scenario.six_dof_plant
                                      ? "6-DOF vehicle '" + scenario.six_dof_plant->name + "'"
                                      : "vehicle '" + scenario.vehicle.name + "'";
      fmt::print("{}: valid scenario '{}' ({}, current '{}', heading '{}', depth '{}')\n", path,
                 scenario.name, vehicle, to_string(scenario.current.model),
                 to_string(scenario.heading.type), to_string(scenario.depth.type));
      break;
    }
    case FileKind::profile: {
      const Profile profile = load_profile(path);
      fmt::print("{}: valid profile '{}' ({} heading and {} depth gain tables)\n", path,
                 profile.name, profile.heading_gains.size(), profile.depth_gains.size());
      break;
    }
    case FileKind::campaign: {
      const campaign::CampaignSpec spec = campaign::load_campaign(path);
      fmt::print(
          "{}: valid campaign '{}' ({} samples x {} arms, {} varied parameters, base "
          "scenario '{}')\n",
          path, spec.name, spec.samples, spec.arms.size(), spec.variations.size(), spec.base.name);
      break;
    }
    case FileKind::tuning: {
      const campaign::TuningSpec spec = campaign::load_tuning(path);
      fmt::print(
          "{}: valid tuning '{}' ({} variables, {} with a budget of {} evaluations{}, {} training "
          "and {} test samples, base scenario '{}')\n",
          path, spec.name, spec.variables.size(), spec.optimiser.algorithm,
          spec.optimiser.evaluations,
          spec.optimiser.polish.empty()
              ? std::string()
              : fmt::format(" + {} of {}", spec.optimiser.polish_evaluations,
                            spec.optimiser.polish),
          spec.training.samples, spec.test.samples, spec.training.base.name);
      break;
    }
  }
  return 0;
}

}  // namespace auvsim::cli

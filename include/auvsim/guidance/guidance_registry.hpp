// The guidance laws by name, registered at run time, as the controller families are
// (control/family_registry.hpp). A law is its own files (a Guidance, guidance/guidance.hpp)
// plus one call of register_guidance_law with its parameter table; the scenario file
// ([guidance] law = "…", [guidance.<law>]), run --set (guidance.law, guidance.<law>.<key>),
// campaign variations, the summary JSON and Python find it through this registry and nothing
// else. "schedule" (guidance/schedule_guidance.hpp), the paper's, is registered first.
#pragma once

#include <any>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/core/parameter_block.hpp"
#include "auvsim/guidance/guidance.hpp"
#include "auvsim/guidance/reference.hpp"

namespace auvsim {

struct GuidanceLaw {
  std::string name;         ///< as files write it: a lower-case identifier
  std::string description;  ///< one line, for listings
  BlockKind parameters;     ///< its own numbers (none for "schedule")
  /// Whether it follows the scenario's path (ReferenceGuidance::path, [guidance.path]): such a
  /// law needs one, and a path given to a law that does not follow it is refused.
  bool follows_path = false;
  /// Whether it gives a pitch reference (GuidanceOutput::pitch_tracked): the scenario's depth
  /// controller must then take one (DepthController::takes_pitch_reference).
  bool gives_pitch = false;
  /// Builds the law from the scenario's guidance (the schedules, which a law may ignore) and
  /// parameters of `parameters`' kind; throws InvalidParameterError for values it refuses.
  std::function<std::unique_ptr<Guidance>(const ReferenceGuidance&, const std::any& parameters)>
      make;
};

/// Registers a law; the returned entry lives as long as the program. Throws
/// std::invalid_argument for a name that is not a lower-case identifier or is taken, and for a
/// law without a factory.
const GuidanceLaw& register_guidance_law(GuidanceLaw law);

/// The law called `name`, or nullptr.
const GuidanceLaw* find_guidance_law(std::string_view name);

/// Every law, in registration order ("schedule" first).
std::vector<const GuidanceLaw*> guidance_laws();
std::vector<std::string> guidance_law_names();

/// The law `config.law` names, built with its parameters. Throws InvalidParameterError (key
/// "guidance.law") for a name no law has.
std::unique_ptr<Guidance> make_guidance(const ReferenceGuidance& config);

}  // namespace auvsim

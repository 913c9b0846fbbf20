#include "auvsim/guidance/guidance_registry.hpp"

#include <stdexcept>

#include "auvsim/core/named_registry.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/guidance/alos3d_guidance.hpp"
#include "auvsim/guidance/alos_guidance.hpp"
#include "auvsim/guidance/ilos_guidance.hpp"
#include "auvsim/guidance/los_guidance.hpp"
#include "auvsim/guidance/schedule_guidance.hpp"

namespace auvsim {

namespace {

NamedRegistry<GuidanceLaw>& registry() {
  static NamedRegistry<GuidanceLaw>& r = *[] {
    // Never destroyed: a law may be looked up while other statics are torn down.
    auto* out = new NamedRegistry<GuidanceLaw>("guidance law");
    GuidanceLaw schedule;
    schedule.name = "schedule";
    schedule.description =
        "the heading and depth reference schedules with their prefilters (the paper's)";
    schedule.parameters = number_block_kind({});
    schedule.make = [](const ReferenceGuidance& config, const std::any&) {
      return std::make_unique<ScheduleGuidance>(config);
    };
    out->add(std::move(schedule));
    // The path-following laws (guidance/path_following.hpp), one file each.
    out->add(los_guidance_law());
    out->add(ilos_guidance_law());
    out->add(alos_guidance_law());
    out->add(alos3d_guidance_law());
    return out;
  }();
  return r;
}

const BlockKind* law_parameters(std::string_view name) {
  const GuidanceLaw* law = find_guidance_law(name);
  return law == nullptr ? nullptr : &law->parameters;
}

const NamedBlocks::Catalog& guidance_catalog() {
  static const NamedBlocks::Catalog c{"guidance law", &law_parameters, &guidance_law_names};
  return c;
}

}  // namespace

GuidanceLawParameters::GuidanceLawParameters() : NamedBlocks(guidance_catalog()) {}

const GuidanceLaw& register_guidance_law(GuidanceLaw law) {
  if (law.name == "path" || law.name == "law") {
    throw std::invalid_argument("guidance law name '" + law.name +
                                "' is taken by [guidance]'s own key");
  }
  if (!law.make) throw std::invalid_argument("guidance law '" + law.name + "' needs a factory");
  if (!law.parameters.validate) law.parameters = number_block_kind({});
  return registry().add(std::move(law));
}

const GuidanceLaw* find_guidance_law(std::string_view name) { return registry().find(name); }

std::vector<const GuidanceLaw*> guidance_laws() { return registry().all(); }

std::vector<std::string> guidance_law_names() {
  std::vector<std::string> out;
  for (const GuidanceLaw* l : guidance_laws()) out.push_back(l->name);
  return out;
}

std::unique_ptr<Guidance> make_guidance(const ReferenceGuidance& config) {
  const GuidanceLaw* law = find_guidance_law(config.law);
  if (law == nullptr) {
    throw InvalidParameterError(
        {"guidance.law", "no guidance law '" + config.law + "'; " +
                             suggestion(config.law, guidance_law_names(), true)});
  }
  return law->make(config, config.law_parameters.at(law->name));
}

}  // namespace auvsim

#include "auvsim/campaign/campaign_file.hpp"

#include <filesystem>

#include "auvsim/core/error.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/guidance/guidance_registry.hpp"
#include "auvsim/io/gain_overrides.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "campaign_reader.hpp"
#include "gain_tables.hpp"
#include "parameter_reader.hpp"
#include "toml_reader.hpp"

namespace auvsim::campaign {

namespace {

using detail::TableReader;

/// The family `key` names among `families` (those with a law on the axes it sets).
ControllerType controller(TableReader& table, const std::string& key,
                          const std::vector<std::string>& families, ControllerType fallback) {
  if (!table.has(key)) return fallback;
  const std::string name = table.choice(key, families, "bismc");
  return *parse_controller_type(name);
}

Arm read_arm_table(TableReader& table, const Scenario& base) {
  Arm arm;
  table.expect({"name", "controller", "heading_controller", "depth_controller", "heading", "depth",
                "guidance_law", "guidance"});
  arm.name = table.string("name");
  const ControllerType both =
      controller(table, "controller", controller_family_names(), ControllerType::bismc);
  if (table.has("controller") &&
      (table.has("heading_controller") || table.has("depth_controller"))) {
    table.fail("controller",
               "give either controller (both axes) or heading_controller and "
               "depth_controller, not both");
  }
  if (!table.has("controller") &&
      !(table.has("heading_controller") && table.has("depth_controller"))) {
    table.fail("controller", "missing: name the arm's controller family (" +
                                 join(controller_family_names()) +
                                 ") with controller, or heading_controller and depth_controller");
  }
  arm.heading =
      controller(table, "heading_controller", controller_family_names(ControlAxis::heading), both);
  arm.depth =
      controller(table, "depth_controller", controller_family_names(ControlAxis::depth), both);
  arm.heading_gains = base.heading.gains;
  arm.depth_gains = base.depth.gains;
  if (auto heading = table.optional_table("heading")) {
    apply_gain_tables(
        detail::read_gain_tables(*heading, ControlAxis::heading, table.dotted("heading")),
        arm.heading_gains);
    heading->finish();
  }
  if (auto depth = table.optional_table("depth")) {
    apply_gain_tables(detail::read_gain_tables(*depth, ControlAxis::depth, table.dotted("depth")),
                      arm.depth_gains);
    depth->finish();
  }
  arm.guidance_law = base.guidance.law;
  const std::vector<std::string> laws = guidance_law_names();
  if (!arm.guidance_parameters) arm.guidance_parameters = base.guidance.law_parameters;
  if (table.has("guidance_law")) arm.guidance_law = table.choice("guidance_law", laws, "schedule");
  if (auto guidance = table.optional_table("guidance")) {
    // [arms.guidance.<law>]: the parameters of any law, as a scenario's [guidance.<law>].
    for (const std::string& key : guidance->unread_keys()) {
      if (std::find(laws.begin(), laws.end(), key) == laws.end()) {
        guidance->fail(key, "not a guidance law; " + suggestion(key, laws, true));
      }
      TableReader parameters = guidance->table(key);
      detail::read_block(parameters, arm.guidance_parameters->kind(key),
                         arm.guidance_parameters->at(key));
    }
    guidance->finish();
  }
  ReferenceGuidance with_law = base.guidance;
  with_law.law = arm.guidance_law;
  if (auto e = validate_path_use(with_law)) {
    table.fail(table.has("guidance_law") ? "guidance_law" : "name",
               e->message + " (the base scenario's path is what the arms follow)");
  }
  table.finish();
  return arm;
}

Distribution read_distribution(TableReader& table) {
  Distribution d;
  const std::string kind = table.choice("distribution", distribution_kind_names(), "uniform");
  d.kind = static_cast<DistributionKind>(
      std::find(distribution_kind_names().begin(), distribution_kind_names().end(), kind) -
      distribution_kind_names().begin());
  switch (d.kind) {
    case DistributionKind::uniform:
    case DistributionKind::log_uniform:
      d.min = table.number("min");
      d.max = table.number("max");
      break;
    case DistributionKind::normal:
      d.mean = table.number("mean");
      d.std = table.number("std");
      d.min = table.number_or("min", d.min);
      d.max = table.number_or("max", d.max);
      break;
    case DistributionKind::choice:
      d.values = table.number_array("values");
      if (table.has("weights")) d.weights = table.number_array("weights");
      break;
    case DistributionKind::list:
      d.values = table.number_array("values");
      break;
    case DistributionKind::sequence:
      d.start = table.number_or("start", 0.0);
      d.step = table.number_or("step", 1.0);
      break;
  }
  if (auto error = d.validate()) table.fail(*error);
  return d;
}

std::vector<Variation> read_variation_list(TableReader& parent, const std::string& key) {
  std::vector<Variation> out;
  const toml::node* vary = parent.node().get(key);
  if (vary == nullptr) return out;
  const toml::array* list = vary->as_array();
  if (list == nullptr) parent.fail(key, "expected [[" + parent.dotted(key) + "]] tables");
  parent.allow(key);
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::table* table = (*list)[i].as_table();
    if (table == nullptr) parent.fail(key, "expected [[" + parent.dotted(key) + "]] tables");
    TableReader v(*table, parent.file(), parent.dotted(key) + "[" + std::to_string(i) + "]");
    v.expect({"parameter", "mode", "distribution", "min", "max", "mean", "std", "values", "weights",
              "start", "step"});
    Variation variation;
    variation.parameter = v.string("parameter");
    if (find_campaign_parameter(variation.parameter) == nullptr) {
      std::vector<std::string> names;
      for (const CampaignParameter& p : campaign_parameters()) names.push_back(p.name);
      v.fail("parameter", "unknown parameter '" + variation.parameter + "'; " +
                              suggestion(variation.parameter, names));
    }
    const std::string mode = v.choice("mode", variation_mode_names(), "set");
    variation.mode = static_cast<VariationMode>(
        std::find(variation_mode_names().begin(), variation_mode_names().end(), mode) -
        variation_mode_names().begin());
    variation.distribution = read_distribution(v);
    v.finish();
    out.push_back(std::move(variation));
  }
  return out;
}

CampaignSpec read_campaign(const toml::table& root, const std::string& path,
                           std::string_view text) {
  TableReader top(root, path, "");
  top.expect(
      {"kind", "name", "description", "scenario", "samples", "seed", "metrics", "arms", "vary"});
  if (top.has("kind")) top.choice("kind", {"campaign"}, "campaign");
  CampaignSpec spec;
  spec.file = path;
  spec.name = top.string("name");
  spec.description = top.string_or("description", "");

  spec.base = readers::read_base_scenario(top, path, "campaign");

  const std::int64_t samples = top.integer_or("samples", 0);
  if (samples < 1) {
    top.fail("samples", "must be an integer ≥ 1, got " + std::to_string(samples));
  }
  spec.samples = static_cast<std::uint64_t>(samples);
  const std::int64_t seed = top.integer_or("seed", 1);
  if (seed < 0) top.fail("seed", "must be an integer ≥ 0, got " + std::to_string(seed));
  spec.seed = static_cast<std::uint64_t>(seed);

  if (top.has("metrics")) {
    const toml::array* list = root.get_as<toml::array>("metrics");
    if (list == nullptr) top.fail("metrics", "expected an array of metric names");
    for (const toml::node& item : *list) {
      const auto* name = item.as_string();
      if (name == nullptr) top.fail("metrics", "expected metric names (strings)");
      const std::string m = name->get();
      const auto& names = metric_names();
      if (std::find(names.begin(), names.end(), m) == names.end()) {
        top.fail("metrics", "unknown metric '" + m + "'; " + suggestion(m, names));
      }
      spec.metrics.push_back(m);
    }
  }

  const toml::array* arms = root.get_as<toml::array>("arms");
  if (arms == nullptr || arms->empty()) {
    top.fail("arms",
             "missing: list the arms to compare, each an [[arms]] table with a name "
             "and a controller");
  }
  top.allow("arms");
  for (std::size_t i = 0; i < arms->size(); ++i) {
    const toml::table* table = (*arms)[i].as_table();
    if (table == nullptr) top.fail("arms", "expected [[arms]] tables");
    TableReader arm(*table, path, "arms[" + std::to_string(i) + "]");
    spec.arms.push_back(read_arm_table(arm, spec.base));
  }
  if (!top.has("metrics")) {
    bool follows_path = false;
    for (const Arm& a : spec.arms) {
      const GuidanceLaw* law =
          find_guidance_law(a.guidance_law.empty() ? spec.base.guidance.law : a.guidance_law);
      follows_path = follows_path || (law != nullptr && law->follows_path);
    }
    spec.metrics = default_metric_names(follows_path);
  }

  spec.variations = read_variation_list(top, "vary");
  top.finish();

  if (auto error = spec.validate()) {
    throw InputError(path, detail::line_of_path(root, error->key), error->key, error->message);
  }
  // The fingerprint: the content of this file, the base scenario and its vehicle, as they are
  // now, under fixed labels: not their paths, so that the same campaign typed from another
  // folder, with ./ or as an absolute path is the same campaign (the store keeps the paths
  // apart, as information).
  spec.fingerprint_text = std::string(text);
  spec.fingerprint_text += "\n--- base scenario\n" + detail::read_text_file(spec.base.file);
  if (!spec.base.vehicle.source_file.empty()) {
    spec.fingerprint_text +=
        "\n--- vehicle\n" + detail::read_text_file(spec.base.vehicle.source_file);
  }
  return spec;
}

}  // namespace

namespace readers {
Scenario read_base_scenario(TableReader& top, const std::string& path, const std::string& kind) {
  const std::string scenario = top.string("scenario");
  if (scenario.empty()) {
    top.fail("scenario",
             "must name the base scenario file (a path relative to the " + kind + " file), got ''");
  }
  return load_scenario_with_plant((std::filesystem::path(path).parent_path() / scenario).string());
}
Arm read_arm(TableReader& table, const Scenario& base) { return read_arm_table(table, base); }
std::vector<Variation> read_variations(TableReader& parent, const std::string& key) {
  return read_variation_list(parent, key);
}
}  // namespace readers

CampaignSpec load_campaign(const std::string& path) {
  const std::string text = detail::read_text_file(path);
  return load_campaign_from_text(text, path);
}

CampaignSpec load_campaign_from_text(std::string_view text, const std::string& path) {
  const toml::table root = detail::parse_toml_text(text, path);
  return read_campaign(root, path, text);
}

}  // namespace auvsim::campaign

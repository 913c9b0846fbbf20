// The tuning file (docs/tuning-format.md): strict reading, every error with file, line and key.
#include <algorithm>
#include <filesystem>

#include "auvsim/campaign/tuning.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/sim/scenario_parameters.hpp"
#include "campaign_reader.hpp"
#include "toml_reader.hpp"

namespace auvsim::campaign {

namespace {

using auvsim::detail::TableReader;

Statistic read_statistic(TableReader& table) {
  const std::string text = table.string_or("statistic", "mean");
  const std::optional<Statistic> statistic = Statistic::parse(text);
  if (!statistic) {
    table.fail("statistic", "unknown statistic '" + text + "'; valid: " + statistic_names_text());
  }
  return *statistic;
}

/// The [[objective.KEY]] tables, each read by `read`.
template <class Read>
void read_table_list(TableReader& parent, const std::string& key, Read read) {
  const toml::node* node = parent.node().get(key);
  if (node == nullptr) return;
  parent.allow(key);
  const toml::array* list = node->as_array();
  if (list == nullptr) parent.fail(key, "expected [[" + parent.dotted(key) + "]] tables");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::table* table = (*list)[i].as_table();
    if (table == nullptr) parent.fail(key, "expected [[" + parent.dotted(key) + "]] tables");
    TableReader item(*table, parent.file(), parent.dotted(key) + "[" + std::to_string(i) + "]");
    read(item);
    item.finish();
  }
}

std::string read_metric(TableReader& table) {
  const std::string metric = table.string("metric");
  const auto& names = metric_names();
  if (std::find(names.begin(), names.end(), metric) == names.end()) {
    table.fail("metric", "unknown metric '" + metric + "'; " + suggestion(metric, names));
  }
  return metric;
}

Objective read_objective(TableReader& table) {
  Objective objective;
  table.expect({"terms", "penalties", "constraints", "divergence_penalty"});
  objective.divergence_penalty = table.positive_or("divergence_penalty", 1e6);
  read_table_list(table, "terms", [&](TableReader& item) {
    item.expect({"metric", "statistic", "weight"});
    ObjectiveTerm term;
    term.metric = read_metric(item);
    term.statistic = read_statistic(item);
    term.weight = item.number_or("weight", 1.0);
    objective.terms.push_back(term);
  });
  read_table_list(table, "penalties", [&](TableReader& item) {
    item.expect({"metric", "statistic", "limit", "weight"});
    ObjectivePenalty penalty;
    penalty.metric = read_metric(item);
    penalty.statistic = read_statistic(item);
    penalty.limit = item.number("limit");
    penalty.weight = item.positive_or("weight", 1.0);
    objective.penalties.push_back(penalty);
  });
  read_table_list(table, "constraints", [&](TableReader& item) {
    item.expect({"metric", "statistic", "max"});
    ObjectiveConstraint constraint;
    constraint.metric = read_metric(item);
    constraint.statistic = read_statistic(item);
    constraint.max = item.number("max");
    objective.constraints.push_back(constraint);
  });
  table.finish();
  return objective;
}

std::uint64_t count(TableReader& table, const std::string& key, std::int64_t fallback,
                    std::int64_t least) {
  if (!table.has(key) && fallback < least) {
    table.fail(key, "missing: give an integer ≥ " + std::to_string(least));
  }
  const std::int64_t value = table.integer_or(key, fallback);
  if (value < least) {
    table.fail(key,
               "must be an integer ≥ " + std::to_string(least) + ", got " + std::to_string(value));
  }
  return static_cast<std::uint64_t>(value);
}

Optimiser read_optimiser(TableReader& table) {
  Optimiser o;
  table.expect({"algorithm", "evaluations", "polish", "polish_evaluations", "xtol", "ftol_rel",
                "ftol_abs", "initial_step", "population", "seed"});
  o.algorithm = table.choice("algorithm", tuning_algorithm_names(), "bobyqa");
  o.evaluations = count(table, "evaluations", 0, 1);
  if (table.has("polish")) {
    o.polish = table.choice("polish", tuning_algorithm_names(), "bobyqa");
    o.polish_evaluations = count(table, "polish_evaluations", 0, 1);
  } else if (table.has("polish_evaluations")) {
    table.fail("polish_evaluations",
               "is the budget of a polish: name the local algorithm "
               "(polish = \"bobyqa\") or leave it out");
  }
  o.xtol = table.number_or("xtol", o.xtol);
  o.ftol_rel = table.number_or("ftol_rel", o.ftol_rel);
  o.ftol_abs = table.number_or("ftol_abs", o.ftol_abs);
  for (const auto& [key, value] : {std::pair<const char*, double>{"xtol", o.xtol},
                                   {"ftol_rel", o.ftol_rel},
                                   {"ftol_abs", o.ftol_abs}}) {
    if (value < 0) table.fail(key, "must be ≥ 0 (0 leaves it unused), got " + number_text(value));
  }
  o.initial_step = table.number_or("initial_step", o.initial_step);
  if (!(o.initial_step > 0 && o.initial_step <= 1)) {
    table.fail("initial_step", "must be in (0, 1] (a share of each variable's range), got " +
                                   number_text(o.initial_step));
  }
  o.population = count(table, "population", 0, 0);
  o.seed = count(table, "seed", 1, 0);
  table.finish();
  return o;
}

TuningVariable read_variable(TableReader& table, const Scenario& arm_scenario) {
  table.expect({"key", "min", "max", "scale", "start"});
  TuningVariable v;
  v.key = table.string("key");
  if (find_scenario_parameter(v.key) == nullptr) {
    std::vector<std::string> names;
    for (const ScenarioParameter& p : scenario_parameters()) names.push_back(p.name);
    table.fail("key", "unknown scenario parameter '" + v.key + "'; " + suggestion(v.key, names));
  }
  v.min = table.number("min");
  v.max = table.number("max");
  const std::string scale = table.choice("scale", {"linear", "log"}, "linear");
  v.scale = scale == "log" ? VariableScale::log : VariableScale::linear;
  v.start =
      table.has("start") ? table.number("start") : get_scenario_parameter(arm_scenario, v.key);
  return v;
}

CampaignSpec read_conditions(TableReader& table, const TuningSpec& spec, const Scenario& base,
                             const Arm& arm, const std::vector<Variation>* fallback) {
  table.expect({"samples", "seed", "vary"});
  CampaignSpec c;
  c.name = spec.name + "/" + table.dotted("");
  c.name.pop_back();  // the dot of dotted("")
  c.file = spec.file;
  c.base = base;
  c.arms = {arm};
  c.samples = count(table, "samples", 0, 1);
  c.seed = count(table, "seed", 1, 0);
  c.variations = readers::read_variations(table, "vary");
  if (!table.has("vary") && fallback != nullptr) c.variations = *fallback;
  c.metrics = metric_names();
  table.finish();
  return c;
}

TuningSpec read_tuning(const toml::table& root, const std::string& path, std::string_view text) {
  TableReader top(root, path, "");
  top.expect({"kind", "name", "description", "scenario", "arm", "variables", "training", "test",
              "objective", "optimiser"});
  if (top.has("kind")) top.choice("kind", {"tuning"}, "tuning");
  TuningSpec spec;
  spec.file = path;
  spec.name = top.string("name");
  spec.description = top.string_or("description", "");
  const Scenario base = readers::read_base_scenario(top, path, "tuning");

  TableReader arm_table = top.table("arm");
  const Arm arm = readers::read_arm(arm_table, base);
  // The scenario the arm runs, for the variables' default starts.
  Scenario arm_scenario = base;
  arm_scenario.heading.gains = arm.heading_gains;
  arm_scenario.depth.gains = arm.depth_gains;
  select_controller_family(arm_scenario, arm.heading, arm.depth);
  if (!arm.guidance_law.empty()) arm_scenario.guidance.law = arm.guidance_law;
  if (arm.guidance_parameters) arm_scenario.guidance.law_parameters = *arm.guidance_parameters;

  read_table_list(top, "variables", [&](TableReader& item) {
    spec.variables.push_back(read_variable(item, arm_scenario));
  });
  if (spec.variables.empty()) {
    top.fail("variables",
             "missing: list what to tune, each a [[variables]] table with a key "
             "(a scenario parameter such as heading.gains.bismc.k1), min and max");
  }
  TableReader training = top.table("training");
  spec.training = read_conditions(training, spec, base, arm, nullptr);
  TableReader test = top.table("test");
  spec.test = read_conditions(test, spec, base, arm, &spec.training.variations);
  spec.test_inherits_variations = !test.has("vary");
  TableReader objective = top.table("objective");
  spec.objective = read_objective(objective);
  TableReader optimiser = top.table("optimiser");
  spec.optimiser = read_optimiser(optimiser);
  top.finish();

  if (auto error = spec.validate()) {
    throw InputError(path, auvsim::detail::line_of_path(root, error->key), error->key,
                     error->message);
  }
  spec.fingerprint_parts = {{"tuning file", std::string(text)},
                            {"base scenario", auvsim::detail::read_text_file(base.file)}};
  if (!base.vehicle.source_file.empty()) {
    spec.fingerprint_parts.emplace_back("vehicle",
                                        auvsim::detail::read_text_file(base.vehicle.source_file));
  }
  return spec;
}

}  // namespace

TuningSpec load_tuning(const std::string& path) {
  const std::string text = auvsim::detail::read_text_file(path);
  return load_tuning_from_text(text, path);
}

TuningSpec load_tuning_from_text(std::string_view text, const std::string& path) {
  const toml::table root = auvsim::detail::parse_toml_text(text, path);
  return read_tuning(root, path, text);
}

}  // namespace auvsim::campaign

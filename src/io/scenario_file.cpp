#include "auvsim/io/scenario_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/guidance/guidance_registry.hpp"
#include "auvsim/io/six_dof_vehicle_file.hpp"
#include "auvsim/io/vehicle_file.hpp"
#include "auvsim/model/six_dof_model.hpp"
#include "auvsim/sim/scenario_parameters.hpp"
#include "gain_tables.hpp"
#include "parameter_reader.hpp"
#include "path_reader.hpp"
#include "toml_reader.hpp"

namespace auvsim {

namespace {

using detail::TableReader;

CurrentConfig read_current(TableReader& table) {
  CurrentConfig c;
  const std::string model = table.choice("model", current_model_names(), "none");
  const auto& names = current_model_names();
  c.model = static_cast<CurrentModel>(std::find(names.begin(), names.end(), model) - names.begin());
  const std::vector<std::string> reads = CurrentConfig::keys_of(c.model);
  // A key another model reads is a mistake here: say which model would use it.
  const std::vector<std::string> all = CurrentConfig::all_keys();
  for (const std::string& key : table.unread_keys()) {
    const bool known = std::find(all.begin(), all.end(), key) != all.end();
    const bool read = std::find(reads.begin(), reads.end(), key) != reads.end();
    if (known && !read) {
      std::vector<std::string> used(reads.begin() + 1, reads.end());  // without "model"
      table.fail(key, "is not used by current model '" + model + "' (it reads " + join(used) +
                          "); remove the key or choose a model that uses it");
    }
  }
  table.expect(reads);
  c.start_s = table.number_or("start_s", 0.0);
  if (c.model != CurrentModel::none) {
    c.speed_mps = table.number("speed_mps");
    c.heading_rad = deg_to_rad(table.number("heading_deg"));
    c.elevation_rad = deg_to_rad(table.number("elevation_deg"));
  }
  if (c.model == CurrentModel::varying_direction || c.model == CurrentModel::random_speed) {
    c.heading_amplitude_rad = deg_to_rad(table.number("heading_amplitude_deg"));
    c.elevation_amplitude_rad = deg_to_rad(table.number("elevation_amplitude_deg"));
    c.angular_frequency_radps = table.number("angular_frequency_radps");
  }
  if (c.model == CurrentModel::random_speed) {
    c.speed_std_mps = table.number("speed_std_mps");
    c.correlation_time_s = table.number("correlation_time_s");
    c.sample_period_s = table.number_or("sample_period_s", c.sample_period_s);
  }
  if (c.model == CurrentModel::changing) {
    c.final_speed_mps = table.number("final_speed_mps");
    c.speed_change_s = table.number("speed_change_s");
    c.speed_time_constant_s = table.number_or("speed_time_constant_s", 0.0);
    c.final_heading_rad = deg_to_rad(table.number("final_heading_deg"));
    c.heading_change_s = table.number("heading_change_s");
    c.heading_time_constant_s = table.number_or("heading_time_constant_s", 0.0);
  }
  table.finish();
  if (auto error = c.validate()) table.fail(*error);
  return c;
}

/// [<axis>.reference]. Under a path-following law (`path_law` names it) the path gives the
/// references: the table is optional and holds only the prefilter, which smooths them.
ReferenceSchedule read_reference(TableReader& table, const char* values_key, double to_internal,
                                 ReferencePrefilter& prefilter, const std::string& path_law) {
  if (!path_law.empty()) {
    for (const char* key : {"kind", "times_s", values_key}) {
      if (table.has(key)) {
        table.fail(key, "the guidance law '" + path_law +
                            "' follows [guidance.path], which gives the references; only "
                            "prefilter_time_constant_s (its smoother, s) is read here");
      }
    }
    prefilter.time_constant_s = table.number_or("prefilter_time_constant_s", 0.0);
    table.finish();
    return {};
  }
  const std::string kind = table.choice("kind", {"steps", "breakpoints"}, "steps");
  const std::vector<double> times = table.number_array("times_s");
  std::vector<double> values = table.number_array(values_key);
  if (auto error = ReferenceSchedule::check(times, values)) {
    table.fail(error->key == "values" ? values_key : error->key, error->message);
  }
  for (double& value : values) value *= to_internal;
  prefilter.time_constant_s = table.number_or("prefilter_time_constant_s", 0.0);
  table.finish();
  return ReferenceSchedule(
      kind == "steps" ? ReferenceSchedule::Kind::steps : ReferenceSchedule::Kind::breakpoints,
      times, std::move(values));
}

template <class ControlConfig>
void read_axis(TableReader& top, ControlAxis which, const char* values_key, double to_internal,
               ReferenceSchedule& reference_out, ReferencePrefilter& prefilter,
               ControlConfig& config, const std::string& path_law) {
  const std::string axis_name(to_string(which));
  TableReader axis = top.table(axis_name);
  const std::string type = axis.choice("controller", controller_type_names(which), "none");
  config.type = *parse_controller_type(type);
  if (config.type == ControllerType::fixed) {
    // Its range (the servo limit) is checked with the rest by Scenario::validate.
    config.fixed_fin_rad = deg_to_rad(axis.number("fixed_fin_deg"));
  } else if (axis.has("fixed_fin_deg")) {
    axis.fail("fixed_fin_deg", "is only used with controller = \"fixed\"");
  }
  if (!path_law.empty() && !axis.has("reference")) {
    axis.allow("reference");
  } else {
    TableReader reference = axis.table("reference");
    reference_out = read_reference(reference, values_key, to_internal, prefilter, path_law);
  }
  // Every gain table is checked now, so a typo in a family not selected still fails early.
  apply_gain_tables(detail::read_gain_tables(axis, which, axis_name), config.gains);
  axis.finish();
}

/// A table whose keys are the parameter registry's entries under `prefix` (sim/
/// scenario_parameters.hpp: their units, their conversion from degrees): each number given is
/// set through its entry, a key not there is refused with the valid ones; absent keys keep the
/// scenario's defaults.
void read_registry_keys(TableReader& table, const std::string& prefix, Scenario& s) {
  std::vector<std::string> keys;
  for (const ScenarioParameter& p : scenario_parameters()) {
    if (p.name.starts_with(prefix) && !p.is_choice()) keys.push_back(p.name.substr(prefix.size()));
  }
  table.expect(keys);
  for (const std::string& key : keys) {
    if (!table.has(key)) {
      table.allow(key);
      continue;
    }
    set_scenario_parameter(s, prefix + key, table.number(key));
  }
  table.finish();
}

/// [guidance]: law = "<name>" (default "schedule") and a [guidance.<law>] table of parameters
/// for any registered law (every one is checked, as the gain tables are).
void read_guidance(TableReader& table, ReferenceGuidance& guidance) {
  const std::vector<std::string> laws = guidance_law_names();
  guidance.law = table.choice("law", laws, "schedule");
  if (auto path = table.optional_table("path")) {
    guidance.path = detail::read_path(*path);
    // Said here, before the axes ask for the schedules such a law follows instead.
    if (auto e = validate_path_use(guidance)) {
      e->key.erase(0, std::string_view("guidance.").size());  // relative to [guidance]
      table.fail(*e);
    }
  }
  for (const std::string& key : table.unread_keys()) {
    if (std::find(laws.begin(), laws.end(), key) == laws.end()) {
      table.fail(key, "unknown key: neither law nor a registered guidance law's table; " +
                          suggestion(key, laws, true));
    }
    TableReader parameters = table.table(key);
    detail::read_block(parameters, guidance.law_parameters.kind(key),
                       guidance.law_parameters.at(key));
  }
  table.finish();
}

std::string vehicle_path(TableReader& top, const std::string& scenario_path) {
  const std::string vehicle_file = top.string("vehicle");
  namespace fs = std::filesystem;
  const fs::path path = fs::path(scenario_path).parent_path() / vehicle_file;
  std::error_code ec;
  if (vehicle_file.empty() || fs::is_directory(path, ec)) {
    top.fail("vehicle", "must name a vehicle file (a path relative to the scenario file), got '" +
                            vehicle_file + "'");
  }
  // Only a path that is not there is "not found"; one that cannot be looked at (no permission
  // on a folder) goes on to the reader, which says why it cannot be read.
  if (!fs::exists(path, ec) && !ec) {
    top.fail("vehicle", "vehicle file '" + path.string() +
                            "' not found (paths are relative to the scenario file)");
  }
  return path.lexically_normal().string();
}

// `allow_six_dof`: a 6-DOF vehicle file becomes the scenario's six_dof_plant; false refuses one.
Scenario read_scenario(const toml::table& root, const std::string& path, bool allow_six_dof) {
  TableReader top(root, path, "");
  top.expect({"name", "description", "vehicle", "seed", "timing", "propulsion", "initial",
              "sensors", "current", "heading", "depth", "guidance", "metrics", "kind"});
  Scenario s;
  s.file = path;
  s.name = top.string("name");
  s.description = top.string_or("description", "");
  top.choice("kind", {"scenario"}, "scenario");
  const std::string vehicle_file = vehicle_path(top, path);
  const bool six_dof = is_six_dof_vehicle_file(vehicle_file);
  if (six_dof && !allow_six_dof) {
    top.fail("vehicle", "names a 6-DOF vehicle file ('" + vehicle_file + "', dynamics = \"" +
                            std::string(kSixDofDynamics) +
                            "\"), which this reader does not take (the turning test and "
                            "`reproduce` run the Sprite 200 kind only); `auvsim run`, `validate`, "
                            "campaigns and load_scenario_with_plant take both");
  }
  if (six_dof) {
    s.six_dof_plant = load_six_dof_vehicle(vehicle_file);
  } else {
    s.vehicle = load_vehicle(vehicle_file);
  }
  const std::int64_t seed = top.integer_or("seed", 1);
  if (seed < 0) top.fail("seed", "must be an integer ≥ 0, got " + std::to_string(seed));
  s.seed = static_cast<std::uint64_t>(seed);

  if (auto timing = top.optional_table("timing")) {
    // Their ranges and relations are checked with the rest by Scenario::validate (at the line
    // of the key); a log period not given is the control period.
    const bool log_period_given = timing->has("log_period_s");
    read_registry_keys(*timing, "timing.", s);
    if (!log_period_given) s.timing.log_period_s = s.timing.control_period_s;
  }
  if (auto propulsion = top.optional_table("propulsion")) {
    read_registry_keys(*propulsion, "propulsion.", s);
  }
  if (six_dof) {
    // What the autopilot reads: the plant's 5-DOF view at the scenario's rpm.
    try {
      s.vehicle = autopilot_view(*s.six_dof_plant, s.propeller_rpm);
    } catch (const InvalidParameterError& error) {
      top.fail("vehicle", "6-DOF vehicle '" + vehicle_file + "': " + error.error().key + ": " +
                              error.error().message);
    }
  }
  if (auto sensors = top.optional_table("sensors")) {
    SensorNoise& n = s.sensors;
    detail::read_parameter_values(*sensors, n);
    if (auto error = n.validate()) sensors->fail(*error);
    sensors->finish();
  }
  if (auto initial = top.optional_table("initial")) read_registry_keys(*initial, "initial.", s);
  if (auto current = top.optional_table("current")) s.current = read_current(*current);
  // The law first: a path-following one gives the references the axes' schedules would.
  if (auto guidance = top.optional_table("guidance")) read_guidance(*guidance, s.guidance);
  const GuidanceLaw* law = find_guidance_law(s.guidance.law);
  const std::string path_law = law != nullptr && law->follows_path ? s.guidance.law : "";
  read_axis(top, ControlAxis::heading, "values_deg", deg_to_rad(1.0), s.guidance.heading,
            s.guidance.heading_prefilter, s.heading, path_law);
  read_axis(top, ControlAxis::depth, "values_m", 1.0, s.guidance.depth, s.guidance.depth_prefilter,
            s.depth, path_law);
  if (auto metrics = top.optional_table("metrics")) {
    for (auto [key, start, end] :
         {std::tuple{"heading_window_s", &s.metrics.heading_start_s, &s.metrics.heading_end_s},
          std::tuple{"depth_window_s", &s.metrics.depth_start_s, &s.metrics.depth_end_s}}) {
      if (!metrics->has(key)) {
        metrics->allow(key);
        continue;
      }
      const std::vector<double> window = metrics->number_array(key);
      // The order of the two is checked with the rest by Scenario::validate.
      if (window.size() != 2) {
        metrics->fail(key, "must be [start, end] with 0 ≤ start < end, got " +
                               std::to_string(window.size()) + " numbers");
      }
      *start = window[0];
      *end = window[1];
    }
    s.metrics.asse_tail_fraction = metrics->number_or("asse_tail_fraction", 0.5);
    metrics->finish();
  }
  top.finish();
  if (auto error = s.validate()) {
    throw InputError(path, detail::line_of_path(root, error->key), error->key, error->message);
  }
  return s;
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  return read_scenario(detail::parse_toml_file(path), path, false);
}

Scenario load_scenario_from_text(std::string_view text, const std::string& path) {
  return read_scenario(detail::parse_toml_text(text, path), path, false);
}

Scenario load_scenario_with_plant(const std::string& path) {
  return read_scenario(detail::parse_toml_file(path), path, true);
}

Scenario load_scenario_with_plant_from_text(std::string_view text, const std::string& path) {
  return read_scenario(detail::parse_toml_text(text, path), path, true);
}

}  // namespace auvsim

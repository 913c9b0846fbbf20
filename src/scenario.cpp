#include "auvsim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "auvsim/error.hpp"
#include "auvsim/util.hpp"
#include "gain_tables.hpp"
#include "toml_reader.hpp"

namespace auvsim {

namespace {

using detail::TableReader;

const std::vector<std::string> kCurrentModels = {"none", "constant", "varying_direction",
                                                 "random_speed"};

CurrentConfig read_current(TableReader& table) {
  CurrentConfig c;
  const std::string model = table.choice("model", kCurrentModels, "none");
  if (model == "none") {
    c.model = CurrentModel::none;
  } else if (model == "constant") {
    c.model = CurrentModel::constant;
  } else if (model == "varying_direction") {
    c.model = CurrentModel::varying_direction;
  } else {
    c.model = CurrentModel::random_speed;
  }
  c.start_s = table.number_or("start_s", 0.0);
  if (c.start_s < 0) table.fail("start_s", "must be ≥ 0 s");
  if (c.model != CurrentModel::none) {
    c.speed_mps = table.number("speed_mps");
    if (c.speed_mps < 0 || c.speed_mps > 5) table.fail("speed_mps", "must be in [0, 5] m/s");
    c.heading_rad = deg_to_rad(table.number("heading_deg"));
    c.elevation_rad = deg_to_rad(table.number("elevation_deg"));
    if (std::abs(c.elevation_rad) > kPi / 2) table.fail("elevation_deg", "must be in [−90, 90]");
  }
  if (c.model == CurrentModel::varying_direction || c.model == CurrentModel::random_speed) {
    c.heading_amplitude_rad = deg_to_rad(table.number("heading_amplitude_deg"));
    c.elevation_amplitude_rad = deg_to_rad(table.number("elevation_amplitude_deg"));
    c.angular_frequency_radps = table.number("angular_frequency_radps");
  }
  if (c.model == CurrentModel::random_speed) {
    c.speed_std_mps = table.number("speed_std_mps");
    if (c.speed_std_mps < 0) table.fail("speed_std_mps", "must be ≥ 0 m/s");
    c.correlation_time_s = table.positive("correlation_time_s");
    c.sample_period_s = table.positive_or("sample_period_s", 0.05);
    if (c.sample_period_s > c.correlation_time_s) {
      table.fail("sample_period_s", "must not exceed correlation_time_s");
    }
  }
  const std::vector<std::string> all = {"model",
                                        "start_s",
                                        "speed_mps",
                                        "heading_deg",
                                        "elevation_deg",
                                        "heading_amplitude_deg",
                                        "elevation_amplitude_deg",
                                        "angular_frequency_radps",
                                        "speed_std_mps",
                                        "correlation_time_s",
                                        "sample_period_s"};
  const std::vector<std::string> unread = table.unread_keys();
  for (const std::string& key : unread) {
    if (std::find(all.begin(), all.end(), key) != all.end()) {
      std::string used;
      for (const std::string& name : all) {
        if (name == "model" || std::find(unread.begin(), unread.end(), name) != unread.end()) {
          continue;
        }
        if (!used.empty()) used += ", ";
        used += name;
      }
      table.fail(key, "is not used by current model '" + model + "' (it reads " + used +
                          "); remove the key or choose a model that uses it");
    }
  }
  table.finish();
  return c;
}

ReferenceSchedule read_reference(TableReader& table, const char* values_key, double to_internal,
                                 ReferencePrefilter& prefilter) {
  const std::string kind = table.choice("kind", {"steps", "breakpoints"}, "steps");
  const std::vector<double> times = table.number_array("times_s");
  std::vector<double> values = table.number_array(values_key);
  if (times.empty()) table.fail("times_s", "must hold at least one time");
  if (times.size() != values.size()) {
    table.fail(values_key, "must have as many entries as times_s (" + std::to_string(times.size()) +
                               "), has " + std::to_string(values.size()));
  }
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) {
      table.fail("times_s", "must be strictly increasing: entry " + std::to_string(i) + " (" +
                                detail::number_text(times[i]) + " s) does not follow entry " +
                                std::to_string(i - 1) + " (" + detail::number_text(times[i - 1]) +
                                " s)");
    }
  }
  if (times.front() < 0) table.fail("times_s", "must start at a time ≥ 0");
  for (double& value : values) value *= to_internal;
  prefilter.time_constant_s = table.number_or("prefilter_time_constant_s", 0.0);
  if (prefilter.time_constant_s < 0)
    table.fail("prefilter_time_constant_s", "must be ≥ 0 (0 = off)");
  table.finish();
  return ReferenceSchedule(
      kind == "steps" ? ReferenceSchedule::Kind::steps : ReferenceSchedule::Kind::breakpoints,
      times, std::move(values));
}

ControllerSpec spec_for(const std::string& type, const std::vector<ControllerSpec>& gains,
                        const std::string& file, const std::string& table, int line) {
  for (const ControllerSpec& spec : gains) {
    if (spec.type == type) return spec;
  }
  ControllerSpec spec;
  spec.type = type;
  spec.file = file;
  spec.table = table;
  spec.line = line;
  return spec;
}

void read_axis(TableReader& top, const char* axis_name, const char* values_key, double to_internal,
               Scenario& s) {
  TableReader axis = top.table(axis_name);
  const bool heading = std::string(axis_name) == "heading";
  const std::string type = axis.choice("controller", controller_type_names(), "none");
  const int line = axis.line_of("controller");
  double fixed_fin_deg = 0;
  if (type == "fixed") {
    fixed_fin_deg = axis.number("fixed_fin_deg");
    // A command beyond the servo limit would be saturated without a word: refuse it.
    const double limit_deg = rad_to_deg(s.vehicle.servo.max_angle_rad);
    if (std::abs(fixed_fin_deg) > limit_deg * (1 + 1e-9)) {
      axis.fail("fixed_fin_deg", "must be within ±" + detail::number_text(limit_deg) +
                                     " (the vehicle's servo.max_angle_deg), got " +
                                     detail::number_text(fixed_fin_deg));
    }
  } else if (axis.has("fixed_fin_deg")) {
    axis.fail("fixed_fin_deg", "is only used with controller = \"fixed\"");
  }
  TableReader reference = axis.table("reference");
  ReferencePrefilter& prefilter = heading ? s.heading_prefilter : s.depth_prefilter;
  (heading ? s.heading_reference : s.depth_reference) =
      read_reference(reference, values_key, to_internal, prefilter);
  std::vector<ControllerSpec> gains = detail::read_gain_tables(axis, axis_name);
  axis.finish();

  // Every gain table is checked now, so a typo in a family not selected still fails early.
  for (const ControllerSpec& spec : gains) {
    if (heading) {
      (void)make_heading_controller(spec, s.vehicle);
    } else {
      (void)make_depth_controller(spec, s.vehicle);
    }
  }
  ControllerSpec chosen =
      spec_for(type, gains, axis.file(), std::string(axis_name) + ".controller", line);
  chosen.fixed_fin_rad = deg_to_rad(fixed_fin_deg);
  (heading ? s.heading_controller : s.depth_controller) = chosen;
  (heading ? s.heading_gains : s.depth_gains) = std::move(gains);
}

}  // namespace

namespace detail {

std::vector<ControllerSpec> read_gain_tables(TableReader& axis, const std::string& axis_name) {
  std::vector<ControllerSpec> specs;
  auto gains = axis.optional_table("gains");
  if (!gains) return specs;
  // Gains only make sense for the families with a control law.
  std::vector<std::string> families;
  for (const std::string& name : controller_type_names()) {
    if (name != "none" && name != "fixed") families.push_back(name);
  }
  for (const std::string& type : gains->unread_keys()) {
    if (std::find(families.begin(), families.end(), type) == families.end()) {
      gains->fail(type, "unknown controller family '" + type + "' for a gain table; " +
                            suggestion(type, families, true));
    }
    TableReader family = gains->table(type);
    ControllerSpec spec;
    spec.type = type;
    spec.file = axis.file();
    spec.table = axis_name + ".gains." + type;
    spec.line = family.line();
    for (const std::string& key : family.unread_keys()) {
      spec.gains.push_back({key, family.number(key), family.line_of(key)});
    }
    family.finish();
    specs.push_back(std::move(spec));
  }
  gains->finish();
  return specs;
}

}  // namespace detail

Scenario load_scenario(const std::string& path) {
  const toml::table root = detail::parse_toml_file(path);
  TableReader top(root, path, "");
  top.expect({"name", "description", "vehicle", "seed", "timing", "propulsion", "initial",
              "current", "heading", "depth", "metrics"});
  Scenario s;
  s.file = path;
  s.name = top.string("name");
  s.description = top.string_or("description", "");
  const std::string vehicle_file = top.string("vehicle");
  const std::filesystem::path vehicle_path =
      std::filesystem::path(path).parent_path() / vehicle_file;
  if (!std::filesystem::exists(vehicle_path)) {
    top.fail("vehicle", "vehicle file '" + vehicle_path.string() +
                            "' not found (paths are relative to the scenario file)");
  }
  s.vehicle = load_vehicle(vehicle_path.lexically_normal().string());
  const std::int64_t seed = top.integer_or("seed", 1);
  if (seed < 0) top.fail("seed", "must be ≥ 0");
  s.seed = static_cast<std::uint64_t>(seed);

  if (auto timing = top.optional_table("timing")) {
    s.timing.plant_step_s = timing->positive_or("plant_step_s", s.timing.plant_step_s);
    s.timing.control_period_s = timing->positive_or("control_period_s", s.timing.control_period_s);
    s.timing.duration_s = timing->positive_or("duration_s", s.timing.duration_s);
    s.timing.log_period_s = timing->positive_or("log_period_s", s.timing.control_period_s);
    timing->finish();
  }
  if (auto propulsion = top.optional_table("propulsion")) {
    s.propeller_rpm = propulsion->number_or("rpm", s.propeller_rpm);
    if (std::abs(s.propeller_rpm) > s.vehicle.thruster.max_rpm) {
      propulsion->fail("rpm", "must be within ±" + detail::number_text(s.vehicle.thruster.max_rpm) +
                                  " (the vehicle's thruster.max_rpm), got " +
                                  detail::number_text(s.propeller_rpm));
    }
    propulsion->finish();
  }
  if (auto initial = top.optional_table("initial")) {
    s.initial_state[kUr] = initial->number_or("u_r_mps", 0.0);
    s.initial_state[kZ] = initial->number_or("z_m", 0.0);
    s.initial_state[kPsi] = deg_to_rad(initial->number_or("psi_deg", 0.0));
    s.initial_state[kTheta] = deg_to_rad(initial->number_or("theta_deg", 0.0));
    if (std::abs(s.initial_state[kTheta]) >= deg_to_rad(80)) {
      initial->fail("theta_deg", "must be within ±80° (the 5-DOF kinematics are singular at 90°)");
    }
    initial->finish();
  }
  if (auto current = top.optional_table("current")) {
    s.current = read_current(*current);
  }
  read_axis(top, "heading", "values_deg", deg_to_rad(1.0), s);
  read_axis(top, "depth", "values_m", 1.0, s);
  if (auto metrics = top.optional_table("metrics")) {
    for (auto [key, start, end] :
         {std::tuple{"heading_window_s", &s.metrics.heading_start_s, &s.metrics.heading_end_s},
          std::tuple{"depth_window_s", &s.metrics.depth_start_s, &s.metrics.depth_end_s}}) {
      if (!metrics->has(key)) {
        metrics->allow(key);
        continue;
      }
      const std::vector<double> window = metrics->number_array(key);
      if (window.size() != 2 || !(window[1] > window[0]) || window[0] < 0) {
        metrics->fail(key, "must be [start, end] with 0 ≤ start < end");
      }
      *start = window[0];
      *end = window[1];
    }
    s.metrics.asse_tail_fraction = metrics->number_or("asse_tail_fraction", 0.5);
    if (!(s.metrics.asse_tail_fraction > 0 && s.metrics.asse_tail_fraction <= 1)) {
      metrics->fail("asse_tail_fraction", "must be in (0, 1]");
    }
    metrics->finish();
  }
  top.finish();
  try {
    validate_scenario(s);
  } catch (const InputError& error) {
    detail::rethrow_with_line(error, root);
  }
  return s;
}

void validate_scenario(const Scenario& s) {
  using detail::number_text;
  const auto fail = [&](const char* key, const std::string& message) {
    throw InputError(s.file, 0, key, message);
  };
  const Timing& t = s.timing;
  for (auto [value, key] : {std::pair{t.plant_step_s, "timing.plant_step_s"},
                            {t.control_period_s, "timing.control_period_s"},
                            {t.duration_s, "timing.duration_s"},
                            {t.log_period_s, "timing.log_period_s"}}) {
    if (!(value > 0) || !std::isfinite(value)) {
      fail(key, "must be a finite number > 0, got " + number_text(value));
    }
  }
  // RK4 resolves a first-order lag well when the step is at most a tenth of its time constant;
  // the fastest time constant of the plant is the fin servo's.
  const double fastest = s.vehicle.servo.time_constant_s;
  if (t.plant_step_s > fastest / 10 * (1 + 1e-9)) {
    fail("timing.plant_step_s", "is too large for the vehicle's servo.time_constant_s (" +
                                    number_text(fastest) + " s): must be ≤ " +
                                    number_text(fastest / 10) + " s (a tenth of it), got " +
                                    number_text(t.plant_step_s) + " s");
  }
  const auto is_multiple = [](double big, double small) {
    const double ratio = big / small;
    return ratio >= 1 - 1e-9 && std::abs(ratio - std::round(ratio)) < 1e-6;
  };
  if (t.control_period_s < t.plant_step_s * (1 - 1e-9)) {
    fail("timing.control_period_s",
         "must be ≥ plant_step_s (" + number_text(t.plant_step_s) + " s), got " +
             number_text(t.control_period_s) +
             " s; the plant may step faster than the controller, not slower");
  }
  if (!is_multiple(t.control_period_s, t.plant_step_s)) {
    fail("timing.control_period_s", "must be a whole multiple of plant_step_s (" +
                                        number_text(t.plant_step_s) + " s), got " +
                                        number_text(t.control_period_s) + " s");
  }
  if (!is_multiple(t.log_period_s, t.control_period_s)) {
    fail("timing.log_period_s", "must be a whole multiple of control_period_s (" +
                                    number_text(t.control_period_s) + " s), got " +
                                    number_text(t.log_period_s) + " s");
  }
  if (!(t.duration_s >= t.control_period_s) || t.duration_s > 1e6) {
    fail("timing.duration_s",
         "must be in [control_period_s, 1e6] s, got " + number_text(t.duration_s) + " s");
  }
  // The run lasts a whole number of control ticks; anything else would be rounded silently.
  if (!is_multiple(t.duration_s, t.control_period_s)) {
    fail("timing.duration_s", "must be a whole multiple of control_period_s (" +
                                  number_text(t.control_period_s) + " s), got " +
                                  number_text(t.duration_s) + " s");
  }
  validate_current(s.current, s.file);
}

void select_controller_family(Scenario& s, const std::string& heading_type,
                              const std::string& depth_type) {
  s.heading_controller = spec_for(heading_type, s.heading_gains, s.file, "heading.controller", 0);
  s.depth_controller = spec_for(depth_type, s.depth_gains, s.file, "depth.controller", 0);
}

}  // namespace auvsim

#include "auvsim/sim/scenario_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "auvsim/control/family_registry.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/guidance/guidance_registry.hpp"

namespace auvsim {

namespace {

/// Adds the entries of the struct table P under `prefix`; `field` picks the struct in a
/// scenario.
template <class P, class Field>
void add_table(std::vector<ScenarioParameter>& out, const std::string& prefix, Field field) {
  for (const Parameter<P>& p : P::parameters()) {
    const Parameter<P>* entry = &p;  // the tables are static arrays: the pointer stays valid
    ScenarioParameter s;
    s.name = prefix + std::string(p.name);
    s.unit = std::string(p.unit);
    s.description = std::string(p.description);
    s.choices.assign(p.choices.begin(), p.choices.end());
    s.range = p.range;
    s.get = [entry, field](const Scenario& scenario) {
      return entry->get(field(const_cast<Scenario&>(scenario)));
    };
    s.set = [entry, field](Scenario& scenario, double value) {
      entry->set(field(scenario), value);
    };
    out.push_back(std::move(s));
  }
}

/// The entries of the table P that is `member` of the scenario's vehicle, under `prefix`.
template <class P>
void add_vehicle_table(std::vector<ScenarioParameter>& out, const std::string& prefix,
                       P Vehicle::*member) {
  add_table<P>(out, prefix, [member](Scenario& s) -> P& { return s.vehicle.*member; });
}

/// The entries of the block `name` of a scenario's named blocks (a family's gains, a law's
/// parameters; `blocks` picks them), under `prefix` + name + ".".
void add_block(std::vector<ScenarioParameter>& out, const std::string& prefix,
               const std::string& name, const BlockKind& kind, NamedBlocks& (*blocks)(Scenario&)) {
  for (const BlockParameter& p : kind.parameters) {
    const BlockParameter* entry = &p;  // registry entries never move
    ScenarioParameter s;
    s.name = prefix + name + "." + p.name;
    s.unit = p.unit;
    s.description = p.description;
    s.choices = p.choices;
    s.range = p.range;
    s.get = [entry, blocks, name](const Scenario& scenario) {
      // Read through the const view: a block never written reads as its defaults, and the
      // scenario, which may be const, is not written (the non-const at() would insert them).
      const NamedBlocks& view = blocks(const_cast<Scenario&>(scenario));
      return entry->get(view.at(name));
    };
    s.set = [entry, blocks, name](Scenario& scenario, double value) {
      entry->set(blocks(scenario).at(name), value);
    };
    out.push_back(std::move(s));
  }
}

/// A choice among registered names (a controller type, a guidance law), by the index of the
/// name among `names`; `get` and `set` read and write the name in a scenario.
ScenarioParameter name_choice(std::string key, std::string description,
                              std::vector<std::string> names,
                              std::string_view (*get)(const Scenario&),
                              void (*set)(Scenario&, const std::string&)) {
  ScenarioParameter s;
  s.name = std::move(key);
  s.unit = "-";
  s.description = std::move(description);
  s.choices = names;
  s.get = [names, get](const Scenario& scenario) {
    return static_cast<double>(std::find(names.begin(), names.end(), get(scenario)) -
                               names.begin());
  };
  s.set = [names, set](Scenario& scenario, double value) {
    set(scenario, names.at(static_cast<std::size_t>(value)));
  };
  return s;
}

/// The gains of every registered family with a law on `axis`, under `prefix` + its name.
void add_gain_tables(std::vector<ScenarioParameter>& out, ControlAxis axis,
                     const std::string& prefix, NamedBlocks& (*gains)(Scenario&)) {
  for (const ControllerFamily* family : controller_families()) {
    if (const BlockKind* kind = family->gains(axis)) {
      add_block(out, prefix, family->name, *kind, gains);
    }
  }
}

/// The guidance law by name and the parameters of every registered law
/// ("guidance.<law>.<key>").
void add_guidance_laws(std::vector<ScenarioParameter>& out) {
  out.push_back(name_choice(
      "guidance.law", "the guidance law (guidance/guidance_registry.hpp)", guidance_law_names(),
      [](const Scenario& s) { return std::string_view(s.guidance.law); },
      [](Scenario& s, const std::string& name) { s.guidance.law = name; }));
  for (const GuidanceLaw* law : guidance_laws()) {
    add_block(out, "guidance.", law->name, law->parameters,
              [](Scenario& s) -> NamedBlocks& { return s.guidance.law_parameters; });
  }
  add_table<PathSwitching>(out, "guidance.path.",
                           [](Scenario& s) -> PathSwitching& { return s.guidance.path.following; });
}

/// A real field of the scenario written in `unit` (in degrees and stored in radians where
/// `degrees`).
void add_real(std::vector<ScenarioParameter>& out, std::string name, std::string unit,
              std::string description, double& (*field)(Scenario&), bool degrees) {
  ScenarioParameter s;
  s.name = std::move(name);
  s.unit = std::move(unit);
  s.description = std::move(description);
  s.get = [field, degrees](const Scenario& scenario) {
    const double value = field(const_cast<Scenario&>(scenario));
    return degrees ? rad_to_deg(value) : value;
  };
  s.set = [field, degrees](Scenario& scenario, double value) {
    field(scenario) = degrees ? deg_to_rad(value) : value;
  };
  out.push_back(std::move(s));
}

/// One control axis's keys: "<axis>.controller", "<axis>.fixed_fin_deg" (the `fin`'s command
/// of controller "fixed"), the prefilter's time constant and the gains of every family.
template <auto Axis, auto Prefilter>
void add_axis(std::vector<ScenarioParameter>& out, ControlAxis axis, std::string_view fin) {
  const std::string name(to_string(axis));
  out.push_back(name_choice(
      name + ".controller", "the " + name + " controller", controller_type_names(axis),
      [](const Scenario& s) { return (s.*Axis).type.name(); },
      [](Scenario& s, const std::string& type) { (s.*Axis).type = *parse_controller_type(type); }));
  add_real(
      out, name + ".fixed_fin_deg", "deg", std::string(fin) + " command of controller \"fixed\"",
      [](Scenario& s) -> double& { return (s.*Axis).fixed_fin_rad; }, true);
  add_real(
      out, name + ".reference.prefilter_time_constant_s", "s",
      "time constant of the " + name + " reference prefilter (0: off)",
      [](Scenario& s) -> double& { return (s.guidance.*Prefilter).time_constant_s; }, false);
  add_gain_tables(out, axis, name + ".gains.",
                  [](Scenario& s) -> NamedBlocks& { return (s.*Axis).gains.blocks(); });
}

/// 2^53: every whole number up to it is a double exactly.
constexpr double kLargestSeed = 9007199254740992.0;

#define AUVSIM_FIELD(expr) [](Scenario& s) -> double& { return s.expr; }

std::vector<ScenarioParameter> make_registry() {
  std::vector<ScenarioParameter> out;
  const auto real = [&](std::string name, std::string unit, std::string description,
                        double& (*field)(Scenario&), bool degrees = false) {
    add_real(out, std::move(name), std::move(unit), std::move(description), field, degrees);
  };
  const auto choice = [&](std::string name, std::vector<std::string> choices,
                          std::string description, std::function<double(const Scenario&)> get,
                          std::function<void(Scenario&, double)> set) {
    out.push_back({std::move(name), "-", std::move(description), std::move(choices), std::move(get),
                   std::move(set)});
  };

  {
    // Whole numbers up to 2^53, the largest range a double (a store's REAL column, a drawn
    // value) holds exactly.
    ScenarioParameter seed{
        "seed",
        "-",
        "seed of the random current (an integer ≥ 0)",
        {},
        [](const Scenario& s) { return static_cast<double>(s.seed); },
        [](Scenario& s, double v) {
          if (!(v >= 0) || v != std::floor(v) || v > kLargestSeed) {
            throw InvalidParameterError(
                {"seed", "must be an integer in [0, 2^53] (got " + number_text(v) + ")"});
          }
          s.seed = static_cast<std::uint64_t>(v);
        }};
    seed.range = Range::closed(0, kLargestSeed);
    seed.whole_number = true;
    out.push_back(std::move(seed));
  }
  real("timing.plant_step_s", "s", "RK4 step", AUVSIM_FIELD(timing.plant_step_s));
  real("timing.control_period_s", "s", "autopilot period", AUVSIM_FIELD(timing.control_period_s));
  real("timing.duration_s", "s", "length of the run", AUVSIM_FIELD(timing.duration_s));
  real("timing.log_period_s", "s", "trace rows every this long", AUVSIM_FIELD(timing.log_period_s));
  real("propulsion.rpm", "rpm", "propeller speed, held constant", AUVSIM_FIELD(propeller_rpm));
  real("initial.u_r_mps", "m/s", "initial surge through the water", AUVSIM_FIELD(initial.u_r_mps));
  real("initial.z_m", "m", "initial depth (NED, positive down)", AUVSIM_FIELD(initial.z_m));
  real("initial.psi_deg", "deg", "initial heading", AUVSIM_FIELD(initial.psi_rad), true);
  real("initial.theta_deg", "deg", "initial pitch", AUVSIM_FIELD(initial.theta_rad), true);
  add_table<SensorNoise>(
      out, "sensors.", [](Scenario & s) -> auto& { return s.sensors; });

  choice(
      "current.model", current_model_names(), "the current's model",
      [](const Scenario& s) { return static_cast<double>(static_cast<int>(s.current.model)); },
      [](Scenario& s, double v) {
        s.current.model = static_cast<CurrentModel>(static_cast<int>(v));
      });
  real("current.start_s", "s", "when the current switches on", AUVSIM_FIELD(current.start_s));
  real("current.speed_mps", "m/s", "U_C, the current's (mean) speed",
       AUVSIM_FIELD(current.speed_mps));
  real("current.heading_deg", "deg", "ψ_c, the current's (mean) direction from north",
       AUVSIM_FIELD(current.heading_rad), true);
  real("current.elevation_deg", "deg", "θ_c, the current's (mean) elevation, positive down",
       AUVSIM_FIELD(current.elevation_rad), true);
  real("current.heading_amplitude_deg", "deg", "amplitude of the direction's oscillation",
       AUVSIM_FIELD(current.heading_amplitude_rad), true);
  real("current.elevation_amplitude_deg", "deg", "amplitude of the elevation's oscillation",
       AUVSIM_FIELD(current.elevation_amplitude_rad), true);
  real("current.angular_frequency_radps", "rad/s", "ω of the direction's oscillation",
       AUVSIM_FIELD(current.angular_frequency_radps));
  real("current.speed_std_mps", "m/s", "σ of the random current speed",
       AUVSIM_FIELD(current.speed_std_mps));
  real("current.correlation_time_s", "s", "T_c of the random current speed",
       AUVSIM_FIELD(current.correlation_time_s));
  real("current.sample_period_s", "s", "grid of the random current speed",
       AUVSIM_FIELD(current.sample_period_s));
  // The changing current's speed and direction: each its value after the change, when the
  // change starts and its time constant (environment/current.hpp, model "changing").
  const auto changing = [&](const std::string& quantity, const std::string& suffix,
                            const std::string& unit, const std::string& symbol,
                            double& (*after)(Scenario&), double& (*change_s)(Scenario&),
                            double& (*time_constant_s)(Scenario&), bool degrees) {
    const std::string noun = quantity == "heading" ? "direction" : quantity;
    real("current.final_" + quantity + "_" + suffix, unit,
         symbol + "_1, the changing current's " + noun + " after its change", after, degrees);
    real("current." + quantity + "_change_s", "s",
         "t_" + symbol + ", when the changing current's " + noun + " starts to change", change_s);
    real("current." + quantity + "_time_constant_s", "s",
         "τ_" + symbol + " of the " + noun + "'s change (0: a step)", time_constant_s);
  };
  changing("speed", "mps", "m/s", "U", AUVSIM_FIELD(current.final_speed_mps),
           AUVSIM_FIELD(current.speed_change_s), AUVSIM_FIELD(current.speed_time_constant_s),
           false);
  changing("heading", "deg", "deg", "ψ", AUVSIM_FIELD(current.final_heading_rad),
           AUVSIM_FIELD(current.heading_change_s), AUVSIM_FIELD(current.heading_time_constant_s),
           true);

  add_axis<&Scenario::heading, &ReferenceGuidance::heading_prefilter>(out, ControlAxis::heading,
                                                                      "rudder");
  add_axis<&Scenario::depth, &ReferenceGuidance::depth_prefilter>(out, ControlAxis::depth,
                                                                  "elevator");
  add_guidance_laws(out);

  real("metrics.asse_tail_fraction", "-",
       "ASSE: the steady part of each reference segment is its final fraction",
       AUVSIM_FIELD(metrics.asse_tail_fraction));
  add_vehicle_table(out, "vehicle.body.", &Vehicle::body);
  add_vehicle_table(out, "vehicle.hydro.", &Vehicle::hydro);
  add_vehicle_table(out, "vehicle.fins.rudder.", &Vehicle::rudder);
  add_vehicle_table(out, "vehicle.fins.elevator.", &Vehicle::elevator);
  add_vehicle_table(out, "vehicle.servo.", &Vehicle::servo);
  add_vehicle_table(out, "vehicle.thruster.", &Vehicle::thruster);
  choice(
      "vehicle.model.pitch_restoring_sign", {"physical", "paper_literal"},
      "sign of the pitch restoring moment (docs/model.md, A1)",
      [](const Scenario& s) {
        return static_cast<double>(static_cast<int>(s.vehicle.model.pitch_restoring_sign));
      },
      [](Scenario& s, double v) {
        s.vehicle.model.pitch_restoring_sign = static_cast<PitchRestoringSign>(static_cast<int>(v));
      });
  choice(
      "vehicle.model.include_net_buoyancy", {"false", "true"},
      "add the net weight W − B along the body axes (docs/model.md, A2)",
      [](const Scenario& s) { return s.vehicle.model.include_net_buoyancy ? 1.0 : 0.0; },
      [](Scenario& s, double v) { s.vehicle.model.include_net_buoyancy = v != 0; });
  // A vehicle has no defaults: its file gives every value.
  const Scenario defaults;
  for (ScenarioParameter& p : out) {
    p.default_value =
        p.name.starts_with("vehicle.") ? std::numeric_limits<double>::quiet_NaN() : p.get(defaults);
  }
  return out;
}

#undef AUVSIM_FIELD

std::vector<std::string> registry_names() {
  std::vector<std::string> names;
  for (const ScenarioParameter& p : scenario_parameters()) names.push_back(p.name);
  return names;
}

const ScenarioParameter& require(std::string_view name) {
  const ScenarioParameter* p = find_scenario_parameter(name);
  if (p == nullptr) {
    throw InvalidParameterError(
        {std::string(name), "unknown scenario parameter; " + suggestion(name, registry_names())});
  }
  return *p;
}

}  // namespace

const std::vector<ScenarioParameter>& scenario_parameters() {
  // Rebuilt when a family or a guidance law is registered.
  return list_of_registered<ScenarioParameter, &make_registry>();
}

const ScenarioParameter* find_scenario_parameter(std::string_view name) {
  return find_by_name(scenario_parameters(), name);
}

double get_scenario_parameter(const Scenario& scenario, std::string_view name) {
  return require(name).get(scenario);
}

void set_scenario_parameter(Scenario& scenario, std::string_view name, double value) {
  const ScenarioParameter& p = require(name);
  if (p.is_choice() && !(value >= 0 && value < static_cast<double>(p.choices.size()) &&
                         value == std::floor(value))) {
    throw InvalidParameterError(
        {std::string(name), "must be the index of one of " + join(p.choices)});
  }
  p.set(scenario, value);
}

double scenario_parameter_choice(std::string_view name, std::string_view choice) {
  const ScenarioParameter& p = require(name);
  const auto it = std::find(p.choices.begin(), p.choices.end(), choice);
  if (it == p.choices.end()) {
    throw InvalidParameterError({std::string(name), "must be one of " + join(p.choices) +
                                                        " (got '" + std::string(choice) + "'); " +
                                                        suggestion(choice, p.choices)});
  }
  return static_cast<double>(it - p.choices.begin());
}

std::optional<ParameterError> unused_parameter(const Scenario& scenario, std::string_view name) {
  const std::string key(name);
  const auto unused = [&](std::string message) {
    return std::optional<ParameterError>(ParameterError{key, std::move(message)});
  };
  if (key.starts_with("current.") && key != "current.model") {
    const std::vector<std::string> reads = CurrentConfig::keys_of(scenario.current.model);
    const std::string field = key.substr(std::string_view("current.").size());
    if (std::find(reads.begin(), reads.end(), field) == reads.end()) {
      std::vector<std::string> used;
      for (const std::string& k : reads) {
        if (k != "model") used.push_back("current." + k);
      }
      return unused("is not used by current model '" +
                    std::string(to_string(scenario.current.model)) + "' (it reads " + join(used) +
                    "); choose a model that uses it (current.model) first");
    }
    return std::nullopt;
  }
  if (key.starts_with("guidance.path.")) {
    const GuidanceLaw* law = find_guidance_law(scenario.guidance.law);
    if (law != nullptr && !law->follows_path) {
      return unused("is read by the path-following laws only, but guidance.law is '" +
                    scenario.guidance.law + "'");
    }
    return std::nullopt;
  }
  for (const ControlAxis axis : {ControlAxis::heading, ControlAxis::depth}) {
    const std::string prefix(to_string(axis));
    const ControllerType type =
        axis == ControlAxis::heading ? scenario.heading.type : scenario.depth.type;
    if (key == prefix + ".fixed_fin_deg" && type != ControllerType::fixed) {
      return unused("is the fin command of controller \"fixed\", but " + prefix +
                    ".controller is '" + std::string(type.name()) + "'");
    }
  }
  return std::nullopt;
}

std::optional<GainKey> gain_key_of(std::string_view name) {
  for (const ControlAxis axis : {ControlAxis::heading, ControlAxis::depth}) {
    const std::string prefix = std::string(to_string(axis)) + ".gains.";
    if (!name.starts_with(prefix)) continue;
    const std::string_view rest = name.substr(prefix.size());
    return GainKey{axis, std::string(rest.substr(0, rest.find('.')))};
  }
  return std::nullopt;
}

std::vector<std::string> keys_without_default(const Scenario& scenario) {
  std::vector<std::string> out;
  for (const std::string& k : CurrentConfig::keys_of(scenario.current.model)) {
    if (k != "model" && k != "start_s" && k != "sample_period_s" &&
        !k.ends_with("_time_constant_s")) {
      out.push_back("current." + k);  // the time constants default to 0, a step
    }
  }
  if (scenario.heading.type == ControllerType::fixed) out.push_back("heading.fixed_fin_deg");
  if (scenario.depth.type == ControllerType::fixed) out.push_back("depth.fixed_fin_deg");
  return out;
}

}  // namespace auvsim

#include "auvsim/campaign/campaign.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/model/sprite200_lanes.hpp"
#include "auvsim/sim/lockstep.hpp"
#include "auvsim/sim/scenario_parameters.hpp"
#include "auvsim/sim/simulate.hpp"

namespace auvsim::campaign {

namespace {

/// The nominal vehicle for the autopilot, kept before the first change to the plant.
Vehicle& plant(Scenario& s) {
  if (!s.autopilot_vehicle) s.autopilot_vehicle = s.vehicle;
  return s.vehicle;
}

/// The hydrodynamic coefficient groups a campaign can scale.
struct CoefficientGroup {
  const char* name;
  const char* meaning;
  std::vector<const char*> coefficients;
};
const std::vector<CoefficientGroup>& coefficient_groups() {
  static const std::vector<CoefficientGroup> groups{
      {"added_mass",
       "added masses and inertias",
       {"X_udot", "Y_vdot", "Z_wdot", "M_qdot", "N_rdot"}},
      {"damping",
       "quadratic damping",
       {"X_uu", "Y_vv", "Y_rr", "Z_ww", "Z_qq", "M_qq", "M_ww", "N_rr", "N_vv"}},
      {"lift",
       "body lift and Munk moment (terms linear in u)",
       {"Y_uv", "Y_ur", "Z_uw", "Z_uq", "M_uw", "M_uq", "N_uv", "N_ur"}},
      {"coupling", "surge cross-coupling", {"X_wq", "X_qq", "X_vr", "X_rr"}},
  };
  return groups;
}

std::vector<CampaignParameter> make_parameters() {
  std::vector<CampaignParameter> out;
  const auto add = [&](std::string name, std::string unit, std::string meaning,
                       std::function<void(Scenario&, double)> apply) {
    out.push_back({std::move(name), std::move(unit), std::move(meaning), std::move(apply), {}});
  };
  add("vehicle.mass_scale", "—", "plant mass and weight × value (the autopilot keeps nominal)",
      [](Scenario& s, double v) {
        Vehicle& p = plant(s);
        p.body.mass_kg *= v;
        p.body.weight_N *= v;
      });
  add("vehicle.buoyancy_scale", "—", "plant buoyancy × value",
      [](Scenario& s, double v) { plant(s).body.buoyancy_N *= v; });
  for (const CoefficientGroup& group : coefficient_groups()) {
    const std::vector<const char*> members = group.coefficients;
    add(std::string("vehicle.hydro.") + group.name + "_scale", "—",
        std::string("plant ") + group.meaning + " × value", [members](Scenario& s, double v) {
          HydroCoefficients& h = plant(s).hydro;
          for (const char* c : members) set_parameter(h, c, get_parameter(h, c) * v);
        });
  }
  for (const std::string& c : parameter_names<HydroCoefficients>()) {
    add("vehicle.hydro." + c + "_scale", "—", "plant " + c + " × value",
        [c](Scenario& s, double v) {
          HydroCoefficients& h = plant(s).hydro;
          set_parameter(h, c, get_parameter(h, c) * v);
        });
  }
  // Every other number of a scenario by its key (sim/scenario_parameters.hpp): the gains of
  // every family, the timing, the current's other settings, the references' prefilters, the
  // metric windows. Not the choices (the arms choose the controllers; a current model needs
  // its own parameters), and not the vehicle's own keys, which a campaign varies as model
  // errors of the plant above (the autopilot keeping the nominal vehicle).
  // The vehicle's own keys vary the plant only (a model error; the autopilot keeps the
  // nominal vehicle): vehicle.hydro.X_uu with mode = "scale" is vehicle.hydro.X_uu_scale.
  for (const ScenarioParameter& p : scenario_parameters()) {
    const bool named = std::any_of(out.begin(), out.end(),
                                   [&](const CampaignParameter& c) { return c.name == p.name; });
    if (named || p.is_choice()) continue;
    if (p.name.starts_with("vehicle.")) {
      add(p.name, p.unit, "plant " + p.description + " (the autopilot keeps the nominal)",
          [set = p.set](Scenario& s, double v) {
            (void)plant(s);  // keeps the nominal vehicle for the autopilot first
            set(s, v);
          });
    } else {
      add(p.name, p.unit, p.description, p.set);
    }
    out.back().value = p.get;
  }
  return out;
}

}  // namespace

const std::vector<std::string>& distribution_kind_names() {
  static const std::vector<std::string> names{"uniform", "normal", "log_uniform",
                                              "choice",  "list",   "sequence"};
  return names;
}

std::optional<ParameterError> Distribution::validate() const {
  const auto bad = [](const char* key, const std::string& message) {
    return ParameterError{key, message};
  };
  switch (kind) {
    case DistributionKind::uniform:
    case DistributionKind::log_uniform:
      if (!std::isfinite(min)) return bad("min", "must be a finite number");
      if (!std::isfinite(max)) return bad("max", "must be a finite number");
      if (!(min < max)) {
        return bad("max", "must be > min (" + number_text(min) + "), got " + number_text(max));
      }
      if (kind == DistributionKind::log_uniform && !(min > 0)) {
        return bad("min", "must be > 0 for log_uniform, got " + number_text(min));
      }
      return std::nullopt;
    case DistributionKind::normal: {
      if (!std::isfinite(mean)) return bad("mean", "must be a finite number");
      if (!std::isfinite(std) || std < 0) {
        return bad("std", "must be ≥ 0, got " + number_text(std));
      }
      if (!(min < max)) {
        return bad("max", "must be > min (" + number_text(min) + "), got " + number_text(max));
      }
      // Rejection sampling needs the interval to hold a fair share of the law: at least one
      // of its points within 4 σ of the mean.
      const double nearest = std::clamp(mean, min, max);
      if (std == 0 ? (mean < min || mean > max) : std::abs(nearest - mean) > 4 * std) {
        return bad("min", "the truncation [" + number_text(min) + ", " + number_text(max) +
                              "] lies more than 4 std from the mean " + number_text(mean));
      }
      return std::nullopt;
    }
    case DistributionKind::choice:
    case DistributionKind::list:
      if (values.empty()) return bad("values", "must list at least one value");
      for (double v : values) {
        if (!std::isfinite(v)) return bad("values", "must be finite numbers");
      }
      if (kind == DistributionKind::choice && !weights.empty()) {
        if (weights.size() != values.size()) {
          return bad("weights", "must have one weight per value (" + std::to_string(values.size()) +
                                    "), got " + std::to_string(weights.size()));
        }
        double total = 0;
        for (double w : weights) {
          if (!std::isfinite(w) || w < 0) {
            return bad("weights", "must be ≥ 0, got " + number_text(w));
          }
          total += w;
        }
        if (!(total > 0)) return bad("weights", "must not all be 0");
      }
      if (kind == DistributionKind::list && !weights.empty()) {
        return bad("weights", "only a choice has weights");
      }
      return std::nullopt;
    case DistributionKind::sequence:
      if (!std::isfinite(start)) return bad("start", "must be a finite number");
      if (!std::isfinite(step)) return bad("step", "must be a finite number");
      return std::nullopt;
  }
  return std::nullopt;
}

double Distribution::draw(CounterRandom& random, std::uint64_t sample) const {
  switch (kind) {
    case DistributionKind::uniform:
      return min + (max - min) * random.uniform();
    case DistributionKind::log_uniform:
      return std::exp(std::log(min) + (std::log(max) - std::log(min)) * random.uniform());
    case DistributionKind::normal:
      if (std == 0) return mean;
      for (int attempt = 0; attempt < 1'000'000; ++attempt) {
        const double x = mean + std * random.normal();
        if (x >= min && x <= max) return x;
      }
      throw InvalidParameterError({"min", "truncated normal: no draw fell inside the bounds"});
    case DistributionKind::choice: {
      if (weights.empty()) {
        const auto i = static_cast<std::size_t>(random.uniform() * values.size());
        return values[std::min(i, values.size() - 1)];
      }
      double total = 0;
      for (double w : weights) total += w;
      double u = random.uniform() * total;
      for (std::size_t i = 0; i < values.size(); ++i) {
        if (u < weights[i]) return values[i];
        u -= weights[i];
      }
      return values.back();
    }
    case DistributionKind::list:
      return values[sample % values.size()];
    case DistributionKind::sequence:
      return start + step * static_cast<double>(sample);
  }
  return 0;
}

const std::vector<std::string>& variation_mode_names() {
  static const std::vector<std::string> names{"set", "scale", "offset"};
  return names;
}

const std::vector<CampaignParameter>& campaign_parameters() {
  // Rebuilt when a family or a guidance law is registered (their keys are scenario keys).
  return list_of_registered<CampaignParameter, &make_parameters>();
}

const CampaignParameter* find_campaign_parameter(std::string_view name) {
  return find_by_name(campaign_parameters(), name);
}

namespace {
/// Every metric a campaign can keep: those every run fills, then the path-following ones.
const std::vector<const RunMetricField*>& campaign_metric_fields() {
  static const std::vector<const RunMetricField*> fields = [] {
    std::vector<const RunMetricField*> out;
    for (const RunMetricField& f : run_metric_fields()) out.push_back(&f);
    for (const RunMetricField& f : path_metric_fields()) out.push_back(&f);
    return out;
  }();
  return fields;
}
}  // namespace

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const RunMetricField* field : campaign_metric_fields()) out.emplace_back(field->name);
    return out;
  }();
  return names;
}

const std::vector<std::string>& default_metric_names(bool follows_path) {
  static const std::vector<std::string> without_path(
      metric_names().begin(), metric_names().begin() + run_metric_fields().size());
  return follows_path ? metric_names() : without_path;
}

std::string_view metric_unit(std::string_view name) {
  for (const RunMetricField* field : campaign_metric_fields()) {
    if (field->name == name) return field->unit;
  }
  return "";
}

std::optional<std::size_t> metric_index(std::string_view name) {
  const std::vector<std::string>& names = metric_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<std::size_t>(it - names.begin());
}

std::vector<double> metric_values(const RunMetrics& m) {
  std::vector<double> out;
  out.reserve(campaign_metric_fields().size());
  for (const RunMetricField* field : campaign_metric_fields()) out.push_back(field->get(m));
  return out;
}

RunMetrics metrics_from_values(const std::vector<double>& v) {
  const std::vector<const RunMetricField*>& fields = campaign_metric_fields();
  if (v.size() != fields.size()) {
    throw std::invalid_argument("metrics_from_values: expected " + std::to_string(fields.size()) +
                                " values, got " + std::to_string(v.size()));
  }
  RunMetrics m;
  for (std::size_t i = 0; i < v.size(); ++i) fields[i]->set(m, v[i]);
  return m;
}

namespace {

/// A variation of a whole-number parameter (a seed) must draw whole numbers in its range, so
/// that the value stored is the value run: a discrete distribution of whole values, or a
/// sequence whose start, step and last value are whole and in range; set mode only.
std::optional<ParameterError> check_whole_number_draws(const Variation& v,
                                                       const ScenarioParameter& entry,
                                                       std::uint64_t samples,
                                                       const std::string& key) {
  const auto whole = [&](double x) {
    return std::isfinite(x) && x == std::floor(x) && entry.range.contains(x);
  };
  const auto whole_text = [](double x) { return fmt::format("{:.0f}", x); };
  const std::string what = "'" + v.parameter + "' takes whole numbers in [" +
                           whole_text(entry.range.lo) + ", " + whole_text(entry.range.hi) + "]";
  const Distribution& d = v.distribution;
  if (v.mode != VariationMode::set) {
    return ParameterError{key + ".mode", what + ": give mode = \"set\" (the default)"};
  }
  switch (d.kind) {
    case DistributionKind::uniform:
    case DistributionKind::normal:
    case DistributionKind::log_uniform:
      return ParameterError{key + ".distribution",
                            what +
                                ": draw it with sequence, list or choice (of whole numbers), not " +
                                distribution_kind_names()[static_cast<std::size_t>(d.kind)]};
    case DistributionKind::choice:
    case DistributionKind::list:
      for (std::size_t k = 0; k < d.values.size(); ++k) {
        if (!whole(d.values[k])) {
          return ParameterError{key + ".values", what + "; values[" + std::to_string(k) + "] is " +
                                                     number_text(d.values[k])};
        }
      }
      return std::nullopt;
    case DistributionKind::sequence: {
      const double last = d.start + d.step * static_cast<double>(samples - 1);
      if (!whole(d.start)) {
        return ParameterError{key + ".start", what + "; got " + number_text(d.start)};
      }
      if (!std::isfinite(d.step) || d.step != std::floor(d.step)) {
        return ParameterError{key + ".step",
                              what + ", so the step is one too; got " + number_text(d.step)};
      }
      if (!whole(last)) {
        return ParameterError{key + ".step", what + "; the last sample (" +
                                                 std::to_string(samples - 1) + ") would draw " +
                                                 number_text(last)};
      }
      return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<ParameterError> CampaignSpec::validate() const {
  if (samples < 1) return ParameterError{"samples", "must be ≥ 1, got 0"};
  if (arms.empty()) return ParameterError{"arms", "must list at least one arm"};
  if (samples > kMaxCampaignRuns / arms.size()) {
    return ParameterError{
        "samples", "must be at most " + std::to_string(kMaxCampaignRuns / arms.size()) + " with " +
                       std::to_string(arms.size()) + " arms (a campaign holds at most " +
                       std::to_string(kMaxCampaignRuns) + " runs), got " + std::to_string(samples)};
  }
  std::set<std::string> arm_names;
  for (std::size_t i = 0; i < arms.size(); ++i) {
    const std::string key = "arms[" + std::to_string(i) + "]";
    if (arms[i].name.empty()) return ParameterError{key + ".name", "must not be empty"};
    if (!arm_names.insert(arms[i].name).second) {
      return ParameterError{key + ".name", "'" + arms[i].name + "' names two arms"};
    }
    if (auto e = with_key_prefix(arms[i].heading_gains.validate(), key + ".heading.gains.")) {
      return e;
    }
    if (auto e = with_key_prefix(arms[i].depth_gains.validate(), key + ".depth.gains.")) return e;
  }
  std::set<std::string> varied;
  for (std::size_t i = 0; i < variations.size(); ++i) {
    const Variation& v = variations[i];
    const std::string key = "vary[" + std::to_string(i) + "]";
    if (find_campaign_parameter(v.parameter) == nullptr) {
      std::vector<std::string> names;
      for (const CampaignParameter& p : campaign_parameters()) names.push_back(p.name);
      return ParameterError{key + ".parameter", "unknown parameter '" + v.parameter + "'; " +
                                                    suggestion(v.parameter, names)};
    }
    if (const ScenarioParameter* entry = find_scenario_parameter(v.parameter);
        entry != nullptr && entry->whole_number) {
      if (auto e = check_whole_number_draws(v, *entry, samples, key)) return e;
    }
    if (v.mode != VariationMode::set && !find_campaign_parameter(v.parameter)->value) {
      return ParameterError{key + ".mode",
                            "'" + v.parameter +
                                "' is a scale of its own, which has no value to scale or "
                                "offset; give mode = \"set\" (the default)"};
    }
    if (!varied.insert(v.parameter).second) {
      return ParameterError{key + ".parameter", "'" + v.parameter + "' is varied twice"};
    }
    if (base.six_dof_plant && v.parameter.starts_with("vehicle.")) {
      return ParameterError{
          key + ".parameter",
          "'" + v.parameter +
              "' varies the Sprite 200 model, but the base "
              "scenario's plant is the 6-DOF '" +
              base.six_dof_plant->name +
              "', whose model a campaign does not vary yet; vary the current, the "
              "initial state, the sensors or the seed"};
    }
    // A parameter the arms' scenarios leave unread (the file loader's rule: a current
    // parameter of another model, a fixed fin command) would be drawn and mean nothing.
    {
      std::optional<ParameterError> unused;
      bool read_by_an_arm = false;
      for (const Arm& arm : arms) {
        Scenario as_run = base;
        as_run.heading.type = arm.heading;
        as_run.depth.type = arm.depth;
        auto e = unused_parameter(as_run, v.parameter);
        if (!e) read_by_an_arm = true;
        if (e && !unused) unused = e;
      }
      if (!read_by_an_arm && unused) {
        return ParameterError{key + ".parameter", "'" + v.parameter + "' " + unused->message};
      }
    }
    // A gain of a family no arm runs on that axis would be drawn and mean nothing.
    if (const std::optional<GainKey> gain = gain_key_of(v.parameter)) {
      const bool used = std::any_of(arms.begin(), arms.end(), [&](const Arm& arm) {
        return to_string(gain->axis == ControlAxis::heading ? arm.heading : arm.depth) ==
               gain->family;
      });
      if (!used) {
        return ParameterError{key + ".parameter", "'" + v.parameter + "' is a gain of " +
                                                      gain->family + " on the " +
                                                      std::string(to_string(gain->axis)) +
                                                      " axis, which no arm runs there"};
      }
    }
    if (auto e = with_key_prefix(v.distribution.validate(), key + ".")) return e;
  }
  for (const std::string& m : metrics) {
    const auto& names = metric_names();
    if (std::find(names.begin(), names.end(), m) == names.end()) {
      return ParameterError{"metrics", "unknown metric '" + m + "'; " + suggestion(m, names)};
    }
  }
  return std::nullopt;
}

SampleDraw draw_sample(const CampaignSpec& spec, std::uint64_t index) {
  SampleDraw draw;
  draw.index = index;
  for (std::size_t k = 0; k < spec.variations.size(); ++k) {
    CounterRandom random(spec.seed, index, k);
    draw.values.push_back(spec.variations[k].distribution.draw(random, index));
  }
  return draw;
}

Scenario sample_scenario(const CampaignSpec& spec, const SampleDraw& draw, std::size_t arm) {
  Scenario s = spec.base;
  const Arm& a = spec.arms.at(arm);
  s.heading.gains = a.heading_gains;
  s.depth.gains = a.depth_gains;
  select_controller_family(s, a.heading, a.depth);
  if (!a.guidance_law.empty()) s.guidance.law = a.guidance_law;
  if (a.guidance_parameters) s.guidance.law_parameters = *a.guidance_parameters;
  // After the arm's gains, so that a varied gain is the drawn one.
  for (std::size_t k = 0; k < spec.variations.size(); ++k) {
    const Variation& v = spec.variations[k];
    const CampaignParameter* p = find_campaign_parameter(v.parameter);
    const double x = draw.values[k];
    switch (v.mode) {
      case VariationMode::set:
        p->apply(s, x);
        break;
      case VariationMode::scale:
        p->apply(s, p->value(s) * x);
        break;
      case VariationMode::offset:
        p->apply(s, p->value(s) + x);
        break;
    }
  }
  return s;
}

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::ok:
      return "ok";
    case RunStatus::diverged:
      return "diverged";
    case RunStatus::failed:
      return "failed";
  }
  return "failed";
}

namespace {
/// The wall time since `start` [s].
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
/// A run that left the physical bounds: when, which variable, what happened.
void record_divergence(RunRecord& record, const SimulationError& e) {
  record.status = RunStatus::diverged;
  record.error_time_s = e.time_s();
  record.error_variable = e.variable();
  record.message = e.situation();
}
/// A run that could not be made or run at all.
void record_failure(RunRecord& record, const std::exception& e) {
  record.status = RunStatus::failed;
  record.message = e.what();
}
}  // namespace

RunRecord run_one(const CampaignSpec& spec, const SampleDraw& draw, std::size_t arm) {
  RunRecord record;
  record.sample = draw.index;
  record.arm = arm;
  const auto start = std::chrono::steady_clock::now();
  try {
    SimulationOptions metrics_only;
    metrics_only.keep_trace = false;
    record.metrics = simulate(sample_scenario(spec, draw, arm), metrics_only).metrics;
  } catch (const SimulationError& e) {
    record_divergence(record, e);
  } catch (const std::exception& e) {
    record_failure(record, e);
  }
  record.wall_s = seconds_since(start);
  return record;
}

std::vector<RunRecord> run_block(const CampaignSpec& spec, std::span<const SampleDraw> draws,
                                 std::span<const std::size_t> arms) {
  if (draws.size() != arms.size()) {
    throw std::invalid_argument("run_block: " + std::to_string(draws.size()) + " draws but " +
                                std::to_string(arms.size()) + " arms; give one arm per draw");
  }
  const auto run_each = [&] {
    std::vector<RunRecord> records;
    for (std::size_t i = 0; i < draws.size(); ++i)
      records.push_back(run_one(spec, draws[i], arms[i]));
    return records;
  };
  if (spec.base.six_dof_plant) return run_each();  // the lanes are the Sprite 200's
  const auto start = std::chrono::steady_clock::now();
  std::vector<RunRecord> records(draws.size());
  std::vector<Scenario> scenarios;
  std::vector<std::size_t> record_of_lane;
  for (std::size_t i = 0; i < draws.size(); ++i) {
    records[i].sample = draws[i].index;
    records[i].arm = arms[i];
    try {
      Scenario scenario = sample_scenario(spec, draws[i], arms[i]);
      validate_scenario(scenario);  // an invalid sample fails alone, as in run_one
      scenarios.push_back(std::move(scenario));
      record_of_lane.push_back(i);
    } catch (const std::exception& e) {
      record_failure(records[i], e);
    }
  }
  std::vector<LockstepRun> runs;
  try {
    runs = simulate_lockstep(scenarios);
  } catch (const std::exception&) {
    return run_each();  // a scenario the simulator refuses: each run says which, alone
  }
  for (std::size_t lane = 0; lane < runs.size(); ++lane) {
    RunRecord& record = records[record_of_lane[lane]];
    if (runs[lane].metrics) {
      record.metrics = *runs[lane].metrics;
    } else {
      record_divergence(record, *runs[lane].error);
    }
  }
  const double wall_s = seconds_since(start) / static_cast<double>(draws.size());
  for (RunRecord& record : records) record.wall_s = wall_s;
  return records;
}

std::vector<RunKey> all_runs(const CampaignSpec& spec) {
  std::vector<RunKey> out;
  out.reserve(spec.samples * spec.arms.size());
  for (std::uint64_t i = 0; i < spec.samples; ++i) {
    for (std::size_t a = 0; a < spec.arms.size(); ++a) out.push_back({i, a});
  }
  return out;
}

std::size_t run_campaign(const CampaignSpec& spec, const std::vector<RunKey>& todo,
                         const CampaignRunOptions& options, CampaignSink& sink) {
  struct Done {
    SampleDraw draw;
    RunRecord record;
  };
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<Done> queue;
  std::size_t next = 0, finished_workers = 0;
  bool stop = false;
  if (options.threads > kMaxCampaignThreads) {
    throw InvalidParameterError(
        {"threads", "must be at most " + std::to_string(kMaxCampaignThreads) + ", got " +
                        std::to_string(options.threads) + " (this machine has " +
                        std::to_string(std::thread::hardware_concurrency()) + " cores)"});
  }
  const unsigned workers = std::max(1u, options.threads);
  // A lane body the processor cannot run (AUVSIM_LANE_BODY) is refused before any run, not
  // taken by run_block as a reason to run each sample alone.
  if (options.lockstep) (void)preferred_lane_body();

  const std::size_t block = options.lockstep ? kPlantLanes : 1;
  const auto worker = [&] {
    std::vector<SampleDraw> draws;
    std::vector<std::size_t> arms;
    for (;;) {
      std::size_t first = 0, count = 0;
      {
        std::lock_guard lock(mutex);
        if (stop || next >= todo.size()) break;
        first = next;
        count = std::min(block, todo.size() - next);
        next += count;
      }
      draws.clear();
      arms.clear();
      for (std::size_t i = first; i < first + count; ++i) {
        draws.push_back(draw_sample(spec, todo[i].sample));
        arms.push_back(todo[i].arm);
      }
      std::vector<RunRecord> records =
          count == 1 ? std::vector<RunRecord>{run_one(spec, draws[0], arms[0])}
                     : run_block(spec, draws, arms);
      {
        std::lock_guard lock(mutex);
        for (std::size_t k = 0; k < count; ++k) {
          queue.push_back({std::move(draws[k]), std::move(records[k])});
        }
      }
      ready.notify_one();
    }
    {
      std::lock_guard lock(mutex);
      ++finished_workers;
    }
    ready.notify_one();
  };

  std::size_t completed = 0;
  std::exception_ptr failure;
  {
    std::vector<std::jthread> pool;
    for (unsigned k = 0; k < workers; ++k) pool.emplace_back(worker);
    std::unique_lock lock(mutex);
    for (;;) {
      ready.wait_for(lock, std::chrono::milliseconds(200),
                     [&] { return !queue.empty() || finished_workers == workers; });
      while (!queue.empty()) {
        Done done = std::move(queue.front());
        queue.pop_front();
        lock.unlock();
        try {
          if (!failure) sink.on_result(done.draw, done.record);
          ++completed;
        } catch (...) {
          failure = std::current_exception();
        }
        const bool stop_now = failure || (options.stop_requested && options.stop_requested());
        lock.lock();
        if (stop_now) stop = true;
      }
      if (!stop && options.stop_requested) {
        lock.unlock();
        const bool stop_now = options.stop_requested();
        lock.lock();
        if (stop_now) stop = true;
      }
      if (finished_workers == workers && queue.empty()) break;
    }
  }
  if (failure) std::rethrow_exception(failure);
  return completed;
}

}  // namespace auvsim::campaign

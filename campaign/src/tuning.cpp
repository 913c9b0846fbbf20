// Tuning: the objective over a campaign's runs, the checks of a tuning, and the driver that
// hands NLopt's requests to campaigns and the store (tuning.hpp).
#include "auvsim/campaign/tuning.hpp"

#include <nlopt.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <map>
#include <mutex>
#include <set>

#include "auvsim/core/error.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/guidance/guidance_registry.hpp"
#include "auvsim/sim/scenario_parameters.hpp"
#include "tuning_store.hpp"

namespace auvsim::campaign {

namespace {

struct AlgorithmEntry {
  const char* name;
  nlopt_algorithm algorithm;
  bool global;
  bool constraints;
};
constexpr AlgorithmEntry kAlgorithms[] = {
    {"bobyqa", NLOPT_LN_BOBYQA, false, false},    {"cobyla", NLOPT_LN_COBYLA, false, true},
    {"sbplx", NLOPT_LN_SBPLX, false, false},      {"neldermead", NLOPT_LN_NELDERMEAD, false, false},
    {"crs2", NLOPT_GN_CRS2_LM, true, false},      {"isres", NLOPT_GN_ISRES, true, true},
    {"direct-l", NLOPT_GN_DIRECT_L, true, false}, {"esch", NLOPT_GN_ESCH, true, false},
};

const AlgorithmEntry* find_algorithm(std::string_view name) {
  for (const AlgorithmEntry& a : kAlgorithms) {
    if (name == a.name) return &a;
  }
  return nullptr;
}

std::optional<ParameterError> prefixed(std::optional<ParameterError> error,
                                       const std::string& conditions) {
  if (!error) return error;
  // The conditions' one arm is the tuning's [arm]; everything else is under [training]/[test].
  if (error->key.starts_with("arms[0]")) {
    error->key = "arm" + error->key.substr(7);
  } else {
    error->key = conditions + "." + error->key;
  }
  return error;
}

}  // namespace

// --- statistics -------------------------------------------------------------------------------

std::optional<Statistic> Statistic::parse(std::string_view text) {
  Statistic s;
  if (text == "mean") return s;
  if (text == "median") return s.kind = Kind::median, s;
  if (text == "worst") return s.kind = Kind::worst, s;
  if (text == "best") return s.kind = Kind::best, s;
  if (text == "std") return s.kind = Kind::std, s;
  if (text.size() >= 2 && text[0] == 'p') {
    double q = 0;
    const auto [end, ec] = std::from_chars(text.data() + 1, text.data() + text.size(), q);
    if (ec == std::errc{} && end == text.data() + text.size() && q > 0 && q < 100) {
      s.kind = Kind::percentile;
      s.percentile = q;
      return s;
    }
  }
  return std::nullopt;
}

std::string Statistic::name() const {
  switch (kind) {
    case Kind::mean:
      return "mean";
    case Kind::median:
      return "median";
    case Kind::worst:
      return "worst";
    case Kind::best:
      return "best";
    case Kind::std:
      return "std";
    case Kind::percentile:
      break;
  }
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, percentile).ptr;
  return "p" + std::string(text, end);
}

std::string statistic_names_text() {
  return "mean, median, worst (the largest), best (the smallest), std, or a percentile p<q> "
         "with 0 < q < 100 (p95, p99.5)";
}

double Statistic::of_sorted(const std::vector<double>& sorted) const {
  if (sorted.empty()) return std::nan("");
  const auto n = static_cast<double>(sorted.size());
  const auto quantile = [&](double q) {
    const double position = q * (n - 1);
    const auto below = static_cast<std::size_t>(position);
    const std::size_t above = std::min(below + 1, sorted.size() - 1);
    return sorted[below] +
           (position - static_cast<double>(below)) * (sorted[above] - sorted[below]);
  };
  double sum = 0;
  for (double v : sorted) sum += v;
  const double mean = sum / n;
  switch (kind) {
    case Kind::mean:
      return mean;
    case Kind::median:
      return quantile(0.5);
    case Kind::percentile:
      return quantile(percentile / 100);
    case Kind::worst:
      return sorted.back();
    case Kind::best:
      return sorted.front();
    case Kind::std: {
      if (sorted.size() < 2) return std::nan("");  // undefined for one value
      double squares = 0;
      for (double v : sorted) squares += (v - mean) * (v - mean);
      return std::sqrt(squares / (n - 1));
    }
  }
  return std::nan("");
}

std::vector<std::string> statistic_labels(const Objective& objective) {
  std::vector<std::string> out;
  for (const ObjectiveTerm& t : objective.terms) {
    out.push_back(t.statistic.name() + "(" + t.metric + ")");
  }
  for (const ObjectivePenalty& p : objective.penalties) {
    out.push_back("penalty " + p.statistic.name() + "(" + p.metric + ")");
  }
  for (const ObjectiveConstraint& c : objective.constraints) {
    out.push_back("constraint " + c.statistic.name() + "(" + c.metric + ")");
  }
  return out;
}

Score score_runs(const Objective& objective, const std::vector<RunRecord>& runs) {
  Score score;
  for (const RunRecord& r : runs) score.diverged += r.status != RunStatus::ok ? 1 : 0;
  std::map<std::size_t, std::vector<double>> sorted;  // metric index → finished runs' values
  const auto values = [&](const std::string& metric) -> const std::vector<double>& {
    const std::optional<std::size_t> index = metric_index(metric);
    if (!index) throw std::invalid_argument("score_runs: unknown metric '" + metric + "'");
    const std::size_t m = *index;
    auto [it, added] = sorted.try_emplace(m);
    if (added) {
      for (const RunRecord& r : runs) {
        // A finished run whose metric is undefined (NaN) has no value to count.
        if (r.status != RunStatus::ok) continue;
        const double v = metric_values(r.metrics)[m];
        if (!std::isnan(v)) it->second.push_back(v);
      }
      std::sort(it->second.begin(), it->second.end());
    }
    return it->second;
  };
  double j = 0;
  for (const ObjectiveTerm& t : objective.terms) {
    const double s = t.statistic.of_sorted(values(t.metric));
    score.statistics.push_back(s);
    if (std::isfinite(s)) j += t.weight * s;
  }
  for (const ObjectivePenalty& p : objective.penalties) {
    const double s = p.statistic.of_sorted(values(p.metric));
    score.statistics.push_back(s);
    const double excess = std::max(0.0, s - p.limit);
    if (std::isfinite(s)) j += p.weight * excess * excess;
  }
  for (const ObjectiveConstraint& c : objective.constraints) {
    score.statistics.push_back(c.statistic.of_sorted(values(c.metric)));
  }
  const std::size_t finished = runs.size() - score.diverged;
  if (finished == 0) {
    j = objective.divergence_penalty;
  } else {
    // A term or penalty with no value to count (a path metric no finished run defines, the
    // std of one value) is a failure of the gains as much as a divergence: never a zero.
    const std::size_t scored = objective.terms.size() + objective.penalties.size();
    for (std::size_t k = 0; k < scored; ++k) {
      if (std::isnan(score.statistics[k])) j += objective.divergence_penalty;
    }
    j += objective.divergence_penalty * static_cast<double>(score.diverged) /
         static_cast<double>(runs.size());
  }
  score.objective = j;
  return score;
}

// --- the algorithms ---------------------------------------------------------------------------

const std::vector<std::string>& tuning_algorithm_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const AlgorithmEntry& a : kAlgorithms) out.emplace_back(a.name);
    return out;
  }();
  return names;
}

bool is_global_algorithm(std::string_view name) {
  const AlgorithmEntry* a = find_algorithm(name);
  return a != nullptr && a->global;
}

bool takes_constraints(std::string_view name) {
  const AlgorithmEntry* a = find_algorithm(name);
  return a != nullptr && a->constraints;
}

// --- the checks -------------------------------------------------------------------------------

std::optional<ParameterError> TuningSpec::validate() const {
  if (auto e = prefixed(training.validate(), "training")) return e;
  if (auto e = prefixed(test.validate(), "test")) {
    if (test_inherits_variations && e->key.starts_with("test.vary[")) {
      // Drawn by [test] with its own samples and seed, but written under [training].
      e->key = "training" + e->key.substr(4);
      e->message += " (as [test] draws it: its own samples and seed, the training's variations)";
    }
    return e;
  }
  if (training.arms.size() != 1 || test.arms.size() != 1) {
    return ParameterError{"arm", "a tuning has one arm, the tuned one"};
  }
  const Arm& arm = training.arms[0];
  const std::string law = arm.guidance_law.empty() ? training.base.guidance.law : arm.guidance_law;
  const GuidanceLaw* guidance = find_guidance_law(law);
  const bool follows_path = guidance != nullptr && guidance->follows_path;
  if (variables.empty()) return ParameterError{"variables", "must list at least one variable"};
  std::set<std::string> keys;
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const TuningVariable& v = variables[i];
    const std::string key = "variables[" + std::to_string(i) + "]";
    const ScenarioParameter* p = find_scenario_parameter(v.key);
    if (p == nullptr) {
      std::vector<std::string> names;
      for (const ScenarioParameter& q : scenario_parameters()) names.push_back(q.name);
      return ParameterError{
          key + ".key", "unknown scenario parameter '" + v.key + "'; " + suggestion(v.key, names)};
    }
    if (p->is_choice() || p->whole_number) {
      return ParameterError{key + ".key", "'" + v.key + "' is " +
                                              (p->is_choice() ? "a choice" : "a whole number") +
                                              "; a tuning varies continuous numbers (gains, "
                                              "guidance parameters)"};
    }
    if (!keys.insert(v.key).second) {
      return ParameterError{key + ".key", "'" + v.key + "' is tuned twice"};
    }
    for (const CampaignSpec* c : {&training, &test}) {
      for (const Variation& variation : c->variations) {
        if (variation.parameter == v.key) {
          return ParameterError{key + ".key",
                                "'" + v.key + "' is varied by the " +
                                    (c == &training ? "training" : "test") +
                                    " conditions; a tuned parameter cannot also be drawn"};
        }
      }
    }
    if (const std::optional<GainKey> gain = gain_key_of(v.key)) {
      const ControllerType runs = gain->axis == ControlAxis::heading ? arm.heading : arm.depth;
      if (to_string(runs) != gain->family) {
        const char* axis = gain->axis == ControlAxis::heading ? "heading" : "depth";
        return ParameterError{key + ".key", "'" + v.key + "' is a gain of " + gain->family +
                                                ", but the arm's " + axis + " controller is " +
                                                std::string(to_string(runs))};
      }
    }
    if (v.key.starts_with("guidance.") && !v.key.starts_with("guidance.path.") &&
        !v.key.starts_with("guidance." + law + ".") &&
        !v.key.starts_with("guidance.heading_prefilter") &&
        !v.key.starts_with("guidance.depth_prefilter")) {
      return ParameterError{key + ".key", "'" + v.key +
                                              "' is a parameter of another guidance law than the "
                                              "arm's, '" +
                                              law + "'"};
    }
    if (!(v.min < v.max)) {
      return ParameterError{key + ".max", "must be greater than min (" + number_text(v.min) +
                                              "), got " + number_text(v.max)};
    }
    if (v.scale == VariableScale::log && !(v.min > 0)) {
      return ParameterError{key + ".min", "must be > 0 for scale = \"log\", got " +
                                              number_text(v.min) +
                                              " (use scale = \"linear\" for a range through 0)"};
    }
    for (const auto& [bound, value] :
         {std::pair<const char*, double>{"min", v.min}, {"max", v.max}}) {
      if (!p->range.contains(value)) {
        return ParameterError{key + "." + bound, "must be " + p->range.describe() + " " + p->unit +
                                                     " (what " + v.key + " may be), got " +
                                                     number_text(value)};
      }
    }
    if (!(v.start >= v.min && v.start <= v.max)) {
      return ParameterError{key + ".start", "must be within [" + number_text(v.min) + ", " +
                                                number_text(v.max) + "], got " +
                                                number_text(v.start) +
                                                " (without start: the scenario's value)"};
    }
  }
  if (objective.terms.empty()) {
    return ParameterError{"objective.terms",
                          "must list at least one term, an [[objective.terms]] table with a "
                          "metric and a statistic"};
  }
  const auto check_metric = [&](const std::string& metric,
                                const std::string& key) -> std::optional<ParameterError> {
    const auto& names = metric_names();
    if (std::find(names.begin(), names.end(), metric) == names.end()) {
      return ParameterError{key + ".metric",
                            "unknown metric '" + metric + "'; " + suggestion(metric, names)};
    }
    if (metric.starts_with("path_") && !follows_path) {
      return ParameterError{key + ".metric", "'" + metric +
                                                 "' is a path metric, but the arm's "
                                                 "guidance law '" +
                                                 law + "' follows no path"};
    }
    return std::nullopt;
  };
  for (std::size_t i = 0; i < objective.terms.size(); ++i) {
    const std::string key = "objective.terms[" + std::to_string(i) + "]";
    if (auto e = check_metric(objective.terms[i].metric, key)) return e;
    if (!std::isfinite(objective.terms[i].weight)) {
      return ParameterError{key + ".weight", "must be a finite number"};
    }
  }
  for (std::size_t i = 0; i < objective.penalties.size(); ++i) {
    if (auto e = check_metric(objective.penalties[i].metric,
                              "objective.penalties[" + std::to_string(i) + "]")) {
      return e;
    }
  }
  for (std::size_t i = 0; i < objective.constraints.size(); ++i) {
    if (auto e = check_metric(objective.constraints[i].metric,
                              "objective.constraints[" + std::to_string(i) + "]")) {
      return e;
    }
  }
  if (!(objective.divergence_penalty > 0)) {
    return ParameterError{"objective.divergence_penalty", "must be > 0"};
  }
  const AlgorithmEntry* algorithm = find_algorithm(optimiser.algorithm);
  if (algorithm == nullptr) {
    return ParameterError{"optimiser.algorithm",
                          "unknown algorithm '" + optimiser.algorithm + "'; " +
                              suggestion(optimiser.algorithm, tuning_algorithm_names(), true)};
  }
  if (optimiser.evaluations < 1) {
    return ParameterError{"optimiser.evaluations", "must be ≥ 1, got 0"};
  }
  if (!optimiser.polish.empty()) {
    const AlgorithmEntry* polish = find_algorithm(optimiser.polish);
    if (polish == nullptr || polish->global) {
      return ParameterError{"optimiser.polish",
                            "must be a local algorithm (bobyqa, cobyla, sbplx, neldermead), got '" +
                                optimiser.polish + "'"};
    }
    if (!algorithm->global) {
      return ParameterError{"optimiser.polish", "polishes a global algorithm's best point, but '" +
                                                    optimiser.algorithm + "' is local"};
    }
    if (optimiser.polish_evaluations < 1) {
      return ParameterError{"optimiser.polish_evaluations", "must be ≥ 1, got 0"};
    }
  }
  if (!objective.constraints.empty()) {
    const std::string& taker = optimiser.polish.empty() ? optimiser.algorithm : optimiser.polish;
    if (!takes_constraints(optimiser.algorithm) || !takes_constraints(taker)) {
      return ParameterError{
          "objective.constraints",
          "'" + (takes_constraints(optimiser.algorithm) ? taker : optimiser.algorithm) +
              "' takes no constraints; use cobyla or isres, or write the "
              "limit as an [[objective.penalties]] table"};
    }
  }
  for (const std::string& name : {optimiser.algorithm, optimiser.polish}) {
    // NLopt's BOBYQA refuses a first step over half the distance between the bounds ([0, 1]).
    if (name == "bobyqa" && optimiser.initial_step > 0.5) {
      return ParameterError{"optimiser.initial_step",
                            "must be at most 0.5 with bobyqa (NLopt's BOBYQA needs the bounds "
                            "twice its first step apart), got " +
                                number_text(optimiser.initial_step)};
    }
  }
  {
    const std::vector<std::string> labels = statistic_labels(objective);
    std::set<std::string> seen;
    for (const std::string& label : labels) {
      if (!seen.insert(label).second) {
        return ParameterError{"objective", "'" + label +
                                               "' is in the objective twice (give it "
                                               "once, with the sum of the weights)"};
      }
    }
  }
  if (const std::optional<SampleOverlap> overlap = first_overlap(training, test)) {
    std::string drawn;
    const SampleDraw draw = draw_sample(test, overlap->test_sample);
    for (std::size_t k = 0; k < draw.values.size(); ++k) {
      drawn += (k ? ", " : "") + test.variations[k].parameter + " = " + number_text(draw.values[k]);
    }
    return ParameterError{
        "test", "test sample " + std::to_string(overlap->test_sample) +
                    " draws the conditions of training sample " +
                    std::to_string(overlap->training_sample) + " (" +
                    (drawn.empty() ? std::string("nothing is varied") : drawn) +
                    "): held-out conditions must differ from every training sample (give the "
                    "test's sequences or lists other values, or vary something continuous)"};
  }
  return std::nullopt;
}

std::optional<SampleOverlap> first_overlap(const CampaignSpec& training, const CampaignSpec& test) {
  // Draws compared by (parameter, value bits); parameters not varied by one side are the base's
  // in both, so only what both sides vary tells samples apart. A parameter one side varies and
  // the other does not makes them differ unless the drawn value is the base's.
  std::map<std::string, std::size_t> train_index, test_index;
  for (std::size_t k = 0; k < training.variations.size(); ++k) {
    train_index[training.variations[k].parameter] = k;
  }
  for (std::size_t k = 0; k < test.variations.size(); ++k) {
    test_index[test.variations[k].parameter] = k;
  }
  std::set<std::string> parameters;
  for (const auto& [name, k] : train_index) parameters.insert(name);
  for (const auto& [name, k] : test_index) parameters.insert(name);
  const auto conditions = [&](const CampaignSpec& c, const std::map<std::string, std::size_t>& at,
                              const SampleDraw& draw) {
    std::vector<double> out;
    for (const std::string& name : parameters) {
      const auto it = at.find(name);
      if (it != at.end()) {
        out.push_back(draw.values[it->second]);
      } else {
        const CampaignParameter* p = find_campaign_parameter(name);
        out.push_back(p != nullptr && p->value ? p->value(c.base) : std::nan(""));
      }
    }
    return out;
  };
  std::map<std::vector<std::uint64_t>, std::uint64_t> seen;
  const auto bits = [](const std::vector<double>& v) {
    std::vector<std::uint64_t> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double x = v[i] == 0 ? 0.0 : v[i];  // −0 and +0 are the same condition
      std::memcpy(&out[i], &x, sizeof x);
    }
    return out;
  };
  for (std::uint64_t i = 0; i < training.samples; ++i) {
    seen.emplace(bits(conditions(training, train_index, draw_sample(training, i))), i);
  }
  for (std::uint64_t i = 0; i < test.samples; ++i) {
    const auto it = seen.find(bits(conditions(test, test_index, draw_sample(test, i))));
    if (it != seen.end()) return SampleOverlap{it->second, i};
  }
  return std::nullopt;
}

// --- one evaluation ---------------------------------------------------------------------------

CampaignSpec conditions_at(const TuningSpec& spec, const CampaignSpec& conditions,
                           const std::vector<double>& x) {
  if (x.size() != spec.variables.size()) {
    throw std::invalid_argument("conditions_at: " + std::to_string(x.size()) + " values for " +
                                std::to_string(spec.variables.size()) + " variables");
  }
  CampaignSpec c = conditions;
  Arm& arm = c.arms.at(0);
  // The variables go onto the scenario as the arm runs it, so that the arm's own gain overrides
  // stay where no variable changes them; then the arm takes that scenario's gains back.
  c.base.heading.gains = arm.heading_gains;
  c.base.depth.gains = arm.depth_gains;
  if (arm.guidance_parameters) c.base.guidance.law_parameters = *arm.guidance_parameters;
  for (std::size_t k = 0; k < x.size(); ++k)
    set_scenario_parameter(c.base, spec.variables[k].key, x[k]);
  arm.heading_gains = c.base.heading.gains;
  arm.depth_gains = c.base.depth.gains;
  if (arm.guidance_parameters) arm.guidance_parameters = c.base.guidance.law_parameters;
  return c;
}

std::vector<RunRecord> run_conditions(const TuningSpec& spec, const CampaignSpec& conditions,
                                      const std::vector<double>& x, unsigned threads) {
  const CampaignSpec at = conditions_at(spec, conditions, x);
  RunsBySample sink(at.samples);
  CampaignRunOptions options;
  options.threads = threads;
  run_campaign(at, all_runs(at), options, sink);
  return sink.take();
}

// --- the driver -------------------------------------------------------------------------------

bool on_training(EvaluationPhase phase) {
  return phase != EvaluationPhase::test_start && phase != EvaluationPhase::test_best;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool BestEvaluation::feasible(const TuningEvaluation& e) const {
  const std::size_t first =
      e.statistics.size() - std::min(e.statistics.size(), constraint_max_.size());
  for (std::size_t c = 0; c < constraint_max_.size(); ++c) {
    if (first + c >= e.statistics.size() || !(e.statistics[first + c] <= constraint_max_[c])) {
      return false;
    }
  }
  return true;
}

bool BestEvaluation::offer(const TuningEvaluation& e) {
  if (!on_training(e.phase)) return false;
  const bool ok = feasible(e);
  const bool better =
      !index_ || (ok && !best_feasible_) || (ok == best_feasible_ && e.objective < objective_);
  if (!better) return false;
  index_ = e.index;
  objective_ = e.objective;
  best_feasible_ = ok;
  return true;
}

namespace {

/// The map between a variable's value and the optimiser's coordinate z ∈ [0, 1].
double to_unit(const TuningVariable& v, double x) {
  if (v.scale == VariableScale::log) {
    return (std::log(x) - std::log(v.min)) / (std::log(v.max) - std::log(v.min));
  }
  return (x - v.min) / (v.max - v.min);
}
double from_unit(const TuningVariable& v, double z) {
  const double x = v.scale == VariableScale::log
                       ? std::exp(std::log(v.min) + z * (std::log(v.max) - std::log(v.min)))
                       : v.min + z * (v.max - v.min);
  return std::clamp(x, v.min, v.max);
}

std::vector<double> constraint_max(const Objective& objective) {
  std::vector<double> out;
  for (const ObjectiveConstraint& c : objective.constraints) out.push_back(c.max);
  return out;
}

class Driver {
 public:
  Driver(const TuningSpec& spec, detail::TuningStore& store, const TuneOptions& options)
      : spec_(spec), store_(store), options_(options), stored_(store.evaluations()) {
    for (const TuningVariable& v : spec.variables) {
      start_z_.push_back(std::clamp(to_unit(v, v.start), 0.0, 1.0));
    }
    // The search, the polish, the start on training (where never asked for) and the two tests.
    budget_ = spec.optimiser.evaluations + spec.optimiser.polish_evaluations + 3;
  }

  /// x at the optimiser's z: the start exactly where z is the start's own coordinate.
  std::vector<double> x_of(const std::vector<double>& z) const {
    std::vector<double> x(z.size());
    for (std::size_t k = 0; k < z.size(); ++k) {
      const TuningVariable& v = spec_.variables[k];
      std::uint64_t a = 0, b = 0;
      std::memcpy(&a, &z[k], sizeof a);
      std::memcpy(&b, &start_z_[k], sizeof b);
      x[k] = a == b ? v.start : from_unit(v, z[k]);
    }
    return x;
  }

  const TuningEvaluation& evaluate(EvaluationPhase phase, const std::vector<double>& z) {
    const std::vector<double> x = x_of(z);
    const std::uint64_t index = done_.size();
    if (index < stored_.size()) {
      const TuningEvaluation& s = stored_[index];
      if (s.phase != phase || !same_bits(s.z, z)) {
        throw StoreError(store_.path() + ": its evaluation " + std::to_string(index) + " (" +
                         to_string(s.phase) +
                         ") is not the one this tuning asks for now: the store was made by a "
                         "program whose optimiser or arithmetic differs. Rerun with --new to "
                         "start it anew, or name another store");
      }
      done_.push_back(s);
      ++replayed_;
      note(done_.back(), true);
      return done_.back();
    }
    TuningEvaluation e;
    e.index = index;
    e.phase = phase;
    e.x = x;
    e.z = z;
    for (const TuningEvaluation& d : done_) {
      if (on_training(d.phase) == on_training(phase) && same_bits(d.x, x)) {
        e.same_as = d.same_as.value_or(d.index);
        e.objective = d.objective;
        e.statistics = d.statistics;
        e.diverged = d.diverged;
        break;
      }
    }
    if (!e.same_as) {
      const auto began = std::chrono::steady_clock::now();
      const CampaignSpec& conditions = on_training(phase) ? spec_.training : spec_.test;
      e.runs = options_.run_samples ? options_.run_samples(spec_, conditions, x, options_.threads)
                                    : run_conditions(spec_, conditions, x, options_.threads);
      if (e.runs.size() != conditions.samples) {
        throw std::logic_error("tune: " + std::to_string(e.runs.size()) + " runs for " +
                               std::to_string(conditions.samples) + " samples");
      }
      const Score score = score_runs(spec_.objective, e.runs);
      e.objective = score.objective;
      if (options_.objective) {
        e.objective = options_.objective(e.runs);
        if (!std::isfinite(e.objective)) {
          throw std::invalid_argument("tune: the caller's objective returned " +
                                      number_text(e.objective) + " at evaluation " +
                                      std::to_string(e.index) + "; it must be finite");
        }
      }
      e.statistics = score.statistics;
      e.diverged = score.diverged;
      e.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    }
    store_.append(e);
    e.runs.clear();  // in the store; the driver keeps the scores
    done_.push_back(std::move(e));
    note(done_.back(), false);
    if (options_.stop_requested && options_.stop_requested()) stop_ = true;
    return done_.back();
  }

  /// Runs one algorithm from z; returns NLopt's reason to stop.
  std::string optimise(const std::string& name, EvaluationPhase phase, std::uint64_t budget,
                       std::vector<double> z) {
    const AlgorithmEntry* entry = find_algorithm(name);
    const unsigned n = static_cast<unsigned>(spec_.variables.size());
    nlopt_opt opt = nlopt_create(entry->algorithm, n);
    if (opt == nullptr) throw std::runtime_error("NLopt could not create " + name);
    struct Destroy {
      nlopt_opt o;
      ~Destroy() { nlopt_destroy(o); }
    } destroy{opt};
    opt_ = opt;
    phase_ = phase;
    budget_left_ = budget;
    nlopt_set_lower_bounds1(opt, 0.0);
    nlopt_set_upper_bounds1(opt, 1.0);
    nlopt_set_min_objective(opt, &Driver::objective_callback, this);
    // One more than the budget: the driver itself stops NLopt at the budget, so that an
    // algorithm that overshoots maxeval (DIRECT-L finishes its sweep) stays within it.
    nlopt_set_maxeval(opt, static_cast<int>(std::min<std::uint64_t>(budget + 1, 1u << 30)));
    if (spec_.optimiser.xtol > 0) nlopt_set_xtol_abs1(opt, spec_.optimiser.xtol);
    if (spec_.optimiser.ftol_rel > 0) nlopt_set_ftol_rel(opt, spec_.optimiser.ftol_rel);
    if (spec_.optimiser.ftol_abs > 0) nlopt_set_ftol_abs(opt, spec_.optimiser.ftol_abs);
    if (!entry->global) nlopt_set_initial_step1(opt, spec_.optimiser.initial_step);
    if (spec_.optimiser.population > 0) {
      nlopt_set_population(opt, static_cast<unsigned>(spec_.optimiser.population));
    }
    constraint_data_.clear();
    constraint_data_.reserve(spec_.objective.constraints.size());
    for (std::size_t c = 0; c < spec_.objective.constraints.size(); ++c) {
      constraint_data_.push_back(
          {this, spec_.objective.terms.size() + spec_.objective.penalties.size() + c,
           spec_.objective.constraints[c].max});
    }
    for (ConstraintData& c : constraint_data_) {
      nlopt_add_inequality_constraint(opt, &Driver::constraint_callback, &c, 0.0);
    }
    nlopt_srand(spec_.optimiser.seed);
    double f = 0;
    const nlopt_result result = nlopt_optimize(opt, z.data(), &f);
    opt_ = nullptr;
    if (error_) std::rethrow_exception(error_);
    if (result < 0 && result != NLOPT_FORCED_STOP) {
      const char* why = nlopt_get_errmsg(opt);
      throw std::runtime_error("NLopt's " + name + " failed: " + nlopt_result_to_string(result) +
                               (why != nullptr ? std::string(" (") + why + ")" : std::string()));
    }
    if (result == NLOPT_FORCED_STOP && !stop_) return "MAXEVAL_REACHED";
    return nlopt_result_to_string(result);
  }

  /// The index of the best evaluation on training so far (the first of equal ones).
  std::uint64_t best() const {
    BestEvaluation best(constraint_max(spec_.objective));
    for (const TuningEvaluation& e : done_) best.offer(e);
    return best.index().value_or(0);
  }
  std::optional<std::uint64_t> find(bool training, const std::vector<double>& x) const {
    for (const TuningEvaluation& e : done_) {
      if (on_training(e.phase) == training && same_bits(e.x, x)) return e.index;
    }
    return std::nullopt;
  }

  const std::vector<double>& start_z() const { return start_z_; }
  std::vector<TuningEvaluation>& done() { return done_; }
  std::uint64_t replayed() const { return replayed_; }
  std::size_t stored() const { return stored_.size(); }
  bool stopped() const { return stop_; }

 private:
  struct ConstraintData {
    Driver* driver;
    std::size_t statistic;
    double max;
  };

  void note(const TuningEvaluation& e, bool replayed) {
    if (!options_.progress) return;
    TuningProgress p;
    p.evaluation = e.index;
    p.budget = budget_;
    p.phase = e.phase;
    p.objective = e.objective;
    p.best_objective = done_[best()].objective;
    p.replayed = replayed;
    p.wall_s = replayed ? 0 : e.wall_s;
    options_.progress(p);
  }

  static double objective_callback(unsigned n, const double* z, double* /*gradient*/, void* data) {
    auto* self = static_cast<Driver*>(data);
    try {
      if (self->stop_ || self->budget_left_ == 0) {
        nlopt_force_stop(self->opt_);
        return self->done_.empty() ? 0 : self->done_.back().objective;
      }
      --self->budget_left_;
      const TuningEvaluation& e = self->evaluate(self->phase_, std::vector<double>(z, z + n));
      if (self->stop_ || self->budget_left_ == 0) nlopt_force_stop(self->opt_);
      return e.objective;
    } catch (...) {
      self->error_ = std::current_exception();
      nlopt_force_stop(self->opt_);
      return 0;
    }
  }

  /// S_c − max ≤ 0 at z: from the evaluation of z just made (NLopt asks for the objective and
  /// then the constraints at each point), else from a new one.
  static double constraint_callback(unsigned n, const double* z, double* /*gradient*/, void* data) {
    auto* c = static_cast<ConstraintData*>(data);
    Driver* self = c->driver;
    try {
      const std::vector<double> point(z, z + n);
      const TuningEvaluation* e = nullptr;
      if (!self->done_.empty() && same_bits(self->done_.back().z, point)) {
        e = &self->done_.back();
      } else if (!self->stop_ && self->budget_left_ > 0) {
        --self->budget_left_;
        e = &self->evaluate(self->phase_, point);
      } else {
        nlopt_force_stop(self->opt_);
        return 0;
      }
      const double s = e->statistics.at(c->statistic);
      // No finished run: as far outside the constraint as the objective's penalty.
      return std::isfinite(s) ? s - c->max : self->spec_.objective.divergence_penalty;
    } catch (...) {
      self->error_ = std::current_exception();
      nlopt_force_stop(self->opt_);
      return 0;
    }
  }

  const TuningSpec& spec_;
  detail::TuningStore& store_;
  const TuneOptions& options_;
  std::vector<TuningEvaluation> stored_;
  std::vector<TuningEvaluation> done_;
  std::vector<double> start_z_;
  std::vector<ConstraintData> constraint_data_;
  std::uint64_t budget_ = 0;
  std::uint64_t budget_left_ = 0;
  std::uint64_t replayed_ = 0;
  EvaluationPhase phase_ = EvaluationPhase::search;
  nlopt_opt opt_ = nullptr;
  std::exception_ptr error_;
  bool stop_ = false;
};

/// NLopt's random numbers (crs2, isres, esch) are one state for the process.
std::mutex& nlopt_random_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

const char* to_string(EvaluationPhase phase) {
  switch (phase) {
    case EvaluationPhase::search:
      return "search";
    case EvaluationPhase::polish:
      return "polish";
    case EvaluationPhase::test_start:
      return "test-start";
    case EvaluationPhase::test_best:
      return "test-best";
    case EvaluationPhase::train_start:
      return "train-start";
  }
  return "?";
}

std::optional<EvaluationPhase> parse_evaluation_phase(std::string_view text) {
  for (EvaluationPhase p :
       {EvaluationPhase::search, EvaluationPhase::polish, EvaluationPhase::test_start,
        EvaluationPhase::test_best, EvaluationPhase::train_start}) {
    if (text == to_string(p)) return p;
  }
  return std::nullopt;
}

TuningResult tune(const TuningSpec& spec, const std::string& store_path,
                  const TuneOptions& options) {
  if (auto error = spec.validate()) throw InvalidParameterError(*error);
  detail::TuningStore store(store_path, spec, options.start_new, options.version);
  const std::lock_guard lock(nlopt_random_mutex());
  Driver driver(spec, store, options);
  TuningResult result;
  std::vector<double> z = driver.start_z();
  result.stop_reason = driver.optimise(spec.optimiser.algorithm, EvaluationPhase::search,
                                       spec.optimiser.evaluations, z);
  if (!driver.stopped() && !spec.optimiser.polish.empty()) {
    std::vector<double> from = driver.done()[driver.best()].z;
    result.polish_stop_reason = driver.optimise(spec.optimiser.polish, EvaluationPhase::polish,
                                                spec.optimiser.polish_evaluations, from);
  }
  if (!driver.stopped()) {
    std::vector<double> start_x = driver.x_of(driver.start_z());
    if (!driver.find(true, start_x))
      driver.evaluate(EvaluationPhase::train_start, driver.start_z());
  }
  result.best = driver.best();
  if (!driver.stopped()) {
    result.start_test = driver.evaluate(EvaluationPhase::test_start, driver.start_z()).index;
  }
  if (!driver.stopped()) {
    const std::vector<double> best_z = driver.done()[result.best].z;
    result.best_test = driver.evaluate(EvaluationPhase::test_best, best_z).index;
    if (driver.done().size() < driver.stored()) {
      throw StoreError(store_path + ": holds " + std::to_string(driver.stored()) +
                       " evaluations, but this tuning ended after " +
                       std::to_string(driver.done().size()) +
                       ": the store was made by a program whose optimiser or arithmetic "
                       "differs. Rerun with --new to start it anew, or name another store");
    }
    store.finish(result.stop_reason, result.polish_stop_reason);
    result.finished = true;
  }
  result.start_train = driver.find(true, driver.x_of(driver.start_z())).value_or(result.best);
  result.replayed = driver.replayed();
  result.evaluations = std::move(driver.done());
  return result;
}

// --- output -----------------------------------------------------------------------------------

std::string best_gains_toml(const TuningSpec& spec, const std::vector<double>& x) {
  std::string out = "# Tuned by '" + spec.name + "'" +
                    (spec.file.empty() ? std::string() : " (" + spec.file + ")") +
                    ": the best gains on its training conditions.\n";
  std::map<std::string, std::vector<std::pair<std::string, double>>> tables;
  std::vector<std::string> order;
  for (std::size_t k = 0; k < spec.variables.size(); ++k) {
    const std::string& key = spec.variables[k].key;
    const std::size_t dot = key.rfind('.');
    const std::string table = dot == std::string::npos ? "" : key.substr(0, dot);
    if (!tables.contains(table)) order.push_back(table);
    tables[table].emplace_back(key.substr(dot == std::string::npos ? 0 : dot + 1), x.at(k));
  }
  for (const std::string& table : order) {
    if (!table.empty()) out += "[" + table + "]\n";
    for (const auto& [name, value] : tables[table]) {
      char text[32];
      const auto end = std::to_chars(text, text + sizeof text, value).ptr;
      out += name + " = " + std::string(text, end);
      // TOML needs a float to look like one.
      if (std::string_view(text, static_cast<std::size_t>(end - text)).find_first_of(".en") ==
          std::string_view::npos) {
        out += ".0";
      }
      out += "\n";
    }
  }
  return out;
}

}  // namespace auvsim::campaign

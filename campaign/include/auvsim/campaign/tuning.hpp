// Tuning: a controller's (or a guidance law's) gains chosen by an optimiser (NLopt) against a
// robust objective over the samples of a campaign, then judged on samples it was not tuned on.
//
// A tuning is one arm (the controller families of both axes, a guidance law) of a base
// scenario; variables (scenario registry keys, scenario_parameters.hpp) with bounds, a linear or
// log scale and a start; training conditions and test conditions, each a campaign's variations
// with its own samples and seed; an objective over the training runs' metrics; and an
// algorithm with its budget. The objective of gains x is
//
//   J(x) = Σ_terms w_t · S_t(m_t) + Σ_penalties w_p · max(0, S_p(m_p) − limit_p)²
//          + divergence_penalty · (runs that diverged or failed) / samples
//
// S a statistic (mean, median, p<q>, worst, best, std) of metric m over the training runs that
// finished (a diverged run has no metrics to count, nor a finished run whose metric is NaN);
// with no finished run the statistics are NaN and J = divergence_penalty; a term or penalty
// whose statistic has no value (no finished run defines the metric; std of one value) adds
// divergence_penalty in place of its term. Every evaluation runs the same training samples
// (common random numbers), so J is a deterministic function of x, the same on any number of
// threads.
// Constraints S_c(m_c) ≤ max_c are handed to algorithms that take them (COBYLA, ISRES).
//
// Data flow: TuningSpec ─▶ the optimiser asks for x ─▶ (replayed from the store, or) one
// campaign over the training samples with the arm's gains at x (run_campaign: threads,
// lockstep blocks) ─▶ TuningEvaluation (statistics, J, every run's metrics) ─▶ the store,
// committed ─▶ J back to the optimiser. After the optimiser: the start and the best x over the
// test samples. A store killed at any moment resumes: the optimiser is started again with the
// same seed and handed the stored evaluations in order, so it asks for the same points and
// ends where an uninterrupted tuning ends, bit for bit.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "auvsim/campaign/campaign.hpp"
#include "auvsim/campaign/report.hpp"
#include "auvsim/campaign/store.hpp"

namespace auvsim::campaign {

enum class VariableScale { linear, log };

/// One tuned parameter, in the units the scenario registry writes it.
struct TuningVariable {
  std::string key;  ///< a scenario registry key: "heading.gains.bismc.k1"
  double min = 0;
  double max = 0;
  VariableScale scale = VariableScale::linear;
  double start = 0;  ///< the scenario's value unless the file gives one
};

/// A statistic over the finished runs of an evaluation.
struct Statistic {
  enum class Kind { mean, median, percentile, worst, best, std };
  Kind kind = Kind::mean;
  double percentile = 0;  ///< kind percentile: in (0, 100)
  /// "mean", "median", "p95", "worst", "best", "std"; nullopt for another text.
  static std::optional<Statistic> parse(std::string_view text);
  std::string name() const;
  /// Of values sorted ascending (NaN for none); percentiles interpolate linearly between ranks.
  double of_sorted(const std::vector<double>& sorted) const;
};
/// The statistics' names as files write them, for messages.
std::string statistic_names_text();

struct ObjectiveTerm {
  std::string metric;  ///< a name of metric_names()
  Statistic statistic;
  double weight = 1;
};
struct ObjectivePenalty {
  std::string metric;
  Statistic statistic;
  double limit = 0;   ///< in the metric's unit
  double weight = 1;  ///< per (unit of the metric)²
};
struct ObjectiveConstraint {
  std::string metric;
  Statistic statistic;
  double max = 0;
};

struct Objective {
  std::vector<ObjectiveTerm> terms;
  std::vector<ObjectivePenalty> penalties;
  std::vector<ObjectiveConstraint> constraints;
  /// Added to J times the share of training runs that diverged or failed.
  double divergence_penalty = 1e6;
};

/// The algorithms of NLopt a tuning may name: local derivative-free (bobyqa, cobyla, sbplx,
/// neldermead) and global (crs2, isres, direct-l, esch).
const std::vector<std::string>& tuning_algorithm_names();
bool is_global_algorithm(std::string_view name);
/// Whether the algorithm takes inequality constraints (cobyla, isres).
bool takes_constraints(std::string_view name);

struct Optimiser {
  std::string algorithm = "bobyqa";
  std::uint64_t evaluations = 100;  ///< the algorithm's budget (a tuning file must give it)
  /// A local algorithm run after a global one from its best point, with its own budget.
  std::string polish;
  std::uint64_t polish_evaluations = 0;
  /// Stopping tolerances of NLopt: xtol a step in the optimiser's coordinates (each variable
  /// mapped onto [0, 1] through its scale), ftol_rel and ftol_abs a change of J; 0 leaves one
  /// unused.
  double xtol = 1e-4;
  double ftol_rel = 0;
  double ftol_abs = 0;
  /// The local algorithms' first step, as a share of each variable's [0, 1] range.
  double initial_step = 0.1;
  /// Points per generation of crs2/isres/esch; 0: NLopt's default.
  std::uint64_t population = 0;
  std::uint64_t seed = 1;  ///< of the stochastic algorithms (nlopt_srand)
};

struct TuningSpec {
  std::string name;
  std::string description;
  std::string file;  ///< "" when built in code
  /// What the store compares: the tuning file's text and the base scenario's and vehicle's,
  /// under labels (see tuning_fingerprint_parts).
  std::vector<std::pair<std::string, std::string>> fingerprint_parts;
  /// Training and test conditions: campaigns of the base scenario with one arm (the tuned one,
  /// its gains the base's unless the arm overrides them) and their own variations, samples and
  /// seed. Their metrics: every metric of metric_names().
  CampaignSpec training;
  CampaignSpec test;
  /// The test conditions draw the training's variations (the file's [test] has no
  /// [[test.vary]]): an error in them is the training's key.
  bool test_inherits_variations = false;
  std::vector<TuningVariable> variables;
  Objective objective;
  Optimiser optimiser;

  /// Everything a tuning file is checked for (keys as a tuning file writes them): variables
  /// (known keys, numbers not choices or counts, not varied by the conditions, of the family
  /// the arm runs, bounds within the registry's range, min < max, min > 0 for a log scale,
  /// start within bounds), objective (at least one term, known metrics that the arm's runs
  /// fill, finite weights), the algorithm (known, constraints only where taken, a local
  /// polish after a global algorithm), budgets ≥ 1, and conditions (valid campaigns, no test
  /// sample drawing the same conditions as a training sample).
  std::optional<ParameterError> validate() const;
};

/// Loads a tuning file (docs/tuning-format.md); throws InputError with file, line and key.
TuningSpec load_tuning(const std::string& path);
TuningSpec load_tuning_from_text(std::string_view text, const std::string& path);

/// The training (or test) campaign with the tuned arm's gains at x (one value per variable).
CampaignSpec conditions_at(const TuningSpec& spec, const CampaignSpec& conditions,
                           const std::vector<double>& x);

/// The test sample (index) that draws exactly the conditions of a training sample, if any.
struct SampleOverlap {
  std::uint64_t training_sample = 0;
  std::uint64_t test_sample = 0;
};
std::optional<SampleOverlap> first_overlap(const CampaignSpec& training, const CampaignSpec& test);

/// Which conditions an evaluation ran on, and why.
enum class EvaluationPhase {
  search,       ///< asked for by the algorithm
  polish,       ///< asked for by the polishing local algorithm
  test_start,   ///< the start point on the test samples
  test_best,    ///< the best point on the test samples
  train_start,  ///< the start point on the training samples, where the algorithm never asked
};
const char* to_string(EvaluationPhase phase);
std::optional<EvaluationPhase> parse_evaluation_phase(std::string_view text);

/// The names of an evaluation's statistics, in order: every term, penalty and constraint as
/// "STATISTIC(METRIC)".
std::vector<std::string> statistic_labels(const Objective& objective);

struct TuningEvaluation {
  std::uint64_t index = 0;  ///< 0, 1, … in the order asked for
  EvaluationPhase phase = EvaluationPhase::search;
  std::vector<double> x;           ///< one per variable, in its unit
  std::vector<double> z;           ///< the optimiser's coordinates of x, each in [0, 1]
  double objective = 0;            ///< J
  std::vector<double> statistics;  ///< as statistic_labels
  std::uint64_t diverged = 0;      ///< runs that diverged or failed
  double wall_s = 0;
  /// Another evaluation of the same x on the same samples whose runs this one shares (an
  /// algorithm asking twice for a point); none: its own runs.
  std::optional<std::uint64_t> same_as;
  std::vector<RunRecord> runs;  ///< one per sample, in sample order (empty for same_as)
};

/// Whether the evaluation on the training samples (search, polish, train-start).
bool on_training(EvaluationPhase phase);

/// Whether two vectors hold the same doubles bit for bit (how a replayed or repeated point is
/// recognised: −0 and +0 differ, a NaN equals itself).
bool same_bits(const std::vector<double>& a, const std::vector<double>& b);

/// The best training evaluation so far, by the tuning's rule: the lowest J among the
/// evaluations that satisfy every constraint (their last statistics, one per constraint, each ≤
/// its max; NaN does not), or, while none does, the lowest J of all; the first of equal ones.
class BestEvaluation {
 public:
  explicit BestEvaluation(std::vector<double> constraint_max = {})
      : constraint_max_(std::move(constraint_max)) {}
  /// Offers an evaluation (test phases are ignored); true when it becomes the best.
  bool offer(const TuningEvaluation& e);
  std::optional<std::uint64_t> index() const { return index_; }
  double objective() const { return objective_; }

 private:
  bool feasible(const TuningEvaluation& e) const;
  std::vector<double> constraint_max_;
  std::optional<std::uint64_t> index_;
  double objective_ = 0;
  bool best_feasible_ = false;
};

/// Scores runs (one per sample, in sample order) by the objective: J and the statistics.
struct Score {
  double objective = 0;
  std::vector<double> statistics;
  std::uint64_t diverged = 0;
};
Score score_runs(const Objective& objective, const std::vector<RunRecord>& runs);

/// Keeps a one-arm campaign's records by sample: an evaluation's runs in sample order, whatever
/// order the threads or ranks finish them in.
class RunsBySample final : public CampaignSink {
 public:
  explicit RunsBySample(std::uint64_t samples) : runs_(samples) {}
  void on_result(const SampleDraw& draw, const RunRecord& record) override {
    runs_.at(draw.index) = record;
  }
  std::vector<RunRecord> take() { return std::move(runs_); }

 private:
  std::vector<RunRecord> runs_;
};

/// The runs of one evaluation: the campaign of conditions_at(spec, conditions, x) over every
/// sample, on `threads` threads, in sample order.
std::vector<RunRecord> run_conditions(const TuningSpec& spec, const CampaignSpec& conditions,
                                      const std::vector<double>& x, unsigned threads);

struct TuningProgress {
  std::uint64_t evaluation = 0;  ///< the evaluation just finished (0-based)
  std::uint64_t budget = 0;  ///< the most evaluations: search, polish, start on training, 2 tests
  EvaluationPhase phase = EvaluationPhase::search;
  double objective = 0;
  double best_objective = 0;
  bool replayed = false;  ///< read back from the store, not run
  double wall_s = 0;      ///< of this evaluation (0 when replayed)
};

struct TuneOptions {
  unsigned threads = 1;
  bool start_new = false;  ///< empty an existing store of another tuning first
  std::string version;     ///< the program's, kept in the store
  std::function<void(const TuningProgress&)> progress;
  /// Polled after each evaluation is committed; true ends the tuning there (resumable).
  std::function<bool()> stop_requested;
  /// J from the caller over an evaluation's runs (one per sample, in sample order) in place
  /// of the objective's formula (whose statistics are still computed and stored): an
  /// objective written elsewhere, Python's. It must be finite. The store cannot tell it from
  /// the file's: give the spec a fingerprint part that names it.
  std::function<double(const std::vector<RunRecord>&)> objective;
  /// Runs the samples of an evaluation in place of run_conditions (same arguments, one record
  /// per sample in sample order): a caller's own model, for tests against an analytic optimum.
  /// The store cannot tell such runs from the simulator's: keep their stores apart.
  std::function<std::vector<RunRecord>(const TuningSpec&, const CampaignSpec&,
                                       const std::vector<double>&, unsigned)>
      run_samples;
};

struct TuningResult {
  bool finished = false;    ///< false: stopped on request before the test evaluations
  std::string stop_reason;  ///< NLopt's, e.g. "XTOL_REACHED", "MAXEVAL_REACHED"
  std::string polish_stop_reason;
  std::vector<TuningEvaluation> evaluations;  ///< every one, in order
  std::uint64_t replayed = 0;                 ///< of them read back from the store
  std::uint64_t best = 0;                     ///< index of the best training evaluation
  std::uint64_t start_train = 0;              ///< index of the start point on training
  std::optional<std::uint64_t> start_test, best_test;
};

/// Runs (or resumes) a tuning into the SQLite store at `store_path` (created if absent; one
/// of another tuning is refused, naming what changed, unless options.start_new). Throws
/// StoreError for the store, std::runtime_error for NLopt's own failures.
TuningResult tune(const TuningSpec& spec, const std::string& store_path,
                  const TuneOptions& options);

/// The best gains as a TOML fragment a scenario file takes unchanged ([heading.gains.bismc]
/// tables of key = value, shortest round-trip decimals), with a comment naming the tuning.
std::string best_gains_toml(const TuningSpec& spec, const std::vector<double>& x);

/// A tuning store read back whole (for reports; read-only).
struct TuningStoreContents {
  std::string name;
  std::string file;
  std::string version;
  std::string algorithm;  ///< "crs2+bobyqa" for a global algorithm with a polish
  std::string stop_reason, polish_stop_reason;
  std::uint64_t budget = 0;             ///< evaluations the algorithm and its polish may ask for
  std::vector<std::string> variables;   ///< keys
  std::vector<TuningVariable> bounds;   ///< each variable's bounds, scale and start
  std::vector<std::string> statistics;  ///< statistic_labels
  std::vector<double> constraint_max;   ///< each constraint's max (its statistic among the last)
  std::vector<std::string> metrics;     ///< of the runs
  std::uint64_t training_samples = 0, test_samples = 0;
  std::string finished_utc;                   ///< "" while not finished
  std::vector<TuningEvaluation> evaluations;  ///< runs' metrics from metrics_from_values
};
TuningStoreContents read_tuning_store(const std::string& path);

/// The runs of an evaluation as the store keeps them: its own, or those of the evaluation it
/// is the same point as (same_as).
const std::vector<RunRecord>& runs_of(const TuningStoreContents& store, const TuningEvaluation& e);

/// What a finished store says: the indices of the start point on training and test, of the
/// best training point (the first of equal ones) and of it on test (none while unfinished).
struct TuningOutcome {
  std::optional<std::uint64_t> start_train, best_train, start_test, best_test;
};
TuningOutcome outcome_of(const TuningStoreContents& store);

/// The tuned and the start gains on the test samples as a campaign's contents with two arms,
/// "tuned" and "start" (campaign::analyse gives their paired comparison, tuned − start); none
/// before the tuning has finished.
std::optional<StoreContents> test_comparison(const TuningStoreContents& store);

/// Every evaluation: evaluation, phase, objective, best_so_far (of training), diverged,
/// wall_s, same_as (the evaluation whose runs it shares, or empty), the variables, the statistics
/// (what tools/auvsim_tune_plot.py draws).
std::string tuning_evaluations_csv(const TuningStoreContents& store);

/// The report: the tuning, its variables (bounds, start, best), J and every statistic for the
/// start and best points on training and test (the generalisation gap), the paired comparison
/// on the test samples, and the convergence in a few rows.
std::string tuning_report_markdown(const TuningStoreContents& store, const std::string& store_path,
                                   const std::string& command);

}  // namespace auvsim::campaign

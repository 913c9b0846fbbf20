// Robustness campaigns: many paired runs of one base scenario, each sample drawing its own
// currents, model errors and initial state, every arm (controller family and gains) run on the
// same draw. The spec is plain data (built in code or loaded by load_campaign); a sample's draw
// comes from counter-based random numbers keyed by (campaign seed, sample, variation), so it
// does not depend on threads, processes, order or resuming (counter_random.hpp).
//
// Data flow: CampaignSpec ─▶ draw_sample(i) ─▶ sample_scenario(draw, arm) ─▶ simulate
// (on the scenario's plant, Sprite 200 or 6-DOF; metrics only) ─▶ RunRecord ─▶ a
// CampaignSink (the SQLite store of store.hpp, or the caller's own).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/analysis/metrics.hpp"
#include "auvsim/control/factory.hpp"
#include "auvsim/core/counter_random.hpp"
#include "auvsim/core/parameters.hpp"
#include "auvsim/model/prestero6dof.hpp"
#include "auvsim/sim/scenario.hpp"
#include "auvsim/sim/simulate.hpp"

namespace auvsim::campaign {

enum class DistributionKind {
  uniform,      ///< min, max
  normal,       ///< mean, std; optional min, max truncate it (by rejection)
  log_uniform,  ///< min > 0, max: log of the value uniform
  choice,       ///< one of values, with optional weights
  list,         ///< values[sample mod n]: every value in turn, no randomness
  sequence,     ///< start + step · sample: e.g. one current seed per sample
};
const std::vector<std::string>& distribution_kind_names();

struct Distribution {
  DistributionKind kind = DistributionKind::uniform;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  double mean = 0;
  double std = 0;
  std::vector<double> values;
  std::vector<double> weights;  ///< choice: empty means equal weights
  double start = 0;
  double step = 1;

  /// Impossible parameters (negative std, min ≥ max, a log-uniform bound ≤ 0, weights that do
  /// not match the values, a truncation that leaves almost nothing), keys as in the file.
  std::optional<ParameterError> validate() const;
  /// The value of sample `sample`, from its own stream.
  double draw(CounterRandom& random, std::uint64_t sample) const;
};

/// A parameter a campaign can vary: its name (as campaign files write it), unit, meaning, and
/// how a value is applied to a sample's scenario. Parameters of the vehicle change the plant
/// only: the autopilot keeps the nominal vehicle (Scenario::autopilot_vehicle), which is what
/// a model error is.
struct CampaignParameter {
  std::string name;
  std::string unit;
  std::string meaning;
  std::function<void(Scenario&, double)> apply;
  /// The parameter's value in a scenario (in `unit`), for a variation that scales or offsets
  /// it; empty for the campaign's own scales (a mass scale has no value of its own).
  std::function<double(const Scenario&)> value;
};
/// Every parameter a campaign can vary, in a fixed order.
const std::vector<CampaignParameter>& campaign_parameters();
const CampaignParameter* find_campaign_parameter(std::string_view name);

/// How a drawn value x changes its parameter p: set p = x (the default), scale p = p₀ · x, or
/// offset p = p₀ + x, p₀ being the value in the sample's scenario before (the base's, with the
/// arm's gains).
enum class VariationMode { set, scale, offset };
const std::vector<std::string>& variation_mode_names();

struct Variation {
  std::string parameter;  ///< a name of campaign_parameters()
  Distribution distribution;
  VariationMode mode = VariationMode::set;
};

/// One arm: the controller families of both axes and their gains (the base scenario's gains
/// with the arm's own overrides applied), and the guidance law with its parameters (the base
/// scenario's unless the arm names its own: a path-following law where the base has a path).
struct Arm {
  std::string name;
  ControllerType heading = ControllerType::bismc;
  ControllerType depth = ControllerType::bismc;
  HeadingGainSet heading_gains;
  DepthGainSet depth_gains;
  std::string guidance_law;                                  ///< "" = the base scenario's
  std::optional<GuidanceLawParameters> guidance_parameters;  ///< none = the base scenario's
};

/// The metrics a run reports, by the names stores and reports use: run_metric_fields(), then
/// path_metric_fields() (NaN for a run that follows no path).
const std::vector<std::string>& metric_names();
/// What a campaign keeps when its file names no metrics: every metric where an arm follows a
/// path, else those every run fills.
const std::vector<std::string>& default_metric_names(bool follows_path);
/// The unit of a metric of metric_names() ("" for another name).
std::string_view metric_unit(std::string_view name);
/// The position of a metric in metric_names() (and in metric_values()); none for another name.
std::optional<std::size_t> metric_index(std::string_view name);
/// The metrics of a run in the order of metric_names().
std::vector<double> metric_values(const RunMetrics& metrics);
/// The inverse of metric_values.
RunMetrics metrics_from_values(const std::vector<double>& values);

/// The most runs (samples × arms) a campaign may have: its report holds every run's metrics in
/// memory (about 100 bytes a run with the default metrics), and at the 1000 runs/s of a 2-core
/// machine 10 million runs take three hours.
inline constexpr std::uint64_t kMaxCampaignRuns = 10'000'000;

struct CampaignSpec {
  std::string name;
  std::string description;
  std::string file;  ///< where it was loaded from ("" when built in code)
  /// What identifies the campaign for resuming: the campaign file's text and the texts of the
  /// files it loads (see load_campaign); a store refuses a spec with another fingerprint.
  std::string fingerprint_text;
  /// The base scenario, its plant in it (base.six_dof_plant where it names a 6-DOF vehicle,
  /// whose own model, "vehicle.*" variations, a campaign does not vary yet).
  Scenario base;
  std::vector<Arm> arms;
  std::vector<Variation> variations;
  std::uint64_t samples = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> metrics;  ///< kept metrics, a subset of metric_names()

  /// Arms (at least one, unique names), variations (known parameters, each at most once, valid
  /// distributions), 1 ≤ samples with samples × arms ≤ kMaxCampaignRuns, and kept metrics;
  /// keys as in the campaign file.
  std::optional<ParameterError> validate() const;
};

/// The values sample `index` draws, one per variation in spec order.
struct SampleDraw {
  std::uint64_t index = 0;
  std::vector<double> values;
};
SampleDraw draw_sample(const CampaignSpec& spec, std::uint64_t index);

/// The scenario of one run: the base with the draw applied and the arm's controllers.
Scenario sample_scenario(const CampaignSpec& spec, const SampleDraw& draw, std::size_t arm);

enum class RunStatus { ok, diverged, failed };
const char* to_string(RunStatus status);

/// What one run (sample × arm) gave.
struct RunRecord {
  std::uint64_t sample = 0;
  std::size_t arm = 0;
  RunStatus status = RunStatus::ok;
  RunMetrics metrics;  ///< meaningful for status ok
  double wall_s = 0;
  double error_time_s = std::numeric_limits<double>::quiet_NaN();  ///< diverged: when
  std::string error_variable;                                      ///< diverged: what
  std::string message;                                             ///< diverged or failed
};

/// Runs one sample × arm, metrics only. A diverged or failed run is recorded, not thrown.
RunRecord run_one(const CampaignSpec& spec, const SampleDraw& draw, std::size_t arm);

/// Runs sample × arm pairs (draws[i] with arms[i]), metrics only, each recorded as run_one
/// records it and with the same metrics to the bit: the Sprite 200 runs with their plants in
/// lockstep vector lanes (sim/lockstep.hpp), 6-DOF runs one after another. Each record's wall
/// time is the block's shared equally. Throws std::invalid_argument unless there is one arm
/// per draw.
std::vector<RunRecord> run_block(const CampaignSpec& spec, std::span<const SampleDraw> draws,
                                 std::span<const std::size_t> arms);

/// Receives results on the thread that called run_campaign, in completion order.
class CampaignSink {
 public:
  virtual ~CampaignSink() = default;
  virtual void on_result(const SampleDraw& draw, const RunRecord& record) = 0;
};

struct RunKey {
  std::uint64_t sample = 0;
  std::size_t arm = 0;
};

/// The most worker threads a campaign starts: more than a few per core only costs memory and
/// switching, and the system's limit on threads is reached long before a run would gain.
inline constexpr unsigned kMaxCampaignThreads = 1024;

struct CampaignRunOptions {
  unsigned threads = 1;  ///< 1 … kMaxCampaignThreads (run_campaign refuses more)
  /// Hand each thread kPlantLanes runs at a time for run_block (the same results as one at a
  /// time with run_one; about 10 % faster through `auvsim campaign run`, docs/performance.md).
  bool lockstep = true;
  /// Polled between runs; true stops handing out new runs (those in flight finish).
  std::function<bool()> stop_requested;
};

/// Runs `todo` on `threads` worker threads and hands every result to `sink` on this thread.
/// Returns the number of runs completed (fewer than todo.size() if stopped).
std::size_t run_campaign(const CampaignSpec& spec, const std::vector<RunKey>& todo,
                         const CampaignRunOptions& options, CampaignSink& sink);

/// Every (sample, arm) of the spec, sample-major.
std::vector<RunKey> all_runs(const CampaignSpec& spec);

}  // namespace auvsim::campaign

// The analysis of a campaign store: per arm and metric the distribution (mean, std, median,
// p5/p95, worst) with a bootstrap 95 % confidence interval of the mean; paired differences
// between arms over the samples both finished (mean difference with its bootstrap interval,
// win rate, Wilcoxon signed-rank test, rank-biserial effect size); failure rates; the worst
// samples with their drawn parameters; and the rank correlation of every metric with every
// varied parameter. Every metric is an error or an effort, so lower is better throughout.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace auvsim::campaign {

/// What a store holds, read back whole.
struct StoreContents {
  std::string name;
  std::string version;
  std::uint64_t samples = 0;
  std::vector<std::string> arms;
  std::vector<std::string> metrics;
  std::vector<std::string> parameters;     ///< varied, in campaign order
  std::vector<std::vector<double>> draws;  ///< [sample][parameter]
  /// [arm][sample][metric]; NaN where the run is missing, diverged or failed.
  std::vector<std::vector<std::vector<double>>> values;
  /// [arm][sample]: "ok", "diverged", "failed", or "" where not run yet.
  std::vector<std::vector<std::string>> status;
};
/// Throws StoreError for a file that is not a campaign store.
StoreContents read_store(const std::string& path);

/// The value of a statistic with no data (no finished run, no pair): NaN.
inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

struct Interval {
  double low = kNoValue;
  double high = kNoValue;
};

struct MetricSummary {
  std::string arm;
  std::string metric;
  std::size_t count = 0;  ///< finished runs
  /// NaN (shown as "—", empty in CSV, null in JSON) where no run finished: never a zero that
  /// would read as a perfect score.
  double mean = kNoValue, std = kNoValue, median = kNoValue, p5 = kNoValue, p95 = kNoValue,
         worst = kNoValue;
  Interval mean_ci;  ///< bootstrap 95 %
};

struct PairedComparison {
  std::string arm_a, arm_b, metric;
  std::size_t pairs = 0;  ///< samples where both finished
  // NaN where there are no pairs.
  double mean_difference = kNoValue;  ///< mean of a − b (negative: a is better)
  Interval difference_ci;             ///< bootstrap 95 %
  double win_rate_a = kNoValue;       ///< share of pairs with a < b (ties count half)
  double wilcoxon_p = kNoValue;       ///< two-sided, normal approximation with tie correction
  double rank_biserial = kNoValue;  ///< (W₊ − W₋)/(W₊ + W₋) of b − a: +1 when a always wins
};

struct FailureRate {
  std::string arm;
  std::size_t runs = 0, diverged = 0, failed = 0, missing = 0;
};

struct WorstSample {
  std::string arm, metric;
  std::uint64_t sample = 0;
  double value = 0;
  std::vector<double> draw;
};

/// How a metric moves with a varied parameter. For a linear parameter, Spearman's rank
/// correlation ρ in [−1, 1]. For a direction (a parameter that is an angle around the compass,
/// is_circular_parameter), a linear correlation would depend on where 0° is put, so the
/// circular–linear correlation of the metric's ranks with the angle: the multiple correlation
/// R of the ranks with cos θ, sin θ, cos 2θ, sin 2θ (least squares), in [0, 1], unsigned. The
/// first harmonic alone is Mardia's (1976) R; the second catches an effect that repeats every
/// 180° (a current across survey lines flown both ways).
struct Sensitivity {
  std::string arm, metric, parameter;
  double spearman = 0;  ///< ρ, or R for a circular parameter
  bool circular = false;
};

/// Whether a varied parameter is a direction around the compass (current.heading_deg,
/// current.final_heading_deg, initial.psi_deg): its sensitivity is circular–linear.
bool is_circular_parameter(const std::string& name);

struct CampaignReport {
  StoreContents store;
  std::vector<MetricSummary> summaries;
  std::vector<PairedComparison> comparisons;
  std::vector<FailureRate> failures;
  std::vector<WorstSample> worst;
  std::vector<Sensitivity> sensitivities;
};

/// The whole analysis. `bootstrap_resamples` resamples (seeded: the report is reproducible).
CampaignReport analyse(StoreContents store, int bootstrap_resamples = 2000);

/// The report as markdown; `store_path` and `command` are quoted in its header.
std::string report_markdown(const CampaignReport& report, const std::string& store_path,
                            const std::string& command);
/// The report as data: a JSON object (text) with the campaign, its arms, its metrics with their
/// units, the varied parameters, and every table of the report (failures, summaries, paired
/// comparisons, worst samples, sensitivities) as arrays of objects whose keys carry their
/// units where they have one; a statistic that does not exist (no finished run) is null.
/// docs/campaign-format.md lists the keys.
std::string report_json(const CampaignReport& report, const std::string& store_path);
std::string summaries_csv(const CampaignReport& report);
std::string comparisons_csv(const CampaignReport& report);
/// Every run with its sample's drawn parameters: sample, arm, status, parameters…, metrics…
/// (what tools/auvsim_campaign_plot.py draws from).
std::string runs_csv(const StoreContents& store);

}  // namespace auvsim::campaign

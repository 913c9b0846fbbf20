// The report of a tuning store (tuning.hpp): its outcome, the test comparison as a campaign's
// contents, the evaluations as CSV and the markdown report.
#include <fmt/format.h>

#include <cmath>

#include "auvsim/campaign/tuning.hpp"
#include "auvsim/core/text.hpp"

namespace auvsim::campaign {

namespace {

std::string number(double x) {
  if (std::isnan(x)) return "—";
  return fmt::format("{:.4g}", x);
}

}  // namespace

const std::vector<RunRecord>& runs_of(const TuningStoreContents& store, const TuningEvaluation& e) {
  return e.same_as ? store.evaluations.at(*e.same_as).runs : e.runs;
}

TuningOutcome outcome_of(const TuningStoreContents& store) {
  TuningOutcome out;
  std::vector<double> start;
  for (const TuningVariable& v : store.bounds) start.push_back(v.start);
  BestEvaluation best(store.constraint_max);
  for (const TuningEvaluation& e : store.evaluations) {
    best.offer(e);
    if (on_training(e.phase) && !out.start_train && same_bits(e.x, start)) {
      out.start_train = e.index;
    }
    if (e.phase == EvaluationPhase::test_start) out.start_test = e.index;
    if (e.phase == EvaluationPhase::test_best) out.best_test = e.index;
  }
  out.best_train = best.index();
  return out;
}

std::optional<StoreContents> test_comparison(const TuningStoreContents& store) {
  const TuningOutcome outcome = outcome_of(store);
  if (!outcome.start_test || !outcome.best_test) return std::nullopt;
  StoreContents c;
  c.name = store.name + " (test samples)";
  c.version = store.version;
  c.samples = store.test_samples;
  c.arms = {"tuned", "start"};  // the pairs' a is the tuned: a − b is tuned − start
  // The metrics the runs fill (not a path's where the arm follows none).
  std::vector<std::size_t> columns;
  for (const std::string& m : store.metrics) {
    const std::optional<std::size_t> i = metric_index(m);
    for (const RunRecord& r : runs_of(store, store.evaluations.at(*outcome.start_test))) {
      if (i && r.status == RunStatus::ok && !std::isnan(metric_values(r.metrics)[*i])) {
        c.metrics.push_back(m);
        columns.push_back(*i);
        break;
      }
    }
  }
  c.draws.assign(c.samples, {});
  for (std::uint64_t index : {*outcome.best_test, *outcome.start_test}) {
    const std::vector<RunRecord>& runs = runs_of(store, store.evaluations.at(index));
    std::vector<std::vector<double>> values(c.samples,
                                            std::vector<double>(c.metrics.size(), kNoValue));
    std::vector<std::string> status(c.samples);
    for (const RunRecord& r : runs) {
      if (r.sample >= c.samples) continue;
      status[r.sample] = to_string(r.status);
      if (r.status != RunStatus::ok) continue;
      const std::vector<double> all = metric_values(r.metrics);
      for (std::size_t k = 0; k < columns.size(); ++k) values[r.sample][k] = all[columns[k]];
    }
    c.values.push_back(std::move(values));
    c.status.push_back(std::move(status));
  }
  return c;
}

std::string tuning_evaluations_csv(const TuningStoreContents& store) {
  std::string out = "evaluation,phase,objective,best_so_far,diverged,wall_s,same_as";
  for (const std::string& v : store.variables) out += "," + v;
  for (const std::string& s : store.statistics) out += ",\"" + s + "\"";
  out += "\n";
  BestEvaluation best(store.constraint_max);
  const auto text = [](double x) { return std::isnan(x) ? std::string() : fmt::format("{}", x); };
  for (const TuningEvaluation& e : store.evaluations) {
    best.offer(e);
    out += fmt::format("{},{},{},{},{},{},{}", e.index, to_string(e.phase), text(e.objective),
                       best.index() ? text(best.objective()) : std::string(), e.diverged,
                       text(e.wall_s), e.same_as ? std::to_string(*e.same_as) : std::string());
    for (double x : e.x) out.append(",").append(text(x));
    for (double s : e.statistics) out.append(",").append(text(s));
    out += "\n";
  }
  return out;
}

std::string tuning_report_markdown(const TuningStoreContents& store, const std::string& store_path,
                                   const std::string& command) {
  const TuningOutcome outcome = outcome_of(store);
  std::string md = "# Tuning '" + store.name + "'\n\n";
  md += "Made by `" + command + "` from the store `" + store_path + "` (tuning file " +
        (store.file.empty() ? std::string("built in code") : "`" + store.file + "`") + ", auvsim " +
        store.version + ").\n\n";
  std::uint64_t computed = 0;
  double wall = 0;
  for (const TuningEvaluation& e : store.evaluations) {
    if (!e.same_as) ++computed;
    wall += std::isnan(e.wall_s) ? 0 : e.wall_s;
  }
  md += fmt::format(
      "Algorithm {}, budget {} evaluations; {} evaluations stored ({} run, the others the same "
      "point asked again), {} training and {} test samples; {:.1f} s of evaluations. ",
      store.algorithm, store.budget, store.evaluations.size(), computed, store.training_samples,
      store.test_samples, wall);
  md +=
      store.finished_utc.empty()
          ? std::string("**Not finished**: the same `auvsim tune` command resumes it.\n\n")
          : "Finished " + store.finished_utc + " (NLopt: " + store.stop_reason +
                (store.polish_stop_reason.empty() ? "" : ", polish: " + store.polish_stop_reason) +
                ").\n\n";

  md += "## Variables\n\n";
  md += markdown_table_header({"variable", "scale", "min", "max", "start", "best"});
  for (std::size_t k = 0; k < store.variables.size(); ++k) {
    const TuningVariable& v = store.bounds.at(k);
    const std::string best =
        outcome.best_train ? fmt::format("{:.6g}", store.evaluations[*outcome.best_train].x[k])
                           : "—";
    md +=
        fmt::format("| {} | {} | {:g} | {:g} | {:.6g} | {} |\n", v.key,
                    v.scale == VariableScale::log ? "log" : "linear", v.min, v.max, v.start, best);
  }

  md += "\n## Objective: start and best, training and test\n\n";
  md +=
      "J and each of its statistics at the start point and at the best training point, on "
      "the training samples and on the held-out test samples (the generalisation gap: test "
      "minus training).\n\n";
  md += markdown_table_header(
      {"quantity", "start, training", "best, training", "start, test", "best, test"});
  const auto cell = [&](const std::optional<std::uint64_t>& index, std::size_t statistic) {
    if (!index) return std::string("—");
    const TuningEvaluation& e = store.evaluations.at(*index);
    return number(statistic == 0 ? e.objective : e.statistics.at(statistic - 1));
  };
  for (std::size_t s = 0; s <= store.statistics.size(); ++s) {
    md += "| " + (s == 0 ? std::string("**J**") : store.statistics[s - 1]) + " | " +
          cell(outcome.start_train, s) + " | " + cell(outcome.best_train, s) + " | " +
          cell(outcome.start_test, s) + " | " + cell(outcome.best_test, s) + " |\n";
  }
  const auto diverged = [&](const std::optional<std::uint64_t>& index) {
    return index ? std::to_string(store.evaluations.at(*index).diverged) : std::string("—");
  };
  md += "| runs diverged or failed | " + diverged(outcome.start_train) + " | " +
        diverged(outcome.best_train) + " | " + diverged(outcome.start_test) + " | " +
        diverged(outcome.best_test) + " |\n";

  if (const std::optional<StoreContents> test = test_comparison(store)) {
    const CampaignReport report = analyse(*test);
    md += "\n## Paired comparison on the test samples: tuned against start\n\n";
    md +=
        "Each test sample run with both gain sets (the campaign report's statistics: a negative "
        "mean difference means the tuned gains do better; lower is better for every "
        "metric).\n\n";
    md += markdown_table_header({"metric", "pairs", "mean tuned − start", "95 % CI", "tuned wins",
                                 "Wilcoxon p", "rank-biserial"});
    for (const PairedComparison& c : report.comparisons) {
      if (c.arm_a != "tuned") continue;
      md += fmt::format(
          "| {} | {} | {} | [{}, {}] | {} | {} | {} |\n", c.metric, c.pairs,
          number(c.mean_difference), number(c.difference_ci.low), number(c.difference_ci.high),
          std::isnan(c.win_rate_a) ? "—" : fmt::format("{:.0f} %", 100 * c.win_rate_a),
          number(c.wilcoxon_p), number(c.rank_biserial));
    }
  }

  md += "\n## Convergence\n\n";
  md += markdown_table_header({"evaluations", "best J so far", "at"});
  BestEvaluation best(store.constraint_max);
  std::uint64_t shown = 0, count = 0;
  for (const TuningEvaluation& e : store.evaluations) {
    if (!on_training(e.phase)) continue;
    ++count;
    best.offer(e);
    // Powers of two and the last: a few rows whatever the budget.
    if ((count & (count - 1)) == 0 || e.index + 1 == store.evaluations.size() ||
        e.index + 1 == outcome.start_test.value_or(store.evaluations.size())) {
      if (count != shown) {
        md += fmt::format("| {} | {} | {} |\n", count, number(best.objective()), *best.index());
      }
      shown = count;
    }
  }
  return md;
}

}  // namespace auvsim::campaign

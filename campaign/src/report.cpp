#include "auvsim/campaign/report.hpp"

#include <fmt/format.h>
#include <sqlite3.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <numeric>

#include "auvsim/analysis/metrics.hpp"
#include "auvsim/campaign/campaign.hpp"
#include "auvsim/campaign/store.hpp"
#include "auvsim/core/counter_random.hpp"
#include "sqlite_support.hpp"

namespace auvsim::campaign {

namespace {

const double kNaN = std::nan("");

/// Quantile by linear interpolation between order statistics (sorted input).
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kNaN;
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(position);
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (position - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

double mean_of(const std::vector<double>& v) {
  return v.empty() ? kNaN
                   : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

/// Percentile bootstrap 95 % interval of the mean, from counter-based draws keyed by `key`.
Interval bootstrap_mean(const std::vector<double>& v, int resamples, std::uint64_t key) {
  if (v.size() < 2) return {kNaN, kNaN};
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (int b = 0; b < resamples; ++b) {
    CounterRandom random(key, static_cast<std::uint64_t>(b), 0);
    double sum = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      sum += v[static_cast<std::size_t>(random.uniform() * static_cast<double>(v.size()))];
    }
    means[static_cast<std::size_t>(b)] = sum / static_cast<double>(v.size());
  }
  std::sort(means.begin(), means.end());
  return {quantile(means, 0.025), quantile(means, 0.975)};
}

/// Average ranks (1-based), ties sharing their mean rank; also Σ(t³ − t) over tie groups.
std::vector<double> ranks(const std::vector<double>& v, double* tie_term = nullptr) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> out(v.size());
  double ties = 0;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) out[order[k]] = rank;
    const double t = static_cast<double>(j - i + 1);
    ties += t * t * t - t;
    i = j + 1;
  }
  if (tie_term) *tie_term = ties;
  return out;
}

double pearson(const std::vector<double>& x, const std::vector<double>& y);

/// The circular–linear correlation of y with the angle x [deg]: the multiple correlation R in
/// [0, 1] of y with cos x, sin x, cos 2x and sin 2x (least squares; the first harmonic alone is
/// Mardia's R, the second catches what repeats every 180°).
double circular_linear(const std::vector<double>& x_deg, const std::vector<double>& y) {
  constexpr int kTerms = 5;  // 1, cos x, sin x, cos 2x, sin 2x
  Eigen::Matrix<double, kTerms, kTerms> normal = Eigen::Matrix<double, kTerms, kTerms>::Zero();
  Eigen::Matrix<double, kTerms, 1> right = Eigen::Matrix<double, kTerms, 1>::Zero();
  const double my = mean_of(y);
  double total = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double a = x_deg[i] * std::numbers::pi / 180;
    Eigen::Matrix<double, kTerms, 1> row;
    row << 1, std::cos(a), std::sin(a), std::cos(2 * a), std::sin(2 * a);
    normal += row * row.transpose();
    right += row * y[i];
    total += (y[i] - my) * (y[i] - my);
  }
  if (!(total > 0)) return kNaN;
  const Eigen::Matrix<double, kTerms, 1> beta = normal.ldlt().solve(right);
  double residual = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double a = x_deg[i] * std::numbers::pi / 180;
    Eigen::Matrix<double, kTerms, 1> row;
    row << 1, std::cos(a), std::sin(a), std::cos(2 * a), std::sin(2 * a);
    const double e = y[i] - row.dot(beta);
    residual += e * e;
  }
  return std::sqrt(std::clamp(1 - residual / total, 0.0, 1.0));
}

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const double mx = mean_of(x), my = mean_of(y);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : kNaN;
}

}  // namespace

StoreContents read_store(const std::string& path) {
  using detail::column_real;
  using detail::column_text;
  using detail::quoted;
  const detail::ReadOnlyDatabase db(path);
  StoreContents out;
  std::string arms, metrics, samples;
  db.query("SELECT key, value FROM campaign", [&](sqlite3_stmt* s) {
    const std::string key = column_text(s, 0);
    if (key == "name") out.name = column_text(s, 1);
    if (key == "auvsim_version") out.version = column_text(s, 1);
    if (key == "arms") arms = column_text(s, 1);
    if (key == "metrics") metrics = column_text(s, 1);
    if (key == "samples") samples = column_text(s, 1);
  });
  if (arms.empty() || samples.empty()) {
    throw StoreError(path + ": is not an auvsim campaign store (no campaign record)");
  }
  out.arms = detail::split_list(arms);
  out.metrics = detail::split_list(metrics);
  out.samples = std::stoull(samples);
  db.query("PRAGMA table_info(samples)", [&](sqlite3_stmt* s) {
    const std::string column = column_text(s, 1);
    if (column != "sample") out.parameters.push_back(column);
  });
  out.draws.assign(out.samples, std::vector<double>(out.parameters.size(), kNaN));
  std::string sql = "SELECT sample";
  for (const std::string& p : out.parameters) sql += ", " + quoted(p);
  db.query(sql + " FROM samples", [&](sqlite3_stmt* s) {
    const auto i = static_cast<std::uint64_t>(sqlite3_column_int64(s, 0));
    if (i >= out.samples) return;
    for (std::size_t k = 0; k < out.parameters.size(); ++k) {
      out.draws[i][k] = column_real(s, static_cast<int>(k) + 1);
    }
  });
  out.values.assign(
      out.arms.size(),
      std::vector<std::vector<double>>(out.samples, std::vector<double>(out.metrics.size(), kNaN)));
  out.status.assign(out.arms.size(), std::vector<std::string>(out.samples));
  sql = "SELECT sample, arm, status";
  for (const std::string& m : out.metrics) sql += ", " + quoted(m);
  db.query(sql + " FROM runs", [&](sqlite3_stmt* s) {
    const auto i = static_cast<std::uint64_t>(sqlite3_column_int64(s, 0));
    const auto arm = std::find(out.arms.begin(), out.arms.end(), column_text(s, 1));
    if (i >= out.samples || arm == out.arms.end()) return;
    const auto a = static_cast<std::size_t>(arm - out.arms.begin());
    out.status[a][i] = column_text(s, 2);
    if (out.status[a][i] != "ok") return;
    for (std::size_t k = 0; k < out.metrics.size(); ++k) {
      out.values[a][i][k] = column_real(s, static_cast<int>(k) + 3);
    }
  });
  return out;
}

bool is_circular_parameter(const std::string& name) {
  return name == "current.heading_deg" || name == "current.final_heading_deg" ||
         name == "initial.psi_deg";
}

CampaignReport analyse(StoreContents store, int bootstrap_resamples) {
  CampaignReport r;
  const std::size_t arms = store.arms.size(), metrics = store.metrics.size();
  const auto finished = [&](std::size_t a, std::size_t m) {
    std::vector<double> v;
    for (const auto& sample : store.values[a]) {
      if (std::isfinite(sample[m])) v.push_back(sample[m]);
    }
    return v;
  };
  for (std::size_t a = 0; a < arms; ++a) {
    FailureRate f;
    f.arm = store.arms[a];
    for (const std::string& s : store.status[a]) {
      ++f.runs;
      if (s == "diverged") ++f.diverged;
      if (s == "failed") ++f.failed;
      if (s.empty()) ++f.missing;
    }
    r.failures.push_back(f);
    for (std::size_t m = 0; m < metrics; ++m) {
      std::vector<double> v = finished(a, m);
      MetricSummary s;
      s.arm = store.arms[a];
      s.metric = store.metrics[m];
      s.count = v.size();
      if (!v.empty()) {
        s.mean = mean_of(v);
        double var = 0;
        for (double x : v) var += (x - s.mean) * (x - s.mean);
        s.std = v.size() > 1 ? std::sqrt(var / static_cast<double>(v.size() - 1)) : 0;
        s.mean_ci = bootstrap_mean(v, bootstrap_resamples, detail::fnv1a64(s.arm + "/" + s.metric));
        std::sort(v.begin(), v.end());
        s.median = quantile(v, 0.5);
        s.p5 = quantile(v, 0.05);
        s.p95 = quantile(v, 0.95);
        s.worst = v.back();
      }
      r.summaries.push_back(s);
    }
  }
  for (std::size_t a = 0; a < arms; ++a) {
    for (std::size_t b = a + 1; b < arms; ++b) {
      for (std::size_t m = 0; m < metrics; ++m) {
        std::vector<double> d;  // a − b
        for (std::uint64_t i = 0; i < store.samples; ++i) {
          const double x = store.values[a][i][m], y = store.values[b][i][m];
          if (std::isfinite(x) && std::isfinite(y)) d.push_back(x - y);
        }
        PairedComparison c;
        c.arm_a = store.arms[a];
        c.arm_b = store.arms[b];
        c.metric = store.metrics[m];
        c.pairs = d.size();
        if (!d.empty()) {
          c.mean_difference = mean_of(d);
          c.difference_ci = bootstrap_mean(
              d, bootstrap_resamples, detail::fnv1a64(c.arm_a + "-" + c.arm_b + "/" + c.metric));
          double wins = 0;
          std::vector<double> nonzero;
          for (double x : d) {
            wins += x < 0 ? 1.0 : (x == 0 ? 0.5 : 0.0);
            if (x != 0) nonzero.push_back(x);
          }
          c.win_rate_a = wins / static_cast<double>(d.size());
          c.wilcoxon_p = 1;  // every pair tied: no evidence either way
          c.rank_biserial = 0;
          if (!nonzero.empty()) {
            std::vector<double> magnitude(nonzero.size());
            for (std::size_t k = 0; k < nonzero.size(); ++k) magnitude[k] = std::abs(nonzero[k]);
            double tie_term = 0;
            const std::vector<double> rk = ranks(magnitude, &tie_term);
            double w_a = 0, total = 0;  // W₊ of b − a: ranks where a is lower
            for (std::size_t k = 0; k < nonzero.size(); ++k) {
              total += rk[k];
              if (nonzero[k] < 0) w_a += rk[k];
            }
            const double n = static_cast<double>(nonzero.size());
            const double mean = n * (n + 1) / 4;
            const double variance = n * (n + 1) * (2 * n + 1) / 24 - tie_term / 48;
            if (variance > 0) {
              const double z = (std::abs(w_a - mean) - 0.5 > 0 ? std::abs(w_a - mean) - 0.5 : 0.0) /
                               std::sqrt(variance);
              c.wilcoxon_p = std::erfc(z / std::sqrt(2.0));
            }
            c.rank_biserial = (w_a - (total - w_a)) / total;
          }
        }
        r.comparisons.push_back(c);
      }
    }
  }
  // The three worst samples of each arm in heading and depth IAE.
  for (std::size_t a = 0; a < arms; ++a) {
    for (const char* name : {"heading_IAE", "depth_IAE"}) {
      const auto it = std::find(store.metrics.begin(), store.metrics.end(), name);
      if (it == store.metrics.end()) continue;
      const auto m = static_cast<std::size_t>(it - store.metrics.begin());
      std::vector<std::uint64_t> order;
      for (std::uint64_t i = 0; i < store.samples; ++i) {
        if (std::isfinite(store.values[a][i][m])) order.push_back(i);
      }
      std::sort(order.begin(), order.end(), [&](std::uint64_t x, std::uint64_t y) {
        return store.values[a][x][m] > store.values[a][y][m];
      });
      for (std::size_t k = 0; k < std::min<std::size_t>(3, order.size()); ++k) {
        r.worst.push_back(
            {store.arms[a], name, order[k], store.values[a][order[k]][m], store.draws[order[k]]});
      }
    }
  }
  for (std::size_t a = 0; a < arms; ++a) {
    for (std::size_t m = 0; m < metrics; ++m) {
      for (std::size_t p = 0; p < store.parameters.size(); ++p) {
        std::vector<double> x, y;
        for (std::uint64_t i = 0; i < store.samples; ++i) {
          if (std::isfinite(store.values[a][i][m]) && std::isfinite(store.draws[i][p])) {
            x.push_back(store.draws[i][p]);
            y.push_back(store.values[a][i][m]);
          }
        }
        if (x.size() < 3) continue;
        if (is_circular_parameter(store.parameters[p])) {
          r.sensitivities.push_back({store.arms[a], store.metrics[m], store.parameters[p],
                                     circular_linear(x, ranks(y)), true});
        } else {
          r.sensitivities.push_back({store.arms[a], store.metrics[m], store.parameters[p],
                                     pearson(ranks(x), ranks(y)), false});
        }
      }
    }
  }
  r.store = std::move(store);
  return r;
}

namespace {

std::string number(double x) {
  if (!std::isfinite(x)) return "—";
  const double a = std::abs(x);
  if (a != 0 && (a >= 1e5 || a < 1e-3)) return fmt::format("{:.3e}", x);
  return fmt::format("{:.4g}", x);
}

bool headline(const std::string& metric) {
  return metric == "heading_IAE" || metric == "depth_IAE" || metric == "heading_ASSE" ||
         metric == "depth_ASSE" || metric == "rudder_TV" || metric == "elevator_TV" ||
         metric == "elevator_saturated" || metric == "path_cross_track_RMS" ||
         metric == "path_cross_track_max" || metric == "path_completion_time";
}

}  // namespace

std::string report_markdown(const CampaignReport& r, const std::string& store_path,
                            const std::string& command) {
  const StoreContents& s = r.store;
  std::string md = fmt::format("# Campaign report: {}\n\n", s.name);
  md += fmt::format(
      "Generated by `{}` from the store `{}` (auvsim {}); do not edit by hand. {} samples × {} "
      "arms ({}). Every metric is an error or an effort: lower is better. Intervals are "
      "percentile bootstrap 95 % intervals of the mean (2000 resamples, seeded); paired "
      "comparisons use the samples where both arms finished; p is the two-sided Wilcoxon "
      "signed-rank test (normal approximation); r the rank-biserial effect size (+1: the first "
      "arm is better on every sample).\n\n",
      command, store_path, s.version, s.samples, s.arms.size(), fmt::join(s.arms, ", "));
  if (!s.parameters.empty()) {
    md += fmt::format("Varied: {}.\n\n", fmt::join(s.parameters, ", "));
  }
  // The ranking: per headline metric, the arms by mean, and how often each beats the next.
  md +=
      "## Ranking\n\nArms by mean (lowest first); between neighbours, the share of samples on "
      "which the better one wins and the Wilcoxon p.\n\n";
  for (const std::string& metric : s.metrics) {
    if (!headline(metric)) continue;
    std::vector<const MetricSummary*> order;
    for (const MetricSummary& m : r.summaries) {
      if (m.metric == metric && m.count > 0) order.push_back(&m);
    }
    std::sort(order.begin(), order.end(),
              [](const MetricSummary* x, const MetricSummary* y) { return x->mean < y->mean; });
    std::string line = "- `" + metric + "`: ";
    if (order.empty()) line += "no arm has a finished run";
    for (std::size_t k = 0; k < order.size(); ++k) {
      line += order[k]->arm + " (" + number(order[k]->mean) + ")";
      if (k + 1 == order.size()) break;
      for (const PairedComparison& c : r.comparisons) {
        if (c.metric != metric) continue;
        const bool forward = c.arm_a == order[k]->arm && c.arm_b == order[k + 1]->arm;
        const bool backward = c.arm_b == order[k]->arm && c.arm_a == order[k + 1]->arm;
        if (!forward && !backward) continue;
        if (c.pairs == 0) {
          line += " < [no sample where both finished] ";
          continue;
        }
        const double wins = forward ? c.win_rate_a : 1 - c.win_rate_a;
        line += fmt::format(" < [{:.0f} %, p = {}] ", 100 * wins, number(c.wilcoxon_p));
      }
    }
    md += line + "\n";
  }
  md += "\n## Failures\n\n| arm | runs | diverged | failed | not run |\n|---|---|---|---|---|\n";
  for (const FailureRate& f : r.failures) {
    md +=
        fmt::format("| {} | {} | {} | {} | {} |\n", f.arm, f.runs, f.diverged, f.failed, f.missing);
  }
  md +=
      "\n## Metrics per arm\n\n(All metrics in `summary.csv`.)\n\n"
      "| metric | arm | n | mean [95 % CI] | std | median | p5 | p95 | worst |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& metric : s.metrics) {
    if (!headline(metric)) continue;
    for (const MetricSummary& m : r.summaries) {
      if (m.metric != metric) continue;
      md += fmt::format("| {} | {} | {} | {} [{}, {}] | {} | {} | {} | {} | {} |\n", m.metric,
                        m.arm, m.count, number(m.mean), number(m.mean_ci.low),
                        number(m.mean_ci.high), number(m.std), number(m.median), number(m.p5),
                        number(m.p95), number(m.worst));
    }
  }
  md +=
      "\n## Paired comparisons\n\n(All metrics in `paired.csv`.)\n\n"
      "| metric | a − b | pairs | mean difference [95 % CI] | a wins | p | r |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const std::string& metric : s.metrics) {
    if (!headline(metric)) continue;
    for (const PairedComparison& c : r.comparisons) {
      if (c.metric != metric) continue;
      md +=
          fmt::format("| {} | {} − {} | {} | {} [{}, {}] | {} | {} | {} |\n", c.metric, c.arm_a,
                      c.arm_b, c.pairs, number(c.mean_difference), number(c.difference_ci.low),
                      number(c.difference_ci.high),
                      std::isnan(c.win_rate_a) ? "—" : fmt::format("{:.1f} %", 100 * c.win_rate_a),
                      number(c.wilcoxon_p),
                      std::isnan(c.rank_biserial) ? "—" : fmt::format("{:+.2f}", c.rank_biserial));
    }
  }
  if (!r.worst.empty()) {
    md +=
        "\n## Worst samples\n\n(Rerun one with its parameters from the store's `samples` "
        "table.)\n\n| arm | metric | sample | value | parameters |\n|---|---|---|---|---|\n";
    for (const WorstSample& w : r.worst) {
      std::vector<std::string> values;
      for (std::size_t p = 0; p < w.draw.size(); ++p) {
        values.push_back(s.parameters[p] + " = " + number(w.draw[p]));
      }
      md += fmt::format("| {} | {} | {} | {} | {} |\n", w.arm, w.metric, w.sample, number(w.value),
                        values.empty() ? "—" : fmt::format("{}", fmt::join(values, ", ")));
    }
  }
  if (!s.parameters.empty()) {
    md +=
        "\n## Sensitivity\n\nSpearman rank correlation ρ of each headline metric with each "
        "varied parameter; for a direction (marked °), the circular–linear correlation R of "
        "the metric's ranks with cos θ, sin θ, cos 2θ and sin 2θ (Mardia's R with the second "
        "harmonic, which catches an effect that repeats every 180°, as a current across a "
        "line flown both ways), unsigned in [0, 1], since a rank correlation with an angle "
        "depends on where 0° is put.\n\n"
        "| arm | metric |";
    for (const std::string& p : s.parameters) {
      md += " " + p + (is_circular_parameter(p) ? " (°, R)" : "") + " |";
    }
    md += "\n|---|---|";
    for (std::size_t p = 0; p < s.parameters.size(); ++p) md += "---|";
    md += "\n";
    for (const std::string& arm : s.arms) {
      for (const std::string& metric : s.metrics) {
        if (!headline(metric)) continue;
        md += fmt::format("| {} | {} |", arm, metric);
        for (const std::string& p : s.parameters) {
          double rho = std::nan("");
          for (const Sensitivity& x : r.sensitivities) {
            if (x.arm == arm && x.metric == metric && x.parameter == p) rho = x.spearman;
          }
          md += !std::isfinite(rho)        ? std::string(" – |")
                : is_circular_parameter(p) ? fmt::format(" {:.2f} |", rho)
                                           : fmt::format(" {:+.2f} |", rho);
        }
        md += "\n";
      }
    }
  }
  return md;
}

namespace {
/// A CSV cell: the number as fmt writes it (round-trips exactly), empty for no value.
std::string csv_number(double x) { return std::isnan(x) ? std::string() : fmt::format("{}", x); }
}  // namespace

std::string summaries_csv(const CampaignReport& r) {
  std::string csv = "arm,metric,count,mean,mean_ci_low,mean_ci_high,std,median,p5,p95,worst\n";
  for (const MetricSummary& m : r.summaries) {
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", m.arm, m.metric, m.count,
                       csv_number(m.mean), csv_number(m.mean_ci.low), csv_number(m.mean_ci.high),
                       csv_number(m.std), csv_number(m.median), csv_number(m.p5), csv_number(m.p95),
                       csv_number(m.worst));
  }
  return csv;
}

std::string comparisons_csv(const CampaignReport& r) {
  std::string csv =
      "arm_a,arm_b,metric,pairs,mean_difference,ci_low,ci_high,win_rate_a,wilcoxon_p,"
      "rank_biserial\n";
  for (const PairedComparison& c : r.comparisons) {
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", c.arm_a, c.arm_b, c.metric, c.pairs,
                       csv_number(c.mean_difference), csv_number(c.difference_ci.low),
                       csv_number(c.difference_ci.high), csv_number(c.win_rate_a),
                       csv_number(c.wilcoxon_p), csv_number(c.rank_biserial));
  }
  return csv;
}

std::string runs_csv(const StoreContents& s) {
  std::string csv = "sample,arm,status";
  for (const std::vector<std::string>* names : {&s.parameters, &s.metrics}) {
    for (const std::string& name : *names) {
      csv += ',';
      csv += name;
    }
  }
  csv += '\n';
  const auto cell = [](double x) {
    return std::isfinite(x) ? fmt::format("{}", x) : std::string();
  };
  for (std::uint64_t i = 0; i < s.samples; ++i) {
    for (std::size_t a = 0; a < s.arms.size(); ++a) {
      if (s.status[a][i].empty()) continue;
      csv += fmt::format("{},{},{}", i, s.arms[a], s.status[a][i]);
      for (const std::vector<double>* row : {&s.draws[i], &s.values[a][i]}) {
        for (double x : *row) {
          csv += ',';
          csv += cell(x);
        }
      }
      csv += '\n';
    }
  }
  return csv;
}

namespace {

/// The unit of a store's metric (analysis/metrics.hpp), "" for one this build does not know.
std::string metric_unit(const std::string& name) {
  return std::string(campaign::metric_unit(name));
}

/// A statistic, or null where it does not exist (NaN, no finished run).
nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json interval_json(const Interval& interval) {
  return nlohmann::json::array({number_or_null(interval.low), number_or_null(interval.high)});
}

/// The statistics of a row over its finished runs (or pairs): null, never a zero, where there
/// are none.
struct RowStatistics {
  bool any;
  nlohmann::json operator()(double value) const {
    return any ? number_or_null(value) : nlohmann::json(nullptr);
  }
  nlohmann::json interval(const Interval& value) const {
    return any ? interval_json(value) : nlohmann::json(nullptr);
  }
};

}  // namespace

std::string report_json(const CampaignReport& r, const std::string& store_path) {
  using nlohmann::json;
  const StoreContents& s = r.store;
  json out;
  out["campaign"] = s.name;
  out["store"] = store_path;
  out["auvsim_version"] = s.version;
  out["samples"] = s.samples;
  out["arms"] = s.arms;
  json metrics = json::array();
  for (const std::string& m : s.metrics) metrics.push_back({{"name", m}, {"unit", metric_unit(m)}});
  out["metrics"] = metrics;
  json parameters = json::array();
  for (const std::string& p : s.parameters) {
    const CampaignParameter* known = find_campaign_parameter(p);
    parameters.push_back({{"name", p},
                          {"unit", known ? known->unit : ""},
                          {"meaning", known ? known->meaning : ""}});
  }
  out["parameters"] = parameters;
  json failures = json::array();
  for (const FailureRate& f : r.failures) {
    failures.push_back({{"arm", f.arm},
                        {"runs", f.runs},
                        {"diverged", f.diverged},
                        {"failed", f.failed},
                        {"missing", f.missing}});
  }
  out["failures"] = failures;
  json summaries = json::array();
  for (const MetricSummary& m : r.summaries) {
    const RowStatistics stat{m.count > 0};
    summaries.push_back({{"arm", m.arm},
                         {"metric", m.metric},
                         {"unit", metric_unit(m.metric)},
                         {"count", m.count},
                         {"mean", stat(m.mean)},
                         {"mean_ci95", stat.interval(m.mean_ci)},
                         {"std", stat(m.std)},
                         {"median", stat(m.median)},
                         {"p5", stat(m.p5)},
                         {"p95", stat(m.p95)},
                         {"worst", stat(m.worst)}});
  }
  out["summaries"] = summaries;
  json comparisons = json::array();
  for (const PairedComparison& c : r.comparisons) {
    const RowStatistics stat{c.pairs > 0};
    comparisons.push_back({{"arm_a", c.arm_a},
                           {"arm_b", c.arm_b},
                           {"metric", c.metric},
                           {"unit", metric_unit(c.metric)},
                           {"pairs", c.pairs},
                           {"mean_difference", stat(c.mean_difference)},
                           {"difference_ci95", stat.interval(c.difference_ci)},
                           {"win_rate_a", stat(c.win_rate_a)},
                           {"wilcoxon_p", stat(c.wilcoxon_p)},
                           {"rank_biserial", stat(c.rank_biserial)}});
  }
  out["comparisons"] = comparisons;
  json worst = json::array();
  for (const WorstSample& w : r.worst) {
    json draw = json::object();
    for (std::size_t i = 0; i < s.parameters.size() && i < w.draw.size(); ++i) {
      draw[s.parameters[i]] = number_or_null(w.draw[i]);
    }
    worst.push_back({{"arm", w.arm},
                     {"metric", w.metric},
                     {"unit", metric_unit(w.metric)},
                     {"sample", w.sample},
                     {"value", number_or_null(w.value)},
                     {"draw", draw}});
  }
  out["worst"] = worst;
  json sensitivities = json::array();
  for (const Sensitivity& x : r.sensitivities) {
    sensitivities.push_back({{"arm", x.arm},
                             {"metric", x.metric},
                             {"parameter", x.parameter},
                             {"spearman", number_or_null(x.spearman)},
                             {"circular", x.circular}});
  }
  out["sensitivities"] = sensitivities;
  return out.dump(2) + "\n";
}

}  // namespace auvsim::campaign

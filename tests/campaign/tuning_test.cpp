// Tuning (campaign/include/auvsim/campaign/tuning.hpp): an analytic optimum found to the
// tolerance, the same evaluations bit for bit on 1 and 2 threads and after a stop and resume
// at any evaluation, held-out test samples, the objective's statistics and penalties, the
// best gains taken by a scenario, and bad input refused before any run.
#include "auvsim/campaign/tuning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "auvsim/core/error.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/sim/scenario_parameters.hpp"
#include "campaign_test_support.hpp"

namespace auvsim::campaign {
namespace {

namespace fs = std::filesystem;
using testing::source_path;
using testing::TempDir;

/// Where test tunings claim to live: their scenario paths are relative to data/tuning/.
const std::string kTuningPath = source_path("data/tuning/test-tuning.toml");

/// A small real tuning: the BISMC heading's k1 and P on Case 4 over current seeds.
std::string small_tuning(const std::string& optimiser) {
  return R"(name = "small"
scenario = "../scenarios/case4.toml"
[arm]
name = "bismc"
controller = "bismc"
[[variables]]
key = "heading.gains.bismc.k1"
min = 0.5
max = 10
scale = "log"
[[variables]]
key = "heading.gains.bismc.P"
min = 0.5
max = 10
scale = "log"
[training]
samples = 6
seed = 1
[[training.vary]]
parameter = "seed"
distribution = "sequence"
start = 1
[test]
samples = 6
seed = 2
[[test.vary]]
parameter = "seed"
distribution = "sequence"
start = 101
[objective]
[[objective.terms]]
metric = "heading_IAE"
statistic = "mean"
[[objective.terms]]
metric = "heading_IAE"
statistic = "p90"
weight = 0.5
[[objective.penalties]]
metric = "rudder_TV"
statistic = "mean"
limit = 1
weight = 10
[optimiser]
)" + optimiser;
}

void expect_same_evaluations(const std::vector<TuningEvaluation>& a,
                             const std::vector<TuningEvaluation>& b) {
  ASSERT_EQ(a.size(), b.size());
  const auto bits = [](const std::vector<double>& v) {
    std::vector<std::uint64_t> out(v.size());
    if (!v.empty()) std::memcpy(out.data(), v.data(), v.size() * sizeof(double));
    return out;
  };
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("evaluation " + std::to_string(i));
    EXPECT_EQ(a[i].phase, b[i].phase);
    EXPECT_EQ(bits(a[i].x), bits(b[i].x));
    EXPECT_EQ(bits(a[i].z), bits(b[i].z));
    EXPECT_EQ(bits({a[i].objective}), bits({b[i].objective}));
    EXPECT_EQ(bits(a[i].statistics), bits(b[i].statistics));
    EXPECT_EQ(a[i].diverged, b[i].diverged);
    EXPECT_EQ(a[i].same_as, b[i].same_as);
  }
}

/// The first-order loop ẏ = k (r − y) from y = 0 to a step r (r = the sample's drawn
/// initial.psi_deg): IAE = ∫|r − y| dt = r / k over an unbounded time, and the "fin" command
/// u = k (r − y) falls from k r to 0, its total variation k r. With J = mean IAE + w (k r̄)²
/// (a penalty on the mean variation above 0), dJ/dk = −r̄/k² + 2 w r̄² k = 0 gives
/// k* = (2 w r̄)^(−1/3).
std::vector<RunRecord> first_order_loop(const TuningSpec&, const CampaignSpec& conditions,
                                        const std::vector<double>& x, unsigned) {
  std::vector<RunRecord> out(conditions.samples);
  for (std::uint64_t i = 0; i < conditions.samples; ++i) {
    const double r = draw_sample(conditions, i).values.at(0);
    out[i].sample = i;
    out[i].metrics.heading_deg.IAE = r / x[0];
    out[i].metrics.rudder.total_variation_degps = x[0] * r;
  }
  return out;
}

std::string toy_tuning(const std::string& algorithm) {
  return R"(name = "toy"
scenario = "../scenarios/case4.toml"
[arm]
name = "bc"
controller = "bc"
[[variables]]
key = "heading.gains.bc.k1"
min = 0.01
max = 100
scale = "log"
start = 50
[training]
samples = 20
[[training.vary]]
parameter = "initial.psi_deg"
distribution = "uniform"
min = 5
max = 15
[test]
samples = 20
seed = 9
[objective]
[[objective.terms]]
metric = "heading_IAE"
statistic = "mean"
[[objective.penalties]]
metric = "rudder_TV"
statistic = "mean"
limit = 0
weight = 0.01
[optimiser]
xtol = 1e-7
)" + algorithm;
}

TEST(TuningTest, AFirstOrderLoopsGainIsTunedToItsAnalyticOptimum) {
  for (const std::string algorithm :
       {"algorithm = \"sbplx\"\nevaluations = 200\n", "algorithm = \"bobyqa\"\nevaluations = 200\n",
        "algorithm = \"cobyla\"\nevaluations = 200\n",
        "algorithm = \"direct-l\"\nevaluations = 300\n",
        "algorithm = \"crs2\"\nevaluations = 300\npolish = \"sbplx\"\npolish_evaluations = "
        "100\n"}) {
    SCOPED_TRACE(algorithm);
    TempDir dir;
    const TuningSpec spec = load_tuning_from_text(toy_tuning(algorithm), kTuningPath);
    double mean_r = 0;
    for (std::uint64_t i = 0; i < spec.training.samples; ++i) {
      mean_r += draw_sample(spec.training, i).values[0];
    }
    mean_r /= static_cast<double>(spec.training.samples);
    const double k_star = std::cbrt(1 / (2 * 0.01 * mean_r));
    TuneOptions options;
    options.run_samples = first_order_loop;
    const TuningResult result = tune(spec, dir.file("toy.sqlite"), options);
    ASSERT_TRUE(result.finished);
    const double k = result.evaluations.at(result.best).x[0];
    EXPECT_NEAR(k / k_star, 1.0, 1e-3) << "k = " << k << ", k* = " << k_star;
    // Within the budget: the search's and the polish's, and the start and best on test.
    EXPECT_LE(result.evaluations.size(),
              spec.optimiser.evaluations + spec.optimiser.polish_evaluations + 3);
  }
}

TEST(TuningTest, AConstrainedLoopGainStopsAtItsConstraint) {
  // Without a penalty J = r̄/k falls with k; the constraint mean TV = k r̄ ≤ 20 makes the
  // optimum k* = 20 / r̄, on the constraint.
  std::string text = toy_tuning("");
  text.replace(text.find("[[objective.penalties]]"), std::string("[[objective.penalties]]").size(),
               "[[objective.constraints]]");
  text.replace(text.find("limit = 0\nweight = 0.01"),
               std::string("limit = 0\nweight = 0.01").size(), "max = 20");
  for (const std::string algorithm : {"algorithm = \"cobyla\"\nevaluations = 300\n",
                                      "algorithm = \"isres\"\nevaluations = 3000\n"}) {
    SCOPED_TRACE(algorithm);
    TempDir dir;
    const TuningSpec spec = load_tuning_from_text(text + algorithm, kTuningPath);
    double mean_r = 0;
    for (std::uint64_t i = 0; i < spec.training.samples; ++i) {
      mean_r += draw_sample(spec.training, i).values[0];
    }
    mean_r /= static_cast<double>(spec.training.samples);
    TuneOptions options;
    options.run_samples = first_order_loop;
    const TuningResult result = tune(spec, dir.file("c.sqlite"), options);
    const TuningEvaluation& best = result.evaluations.at(result.best);
    // The best feasible point: NLopt's best may sit a hair outside; J ranks every point asked.
    EXPECT_NEAR(best.x[0] * mean_r / 20, 1.0, algorithm.find("isres") ? 2e-2 : 1e-3)
        << "k = " << best.x[0] << ", k* = " << 20 / mean_r;
    // The store's report picks the same best point (it reads the constraints' limits back).
    EXPECT_EQ(outcome_of(read_tuning_store(dir.file("c.sqlite"))).best_train, result.best);
  }
}

TEST(TuningTest, OneAndTwoThreadsGiveTheSameEvaluationsBitForBit) {
  TempDir dir;
  const TuningSpec spec =
      load_tuning_from_text(small_tuning("algorithm = \"bobyqa\"\nevaluations = 8\n"), kTuningPath);
  TuneOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const TuningResult a = tune(spec, dir.file("one.sqlite"), one);
  const TuningResult b = tune(spec, dir.file("two.sqlite"), two);
  ASSERT_TRUE(a.finished && b.finished);
  EXPECT_EQ(a.replayed, 0u);
  expect_same_evaluations(a.evaluations, b.evaluations);
  // And the stored runs, metric by metric.
  const TuningStoreContents sa = read_tuning_store(dir.file("one.sqlite"));
  const TuningStoreContents sb = read_tuning_store(dir.file("two.sqlite"));
  ASSERT_EQ(sa.evaluations.size(), sb.evaluations.size());
  for (std::size_t i = 0; i < sa.evaluations.size(); ++i) {
    ASSERT_EQ(sa.evaluations[i].runs.size(), sb.evaluations[i].runs.size());
    for (std::size_t r = 0; r < sa.evaluations[i].runs.size(); ++r) {
      const std::vector<double> ma = metric_values(sa.evaluations[i].runs[r].metrics);
      const std::vector<double> mb = metric_values(sb.evaluations[i].runs[r].metrics);
      for (std::size_t m = 0; m < ma.size(); ++m) {
        if (std::isnan(ma[m]) && std::isnan(mb[m])) continue;
        EXPECT_EQ(ma[m], mb[m]) << "evaluation " << i << " run " << r << " metric " << m;
      }
    }
  }
  // The best point on test is the stored training best's x, and the start's is the start.
  EXPECT_EQ(a.evaluations.at(*a.best_test).x, a.evaluations.at(a.best).x);
  EXPECT_EQ(a.evaluations.at(*a.start_test).x,
            (std::vector<double>{spec.variables[0].start, spec.variables[1].start}));
}

TEST(TuningTest, AStopAtAnyEvaluationThenResumingGivesTheUninterruptedTuningBitForBit) {
  TempDir dir;
  // A stochastic global search with a polish: the seed, both phases and the tests replayed.
  const TuningSpec spec = load_tuning_from_text(
      small_tuning("algorithm = \"crs2\"\nevaluations = 12\npolish = \"bobyqa\"\n"
                   "polish_evaluations = 6\nseed = 7\n"),
      kTuningPath);
  const TuningResult whole = tune(spec, dir.file("whole.sqlite"), {});
  ASSERT_TRUE(whole.finished);
  const std::size_t n = whole.evaluations.size();
  for (std::size_t stop_after : {std::size_t{1}, std::size_t{5}, n - 3, n - 1}) {
    SCOPED_TRACE("stopped after " + std::to_string(stop_after) + " evaluations");
    const std::string store = dir.file("stopped-" + std::to_string(stop_after) + ".sqlite");
    TuneOptions stopping;
    std::size_t evaluated = 0;
    stopping.progress = [&](const TuningProgress& p) { evaluated = p.evaluation + 1; };
    stopping.stop_requested = [&] { return evaluated >= stop_after; };
    const TuningResult stopped = tune(spec, store, stopping);
    EXPECT_FALSE(stopped.finished);
    EXPECT_EQ(stopped.evaluations.size(), stop_after);
    const TuningResult resumed = tune(spec, store, {});
    ASSERT_TRUE(resumed.finished);
    EXPECT_EQ(resumed.replayed, stop_after);
    expect_same_evaluations(resumed.evaluations, whole.evaluations);
    EXPECT_EQ(resumed.best, whole.best);
  }
  // A finished store replays whole and runs nothing.
  const TuningResult again = tune(spec, dir.file("whole.sqlite"), {});
  EXPECT_EQ(again.replayed, n);
  expect_same_evaluations(again.evaluations, whole.evaluations);
}

TEST(TuningTest, AChangedTuningFileIsRefusedByItsStoreNamingTheLineThatChanged) {
  TempDir dir;
  const std::string text = small_tuning("algorithm = \"bobyqa\"\nevaluations = 3\n");
  tune(load_tuning_from_text(text, kTuningPath), dir.file("s.sqlite"), {});
  std::string changed = text;
  changed.replace(changed.find("evaluations = 3"), 15, "evaluations = 4");
  const TuningSpec other = load_tuning_from_text(changed, kTuningPath);
  try {
    tune(other, dir.file("s.sqlite"), {});
    FAIL() << "a changed tuning was not refused";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("tuning file changed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("was 'evaluations = 3', is now 'evaluations = 4'"),
              std::string::npos)
        << e.what();
  }
  TuneOptions anew;
  anew.start_new = true;
  EXPECT_TRUE(tune(other, dir.file("s.sqlite"), anew).finished);
}

TEST(TuningTest, TestSamplesNeverDrawTheConditionsOfATrainingSample) {
  // The shipped tunings: held-out current seeds.
  for (const auto& entry : fs::directory_iterator(source_path("data/tuning"))) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    const TuningSpec spec = load_tuning(entry.path().string());
    EXPECT_FALSE(first_overlap(spec.training, spec.test));
    std::set<double> training;
    for (std::uint64_t i = 0; i < spec.training.samples; ++i) {
      for (double v : draw_sample(spec.training, i).values) training.insert(v);
    }
    for (std::uint64_t i = 0; i < spec.test.samples; ++i) {
      for (double v : draw_sample(spec.test, i).values) EXPECT_FALSE(training.contains(v));
    }
  }
  // Continuous draws with another seed never coincide; a sequence with the training's start
  // does, and is refused.
  const TuningSpec toy =
      load_tuning_from_text(toy_tuning("evaluations = 1\nalgorithm = \"sbplx\"\n"), kTuningPath);
  EXPECT_FALSE(first_overlap(toy.training, toy.test));
  std::string text = small_tuning("algorithm = \"bobyqa\"\nevaluations = 3\n");
  text.replace(text.find("start = 101"), 11, "start = 4");
  try {
    load_tuning_from_text(text, kTuningPath);
    FAIL() << "overlapping test samples were not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "test");
    EXPECT_NE(std::string(e.what()).find("test sample 0 draws the conditions of training sample 3"),
              std::string::npos)
        << e.what();
  }
}

TEST(TuningTest, TheObjectiveIsItsStatisticsPenaltiesAndTheShareOfDivergedRuns) {
  Objective objective;
  objective.terms = {{"heading_IAE", *Statistic::parse("mean"), 1},
                     {"heading_IAE", *Statistic::parse("p50"), 2},
                     {"heading_IAE", *Statistic::parse("worst"), 0.5}};
  objective.penalties = {{"rudder_TV", *Statistic::parse("best"), 1, 3}};
  objective.divergence_penalty = 100;
  std::vector<RunRecord> runs(5);
  const double iae[] = {4, 1, 3, 2, 1000};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].sample = i;
    runs[i].metrics.heading_deg.IAE = iae[i];
    runs[i].metrics.rudder.total_variation_degps = 2 + static_cast<double>(i);
  }
  runs[4].status = RunStatus::diverged;  // its metrics count for nothing
  const Score score = score_runs(objective, runs);
  // Finished: IAE 4, 1, 3, 2 → mean 2.5, median 2.5, worst 4; best TV 2, 1 above the limit.
  EXPECT_DOUBLE_EQ(score.statistics[0], 2.5);
  EXPECT_DOUBLE_EQ(score.statistics[1], 2.5);
  EXPECT_DOUBLE_EQ(score.statistics[2], 4);
  EXPECT_DOUBLE_EQ(score.statistics[3], 2);
  EXPECT_EQ(score.diverged, 1u);
  EXPECT_DOUBLE_EQ(score.objective, 2.5 + 2 * 2.5 + 0.5 * 4 + 3 * 1 * 1 + 100 * 1.0 / 5);
  // No finished run: the divergence penalty alone, the statistics NaN.
  for (RunRecord& r : runs) r.status = RunStatus::failed;
  const Score none = score_runs(objective, runs);
  EXPECT_EQ(none.objective, 100);
  EXPECT_TRUE(std::isnan(none.statistics[0]));
  // A statistic with no value among finished runs (std of one value) is penalised, never 0.
  Objective spread;
  spread.terms = {{"heading_IAE", *Statistic::parse("std"), 1}};
  spread.divergence_penalty = 100;
  std::vector<RunRecord> one(1);
  one[0].metrics.heading_deg.IAE = 3;
  const Score alone = score_runs(spread, one);
  EXPECT_TRUE(std::isnan(alone.statistics[0]));
  EXPECT_EQ(alone.objective, 100);
  // Percentiles interpolate between ranks as the campaign report's do.
  EXPECT_DOUBLE_EQ(Statistic::parse("p25")->of_sorted({0, 10, 20, 30, 40}), 10);
  EXPECT_DOUBLE_EQ(Statistic::parse("p90")->of_sorted({0, 10}), 9);
  EXPECT_DOUBLE_EQ(Statistic::parse("std")->of_sorted({1, 3}), std::sqrt(2.0));
  EXPECT_FALSE(Statistic::parse("p100"));
  EXPECT_FALSE(Statistic::parse("p"));
  EXPECT_FALSE(Statistic::parse("average"));
}

TEST(TuningTest, TheBestGainsFragmentIsTakenByAScenarioUnchanged) {
  const TuningSpec spec =
      load_tuning_from_text(small_tuning("algorithm = \"bobyqa\"\nevaluations = 3\n"), kTuningPath);
  const std::vector<double> x{1.2345678901234567, 3.0};
  const std::string fragment = best_gains_toml(spec, x);
  std::ifstream in(source_path("data/scenarios/case4.toml"));
  const std::string scenario((std::istreambuf_iterator<char>(in)), {});
  const Scenario s =
      load_scenario_from_text(scenario + "\n" + fragment, source_path("data/scenarios/x.toml"));
  EXPECT_EQ(get_scenario_parameter(s, "heading.gains.bismc.k1"), x[0]);
  EXPECT_EQ(get_scenario_parameter(s, "heading.gains.bismc.P"), x[1]);
}

struct BadTuning {
  std::string from, to;  ///< replace `from` in the small tuning by `to`
  std::string key;       ///< the key the error names
  std::string words;     ///< and what it says
};

TEST(TuningTest, BadInputIsRefusedBeforeAnyRunWithFileLineKeyAndWhatIsValid) {
  const std::string good = small_tuning("algorithm = \"bobyqa\"\nevaluations = 3\n");
  const std::vector<BadTuning> cases{
      {"name = \"small\"", "name = \"small\"\ntranining = 1", "tranining",
       "did you mean 'training'"},
      {"heading.gains.bismc.k1", "heading.gains.bismc.kk1", "variables[0].key",
       "did you mean 'heading.gains.bismc.k1'"},
      {"min = 0.5\nmax = 10", "min = 10\nmax = 10", "variables[0].max", "must be greater than min"},
      {"min = 0.5\nmax = 10\nscale = \"log\"", "min = -1\nmax = 10\nscale = \"log\"",
       "variables[0].min", "must be > 0 for scale = \"log\""},
      {"min = 0.5\nmax = 10\nscale = \"log\"", "min = 0.5\nmax = 10\nscale = \"log\"\nstart = 20",
       "variables[0].start", "must be within [0.5, 10]"},
      {"min = 0.5\nmax = 10\nscale = \"log\"", "min = -1\nmax = 10\nscale = \"linear\"",
       "variables[0].min", "must be a finite number > 0"},
      {"scale = \"log\"", "scale = \"logarithmic\"", "variables[0].scale", "linear, log"},
      {"algorithm = \"bobyqa\"", "algorithm = \"bobyqua\"", "optimiser.algorithm",
       "did you mean 'bobyqa'"},
      {"evaluations = 3", "evaluations = 0", "optimiser.evaluations", "must be an integer ≥ 1"},
      {"metric = \"rudder_TV\"", "metric = \"rudder_tv\"", "objective.penalties[0].metric",
       "did you mean 'rudder_TV'"},
      {"metric = \"rudder_TV\"", "metric = \"path_cross_track_RMS\"",
       "objective.penalties[0].metric", "follows no path"},
      {"samples = 6\nseed = 1", "samples = 0\nseed = 1", "training.samples",
       "must be an integer ≥ 1"},
      {"heading.gains.bismc.P", "heading.gains.smc.P", "variables[1].key",
       "is a gain of smc, but the arm's heading controller is bismc"},
      {"heading.gains.bismc.P", "heading.controller", "variables[1].key", "is a choice"},
      {"[test]",
       "[[training.vary]]\nparameter = \"heading.gains.bismc.P\"\nmin = 1\nmax = 2\n[test]",
       "variables[1].key", "varied by the training conditions"},
      {"[optimiser]\n", "[optimiser]\npolish = \"sbplx\"\npolish_evaluations = 3\n",
       "optimiser.polish", "is local"},
      {"[optimiser]\n",
       "[[objective.constraints]]\nmetric = \"rudder_TV\"\nstatistic = \"mean\"\nmax = 2\n"
       "[optimiser]\n",
       "objective.constraints", "'bobyqa' takes no constraints"},
      {"statistic = \"p90\"", "statistic = \"p900\"", "objective.terms[1].statistic",
       "a percentile p<q> with 0 < q < 100"},
      {"[objective]\n[[objective.terms]]\nmetric = \"heading_IAE\"\nstatistic = \"mean\"\n"
       "[[objective.terms]]\nmetric = \"heading_IAE\"\nstatistic = \"p90\"\nweight = 0.5\n",
       "[objective]\n", "objective.terms", "at least one term"},
      {"evaluations = 3", "", "optimiser.evaluations", "missing: give an integer ≥ 1"},
      {"algorithm = \"bobyqa\"", "algorithm = \"bobyqa\"\ninitial_step = 0.6",
       "optimiser.initial_step", "at most 0.5 with bobyqa"},
      {"statistic = \"p90\"\nweight = 0.5", "statistic = \"mean\"\nweight = 0.5", "objective",
       "'mean(heading_IAE)' is in the objective twice"},
  };
  // An error in the training's variations as [test] inherits them (a seed sequence that fits
  // the 6 training samples but not 100 test samples) names the training's key.
  {
    std::string text = good;
    const std::string test_block =
        "[test]\nsamples = 6\nseed = 2\n[[test.vary]]\nparameter = \"seed\"\n"
        "distribution = \"sequence\"\nstart = 101\n";
    ASSERT_NE(text.find(test_block), std::string::npos);
    text.replace(text.find(test_block), test_block.size(), "[test]\nsamples = 100\nseed = 2\n");
    text.replace(text.find("start = 1\n"), 10, "start = 1\nstep = 100000000000000\n");
    try {
      load_tuning_from_text(text, kTuningPath);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_TRUE(e.key().starts_with("training.vary[0]")) << e.what();
      EXPECT_NE(std::string(e.what()).find("as [test] draws it"), std::string::npos) << e.what();
      EXPECT_GT(e.line(), 0);
    }
  }
  for (const BadTuning& c : cases) {
    SCOPED_TRACE(c.to);
    std::string text = good;
    const std::size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    try {
      load_tuning_from_text(text, kTuningPath);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_EQ(e.file(), kTuningPath);
      EXPECT_GT(e.line(), 0) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.words), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace auvsim::campaign

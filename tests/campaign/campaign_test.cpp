// Campaigns: counter-based draws, distributions, the campaign file's bad input, model error on
// the plant only, and the store (threads, resuming, refusing another campaign).
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>

#include "auvsim/campaign/campaign_file.hpp"
#include "auvsim/campaign/report.hpp"
#include "auvsim/campaign/store.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/sim/scenario_parameters.hpp"
#include "campaign_test_support.hpp"

namespace auvsim::campaign {
namespace {

namespace fs = std::filesystem;
using testing::source_path;
using testing::TempDir;

Distribution of(DistributionKind kind) {
  Distribution d;
  d.kind = kind;
  return d;
}

TEST(CounterRandom, EachNumberIsAPureFunctionOfItsKey) {
  CounterRandom a(1, 5, 2), b(1, 5, 2);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(a.next(), b.next());
  EXPECT_EQ(CounterRandom(1, 5, 2).word(7), a.word(7));
  std::set<std::uint64_t> firsts;
  for (std::uint64_t seed : {1u, 2u}) {
    for (std::uint64_t sample : {0u, 1u, 2u}) {
      for (std::uint64_t stream : {0u, 1u})
        firsts.insert(CounterRandom(seed, sample, stream).word(0));
    }
  }
  EXPECT_EQ(firsts.size(), 12u);  // no two keys share a first number
}

TEST(CounterRandom, UniformAndNormalHaveTheirMoments) {
  constexpr int kCount = 200'000;
  double sum = 0, sum2 = 0, nsum = 0, nsum2 = 0;
  for (int i = 0; i < kCount; ++i) {
    CounterRandom r(42, static_cast<std::uint64_t>(i),
                    0);  // one number per key, as campaigns use it
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    const double n = r.normal();
    nsum += n;
    nsum2 += n * n;
  }
  const double mean = sum / kCount, var = sum2 / kCount - mean * mean;
  // 5 standard errors: σ/√n for the means.
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12 / kCount));
  EXPECT_NEAR(var, 1.0 / 12, 5 * std::sqrt((1.0 / 80 - 1.0 / 144) / kCount));
  EXPECT_NEAR(nsum / kCount, 0.0, 5 / std::sqrt(kCount));
  EXPECT_NEAR(nsum2 / kCount, 1.0, 5 * std::sqrt(2.0 / kCount));
}

TEST(Distribution, DrawsStayInsideTheirLaws) {
  Distribution uniform = of(DistributionKind::uniform);
  uniform.min = -2;
  uniform.max = 3;
  Distribution truncated = of(DistributionKind::normal);
  truncated.mean = 1;
  truncated.std = 0.5;
  truncated.min = 0.9;
  truncated.max = 1.3;
  Distribution log = of(DistributionKind::log_uniform);
  log.min = 0.01;
  log.max = 10;
  double log_sum = 0;
  for (std::uint64_t i = 0; i < 20'000; ++i) {
    CounterRandom r(3, i, 0);
    const double u = uniform.draw(r, i);
    ASSERT_TRUE(u >= -2 && u < 3) << u;
    const double t = truncated.draw(r, i);
    ASSERT_TRUE(t >= 0.9 && t <= 1.3) << t;
    const double l = log.draw(r, i);
    ASSERT_TRUE(l >= 0.01 && l < 10) << l;
    log_sum += std::log10(l);
  }
  EXPECT_NEAR(log_sum / 20'000, -0.5, 0.03);  // log10 uniform on [−2, 1]

  Distribution choice = of(DistributionKind::choice);
  choice.values = {1, 2, 3};
  choice.weights = {1, 0, 3};
  int counts[4] = {0, 0, 0, 0};
  for (std::uint64_t i = 0; i < 8'000; ++i) {
    CounterRandom r(9, i, 1);
    ++counts[static_cast<int>(choice.draw(r, i))];
  }
  EXPECT_EQ(counts[2], 0);
  EXPECT_NEAR(counts[3] / 8000.0, 0.75, 0.03);

  Distribution list = of(DistributionKind::list);
  list.values = {5, 6};
  Distribution sequence = of(DistributionKind::sequence);
  sequence.start = 10;
  sequence.step = 2;
  CounterRandom r(1, 0, 0);
  EXPECT_EQ(list.draw(r, 3), 6);
  EXPECT_EQ(sequence.draw(r, 4), 18);
}

TEST(Distribution, ImpossibleParametersAreRefused) {
  const auto refused = [](Distribution d, const std::string& key) {
    const auto error = d.validate();
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->key, key) << error->message;
  };
  Distribution d = of(DistributionKind::normal);
  d.std = -1;
  refused(d, "std");
  d = of(DistributionKind::uniform);
  d.min = 2;
  d.max = 1;
  refused(d, "max");
  d = of(DistributionKind::log_uniform);
  d.min = 0;
  d.max = 1;
  refused(d, "min");
  d = of(DistributionKind::choice);
  d.values = {1, 2};
  d.weights = {1};
  refused(d, "weights");
  d = of(DistributionKind::normal);
  d.mean = 0;
  d.std = 0.1;
  d.min = 5;
  d.max = 6;
  refused(d, "min");  // the truncation holds almost nothing
  d = of(DistributionKind::list);
  refused(d, "values");
}

/// Writes a campaign file in `dir` whose base is the shipped Case 4, with `body` appended.
std::string campaign_file(const TempDir& dir, const std::string& body, const std::string& head = "",
                          const std::string& samples = "4") {
  const std::string path = dir.file("campaign.toml");
  std::ofstream(path) << "name = \"test\"\nscenario = \""
                      << source_path("data/scenarios/case4.toml") << "\"\nsamples = " << samples
                      << "\n"
                      << head << "\n[[arms]]\nname = \"bismc\"\ncontroller = \"bismc\"\n"
                      << body;
  return path;
}

void expect_input_error(const std::string& path, const std::string& key, int line,
                        const std::string& words) {
  try {
    load_campaign(path);
    FAIL() << "no error for key " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(CampaignFile, BadInputNamesFileLineAndKey) {
  TempDir dir;
  expect_input_error(campaign_file(dir, "", "sampels = 3"), "sampels", 4, "samples");
  expect_input_error(campaign_file(dir,
                                   "[[vary]]\nparameter = \"current.sped_mps\"\ndistribution = "
                                   "\"uniform\"\nmin = 0\nmax = 1\n"),
                     "vary[0].parameter", 9, "current.speed_mps");
  expect_input_error(campaign_file(dir,
                                   "[[vary]]\nparameter = \"current.speed_mps\"\ndistribution = "
                                   "\"normal\"\nmean = 0.3\nstd = -0.1\n"),
                     "vary[0].std", 12, "≥ 0");
  expect_input_error(campaign_file(dir,
                                   "[[vary]]\nparameter = \"current.speed_mps\"\n"
                                   "distribution = \"gauss\"\n"),
                     "vary[0].distribution", 10, "normal");
  expect_input_error(campaign_file(dir, "[[arms]]\nname = \"bismc\"\ncontroller = \"smc\"\n"),
                     "arms[1].name", 0, "two arms");
  expect_input_error(campaign_file(dir, "[arms.depth.gains.bismc]\ninner_k1 = -1\n"),
                     "arms[0].depth.gains.bismc.inner_k1", 9, "> 0");
  expect_input_error(campaign_file(dir, "", "", "0"), "samples", 3, "≥ 1");
}

TEST(CampaignFile, AVariationScalesOrOffsetsItsParameter) {
  // mode = "scale" on a vehicle key is the model error of the coefficient's own _scale entry,
  // bit for bit, the autopilot keeping the nominal; "offset" adds to the arm's gain.
  const TempDir dir;
  const auto vary = [](const char* parameter, const char* mode, const char* value) {
    return std::string("[[vary]]\nparameter = \"") + parameter + "\"\n" +
           (mode[0] != 0 ? std::string("mode = \"") + mode + "\"\n" : "") +
           "distribution = \"list\"\nvalues = [" + value + "]\n";
  };
  const CampaignSpec by_mode =
      load_campaign(campaign_file(dir, vary("vehicle.hydro.M_uw", "scale", "1.3") +
                                           vary("heading.gains.bismc.k1", "offset", "0.25")));
  const Scenario a = sample_scenario(by_mode, draw_sample(by_mode, 0), 0);
  const CampaignSpec by_name =
      load_campaign(campaign_file(dir, vary("vehicle.hydro.M_uw_scale", "", "1.3")));
  const Scenario b = sample_scenario(by_name, draw_sample(by_name, 0), 0);
  EXPECT_EQ(a.vehicle.hydro.M_uw, b.vehicle.hydro.M_uw);
  EXPECT_NE(a.vehicle.hydro.M_uw, by_mode.base.vehicle.hydro.M_uw);
  ASSERT_TRUE(a.autopilot_vehicle.has_value());
  EXPECT_EQ(a.autopilot_vehicle->hydro.M_uw, by_mode.base.vehicle.hydro.M_uw);
  EXPECT_EQ(a.heading.gains.of<control::BismcHeadingGains>().k1,
            by_mode.arms[0].heading_gains.of<control::BismcHeadingGains>().k1 + 0.25);
  // A seed is drawn whole (it went through a cast once; the registry refuses a fraction).
  expect_input_error(campaign_file(dir,
                                   "[[vary]]\nparameter = \"seed\"\ndistribution = "
                                   "\"uniform\"\nmin = 0\nmax = 9\n"),
                     "vary[0].distribution", 0, "whole number");
  // A scale of its own has nothing to scale; a mode that is not one is refused by name.
  expect_input_error(campaign_file(dir, vary("vehicle.mass_scale", "scale", "1.1")), "vary[0].mode",
                     0, "set");
  expect_input_error(campaign_file(dir, vary("current.speed_mps", "multiply", "1.1")),
                     "vary[0].mode", 0, "offset");
}

TEST(CampaignFile, AnArmsHeadingGainsAreHeadingGains) {
  // An arm's [arms.heading.gains.<family>] is read with the heading table (it was once read
  // with the depth one, as the axis name is "arms[0].heading" there).
  const TempDir dir;
  const CampaignSpec spec =
      load_campaign(campaign_file(dir, "[arms.heading.gains.bismc]\nk1 = 3.5\ntau = 0.05\n"));
  EXPECT_EQ(spec.arms[0].heading_gains.of<control::BismcHeadingGains>().k1, 3.5);
  EXPECT_EQ(spec.arms[0].heading_gains.of<control::BismcHeadingGains>().tau, 0.05);
  expect_input_error(campaign_file(dir, "[arms.heading.gains.bismc]\ninner_k1 = 1\n"),
                     "arms[0].heading.gains.bismc.inner_k1", 9, "unknown gain");
}

TEST(CampaignFile, ShippedCampaignsLoad) {
  for (const char* name : {"case4-seeds", "currents", "model-error", "remus100-currents"}) {
    SCOPED_TRACE(name);
    const CampaignSpec spec = load_campaign(source_path("data/campaigns/") + name + ".toml");
    EXPECT_FALSE(spec.validate().has_value());
    EXPECT_EQ(spec.arms.size(), 3u);
  }
}

TEST(Campaign, ADrawDependsOnlyOnItsSample) {
  const CampaignSpec spec = load_campaign(source_path("data/campaigns/currents.toml"));
  const SampleDraw alone = draw_sample(spec, 17);
  for (std::uint64_t i = 0; i < 17; ++i) draw_sample(spec, i);
  EXPECT_EQ(draw_sample(spec, 17).values, alone.values);
  EXPECT_NE(draw_sample(spec, 18).values, alone.values);
}

TEST(Campaign, ModelErrorChangesThePlantNotTheAutopilot) {
  const CampaignSpec spec = load_campaign(source_path("data/campaigns/model-error.toml"));
  const SampleDraw draw = draw_sample(spec, 3);
  const Scenario s = sample_scenario(spec, draw, 0);
  ASSERT_TRUE(s.autopilot_vehicle.has_value());
  EXPECT_EQ(s.autopilot_vehicle->hydro.X_uu, spec.base.vehicle.hydro.X_uu);
  EXPECT_EQ(s.vehicle.hydro.X_uu, spec.base.vehicle.hydro.X_uu * draw.values[0]);
  EXPECT_EQ(s.vehicle.hydro.M_uw, spec.base.vehicle.hydro.M_uw * draw.values[1]);
  EXPECT_EQ(s.vehicle.body.mass_kg, spec.base.vehicle.body.mass_kg * draw.values[4]);
  EXPECT_NEAR(s.sensors.heading_bias_rad, draw.values[6] * std::numbers::pi / 180, 1e-15);
  EXPECT_EQ(s.sensors.depth_white_m, draw.values[8]);
  EXPECT_EQ(s.heading.type, ControllerType::bc);
}

/// A short version of a shipped campaign (40 s runs) so that stores fill quickly.
CampaignSpec short_campaign(const std::string& name, std::uint64_t samples) {
  CampaignSpec spec = load_campaign(source_path("data/campaigns/") + name + ".toml");
  spec.samples = samples;
  spec.base.timing.duration_s = 40;
  spec.base.metrics.heading_end_s = 40;
  spec.base.metrics.depth_end_s = 40;
  return spec;
}

TEST(CampaignSpec, AnyNumberOfTheScenarioCanBeVariedByItsKeyAndAGainNoArmRunsIsRefused) {
  CampaignSpec spec = short_campaign("currents", 3);  // arms bc, smc, bismc
  Variation gain;
  gain.parameter = "heading.gains.bismc.k1";
  gain.distribution.min = 1.0;
  gain.distribution.max = 3.0;
  Variation prefilter;
  prefilter.parameter = "heading.reference.prefilter_time_constant_s";
  prefilter.distribution.min = 0.5;
  prefilter.distribution.max = 4.0;
  spec.variations.push_back(gain);
  spec.variations.push_back(prefilter);
  ASSERT_FALSE(spec.validate()) << spec.validate()->key << ": " << spec.validate()->message;
  const CampaignParameter* k1 = find_campaign_parameter("heading.gains.bismc.k1");
  ASSERT_NE(k1, nullptr);
  EXPECT_EQ(k1->unit, find_scenario_parameter("heading.gains.bismc.k1")->unit);

  const SampleDraw draw = draw_sample(spec, 1);
  const std::size_t bismc_arm = 2;
  const Scenario s = sample_scenario(spec, draw, bismc_arm);
  const std::size_t k = spec.variations.size() - 2;
  EXPECT_EQ(s.heading.gains.of<control::BismcHeadingGains>().k1,
            draw.values[k]);  // the drawn gain, not the arm's
  EXPECT_EQ(s.guidance.heading_prefilter.time_constant_s, draw.values[k + 1]);
  EXPECT_EQ(s.heading.type, ControllerType::bismc);
  // The drawn gain is the one that runs: with the arm's own k1 back, the heading differs.
  Scenario arm_gain = s;
  set_scenario_parameter(arm_gain, "heading.gains.bismc.k1",
                         spec.arms[bismc_arm].heading_gains.of<control::BismcHeadingGains>().k1);
  ASSERT_NE(arm_gain.heading.gains.of<control::BismcHeadingGains>().k1,
            s.heading.gains.of<control::BismcHeadingGains>().k1);
  EXPECT_NE(simulate(s).metrics.heading_deg.IAE, simulate(arm_gain).metrics.heading_deg.IAE);

  // No arm runs BISMC on the heading axis: its gain would be drawn for nothing.
  spec.arms.pop_back();
  const auto error = spec.validate();
  ASSERT_TRUE(error);
  EXPECT_NE(error->message.find("no arm runs there"), std::string::npos) << error->message;
  // Choices and the vehicle's own keys are not campaign parameters (the arms choose the
  // controllers; model errors have their own parameters).
  EXPECT_EQ(find_campaign_parameter("heading.controller"), nullptr);
  EXPECT_EQ(find_campaign_parameter("vehicle.hydro.N_r"), nullptr);
}

std::vector<StoredRun> run_into(const std::string& store, const CampaignSpec& spec,
                                unsigned threads, std::size_t stop_after = 0,
                                bool lockstep = true) {
  {
    CampaignStore s(store, spec, false, "test");
    s.batch_size = 5;
    CampaignRunOptions options;
    options.threads = threads;
    options.lockstep = lockstep;
    std::size_t seen = 0;
    struct Counting final : CampaignSink {
      CampaignStore& store;
      std::size_t& seen;
      Counting(CampaignStore& s, std::size_t& n) : store(s), seen(n) {}
      void on_result(const SampleDraw& d, const RunRecord& r) override {
        store.on_result(d, r);
        ++seen;
      }
    } counting(s, seen);
    if (stop_after > 0) options.stop_requested = [&] { return seen >= stop_after; };
    run_campaign(spec, s.missing_runs(), options, counting);
    s.finish();
  }
  return CampaignStore::read_runs(store);
}

void expect_same_runs(const std::vector<StoredRun>& a, const std::vector<StoredRun>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].sample, b[i].sample);
    EXPECT_EQ(a[i].arm, b[i].arm);
    EXPECT_EQ(a[i].status, b[i].status);
    ASSERT_EQ(a[i].metrics.size(), b[i].metrics.size());
    for (std::size_t k = 0; k < a[i].metrics.size(); ++k) {
      // Bit for bit (NaN for a metric of a run that did not finish).
      EXPECT_TRUE(a[i].metrics[k] == b[i].metrics[k] ||
                  (std::isnan(a[i].metrics[k]) && std::isnan(b[i].metrics[k])))
          << "sample " << a[i].sample << " arm " << a[i].arm << " metric " << k;
    }
  }
}

TEST(CampaignStore, RunsInLockstepStoreTheBitsOfRunsOneAtATime) {
  // 33 runs: blocks of 8 and a last one of 1. Under model errors every sample has its own
  // plant, so a block mixes runs in lanes with runs taken alone (sim/lockstep.hpp).
  TempDir dir;
  for (const char* name : {"currents", "model-error"}) {
    const CampaignSpec spec = short_campaign(name, 11);
    const auto alone = run_into(dir.file(std::string(name) + "-alone.sqlite"), spec, 2, 0, false);
    const auto lockstep = run_into(dir.file(std::string(name) + "-lanes.sqlite"), spec, 2);
    EXPECT_EQ(alone.size(), 33u);
    expect_same_runs(alone, lockstep);
  }
}

TEST(CampaignRuns, ABlockRecordsEveryRunAsRunOneDoes) {
  // One block of 8 with an invalid draw (a current of 99 m/s: failed) and, under a thousand
  // times the thrust, runs that diverge past 20 m/s in the lanes.
  CampaignSpec spec = short_campaign("currents", 4);
  spec.base.vehicle.thruster.thrust_coefficient_N_per_rpm2 *= 1e3;
  spec.base.vehicle.thruster.max_rpm = 1e5;
  spec.base.propeller_rpm = 1e4;
  ASSERT_EQ(spec.variations[0].parameter, "current.speed_mps");
  std::vector<SampleDraw> draws;
  std::vector<std::size_t> arms;
  for (std::uint64_t i = 0; i < 4; ++i) {
    for (std::size_t arm : {0u, 2u}) {
      draws.push_back(draw_sample(spec, i));
      arms.push_back(arm);
    }
  }
  draws[3].values[0] = 99;
  const std::vector<RunRecord> block = run_block(spec, draws, arms);
  ASSERT_EQ(block.size(), draws.size());
  std::set<RunStatus> seen;
  for (std::size_t i = 0; i < draws.size(); ++i) {
    const RunRecord alone = run_one(spec, draws[i], arms[i]);
    const RunRecord& r = block[i];
    seen.insert(r.status);
    EXPECT_EQ(r.sample, alone.sample);
    EXPECT_EQ(r.arm, alone.arm);
    EXPECT_EQ(r.status, alone.status) << i;
    EXPECT_EQ(r.message, alone.message) << i;
    EXPECT_EQ(r.error_variable, alone.error_variable) << i;
    EXPECT_TRUE(r.error_time_s == alone.error_time_s ||
                (std::isnan(r.error_time_s) && std::isnan(alone.error_time_s)))
        << i;
  }
  EXPECT_EQ(block[3].status, RunStatus::failed);
  EXPECT_TRUE(seen.count(RunStatus::diverged)) << "no run diverged: the test tests nothing";
  EXPECT_THROW(run_block(spec, draws, std::vector<std::size_t>{0}), std::invalid_argument);
}

TEST(CampaignStore, OneAndTwoThreadsStoreTheSameBits) {
  TempDir dir;
  const CampaignSpec spec = short_campaign("currents", 6);
  const auto one = run_into(dir.file("one.sqlite"), spec, 1);
  const auto two = run_into(dir.file("two.sqlite"), spec, 2);
  EXPECT_EQ(one.size(), 18u);
  expect_same_runs(one, two);
}

TEST(CampaignStore, ASixDofPlantRunsItsSamplesAsARunOfItsOwn) {
  // remus100-currents: the base scenario names REMUS-100, so every run is on that plant (the
  // sample's scenario holds it) with the sample's current; one and two threads store the same bits,
  // and a stored run equals the sample's scenario run on its own.
  TempDir dir;
  const CampaignSpec spec = short_campaign("remus100-currents", 4);
  ASSERT_TRUE(spec.base.six_dof_plant.has_value());
  const auto one = run_into(dir.file("one.sqlite"), spec, 1);
  const auto two = run_into(dir.file("two.sqlite"), spec, 2);
  EXPECT_EQ(one.size(), 12u);
  expect_same_runs(one, two);
  const Scenario sample = sample_scenario(spec, draw_sample(spec, 2), 1);
  SimulationOptions metrics_only;
  metrics_only.keep_trace = false;
  const std::vector<double> alone = metric_values(simulate(sample, metrics_only).metrics);
  Scenario on_sprite = sample;  // the 5-DOF view as the plant
  on_sprite.six_dof_plant.reset();
  const std::vector<double> sprite = metric_values(simulate(on_sprite, metrics_only).metrics);
  std::vector<std::string> columns;
  for (const StoredRun& r : CampaignStore::read_runs(dir.file("one.sqlite"), &columns)) {
    if (r.sample != 2 || r.arm != "smc") continue;
    const auto& names = metric_names();
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const auto i = static_cast<std::size_t>(std::find(names.begin(), names.end(), columns[k]) -
                                              names.begin());
      ASSERT_LT(i, alone.size());
      EXPECT_EQ(r.metrics[k], alone[i]) << columns[k];
    }
  }
  EXPECT_NE(alone, sprite) << "the 5-DOF view run as a plant is another run";
  // The plant's model is not varied (yet): a vehicle.* variation is refused, saying why.
  TempDir other;
  const std::string path = other.file("campaign.toml");
  std::ofstream(path) << "name = \"test\"\nscenario = \""
                      << source_path("data/scenarios/remus100/case2.toml")
                      << "\"\nsamples = 2\n\n[[arms]]\nname = \"bc\"\ncontroller = \"bc\"\n"
                         "[[vary]]\nparameter = \"vehicle.mass_scale\"\ndistribution = "
                         "\"uniform\"\nmin = 0.98\nmax = 1.02\n";
  expect_input_error(path, "vary[0].parameter", 9, "6-DOF");
}

TEST(CampaignStore, AStoppedCampaignResumesToTheSameResults) {
  TempDir dir;
  // 60 runs: a stop after 4 lets the blocks in flight (kPlantLanes runs per thread) finish.
  const CampaignSpec spec = short_campaign("model-error", 20);
  const auto whole = run_into(dir.file("whole.sqlite"), spec, 2);
  const std::string store = dir.file("resumed.sqlite");
  const auto part = run_into(store, spec, 2, 4);
  EXPECT_GE(part.size(), 4u);
  EXPECT_LT(part.size(), 60u);
  const auto resumed = run_into(store, spec, 1);
  expect_same_runs(whole, resumed);
}

TEST(CampaignStore, RefusesAnotherCampaignAndFilesThatAreNotStores) {
  TempDir dir;
  const std::string store = dir.file("s.sqlite");
  CampaignSpec spec = short_campaign("currents", 1);
  run_into(store, spec, 1);
  CampaignSpec other = spec;
  other.fingerprint_text += "\n# edited";
  try {
    CampaignStore s(store, other, false, "test");
    FAIL() << "a changed campaign was accepted";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("--new"), std::string::npos) << e.what();
  }
  CampaignStore anew(store, other, true, "test");
  EXPECT_EQ(anew.missing_runs().size(), 3u);

  const std::string text = dir.file("notes.txt");
  std::ofstream(text) << "not a database, just some notes that are long enough to read\n";
  EXPECT_THROW(CampaignStore(text, spec, false, "test"), StoreError);
  const std::string foreign = dir.file("foreign.sqlite");
  sqlite3* db = nullptr;
  sqlite3_open(foreign.c_str(), &db);
  sqlite3_exec(db, "CREATE TABLE t (x)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  try {
    CampaignStore s(foreign, spec, false, "test");
    FAIL() << "a foreign database was accepted";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("not an auvsim campaign store"), std::string::npos);
  }
}

}  // namespace
}  // namespace auvsim::campaign

namespace auvsim::campaign {
namespace {

/// A store of two arms and one metric over n samples, made in memory.
StoreContents two_arms(const std::vector<double>& a, const std::vector<double>& b) {
  StoreContents s;
  s.name = "stats";
  s.samples = a.size();
  s.arms = {"a", "b"};
  s.metrics = {"heading_IAE"};
  s.parameters = {"p"};
  for (std::size_t i = 0; i < a.size(); ++i) s.draws.push_back({static_cast<double>(i)});
  s.values.assign(2, {});
  s.status.assign(2, {});
  for (std::size_t i = 0; i < a.size(); ++i) {
    s.values[0].push_back({a[i]});
    s.values[1].push_back({b[i]});
    s.status[0].push_back(std::isfinite(a[i]) ? "ok" : "diverged");
    s.status[1].push_back(std::isfinite(b[i]) ? "ok" : "diverged");
  }
  return s;
}

TEST(CampaignReport, PairedStatisticsOnKnownData) {
  // a better than b on all 10 samples, by 1 … 10: W₊ = 55 of 55, so r = +1, and the normal
  // approximation gives z = (55 − 27.5 − 0.5)/√96.25 = 2.752, p = 0.00592.
  std::vector<double> a, b;
  for (int i = 1; i <= 10; ++i) {
    a.push_back(10.0 + i);
    b.push_back(10.0 + 2 * i);
  }
  const CampaignReport r = analyse(two_arms(a, b), 500);
  ASSERT_EQ(r.comparisons.size(), 1u);
  const PairedComparison& c = r.comparisons[0];
  EXPECT_EQ(c.pairs, 10u);
  EXPECT_DOUBLE_EQ(c.mean_difference, -5.5);
  EXPECT_DOUBLE_EQ(c.win_rate_a, 1.0);
  EXPECT_DOUBLE_EQ(c.rank_biserial, 1.0);
  EXPECT_NEAR(c.wilcoxon_p, 0.00592, 1e-4);
  EXPECT_LT(c.difference_ci.low, -5.5);
  EXPECT_GT(c.difference_ci.high, -5.5);
  // The metric grows with the parameter (the sample index): Spearman +1.
  for (const Sensitivity& s : r.sensitivities) EXPECT_NEAR(s.spearman, 1.0, 1e-12);
  // Quantiles and the summary.
  const MetricSummary& sa = r.summaries[0];
  EXPECT_DOUBLE_EQ(sa.mean, 15.5);
  EXPECT_DOUBLE_EQ(sa.median, 15.5);
  EXPECT_DOUBLE_EQ(sa.worst, 20.0);
  EXPECT_NEAR(sa.p5, 11.45, 1e-12);
}

TEST(CampaignReport, SymmetricDifferencesShowNoEffectAndFailuresAreCounted) {
  const double nan = std::nan("");
  const std::vector<double> a{1, 2, 3, 4, 5, 6, nan}, b{2, 1, 4, 3, 6, 5, 1};
  const CampaignReport r = analyse(two_arms(a, b), 200);
  const PairedComparison& c = r.comparisons[0];
  EXPECT_EQ(c.pairs, 6u);  // the diverged sample is left out
  EXPECT_DOUBLE_EQ(c.mean_difference, 0.0);
  EXPECT_DOUBLE_EQ(c.win_rate_a, 0.5);
  EXPECT_DOUBLE_EQ(c.rank_biserial, 0.0);
  EXPECT_DOUBLE_EQ(c.wilcoxon_p, 1.0);
  EXPECT_EQ(r.failures[0].diverged, 1u);
  EXPECT_EQ(r.failures[1].diverged, 0u);
  EXPECT_NE(report_markdown(r, "s.sqlite", "cmd").find("| a | 7 | 1 | 0 | 0 |"), std::string::npos);
}

TEST(CampaignReport, AsJsonItCarriesEveryTableWithUnitsAndNullsWhereNoRunFinished) {
  const double nan = std::nan("");
  // Arm b never finished: its statistics and every comparison with it do not exist.
  const CampaignReport r = analyse(two_arms({1, 2, 3}, {nan, nan, nan}), 100);
  const nlohmann::json j = nlohmann::json::parse(report_json(r, "s.sqlite"));
  EXPECT_EQ(j["campaign"], "stats");
  EXPECT_EQ(j["store"], "s.sqlite");
  EXPECT_EQ(j["arms"], (nlohmann::json{"a", "b"}));
  EXPECT_EQ(j["metrics"][0]["name"], "heading_IAE");
  EXPECT_EQ(j["metrics"][0]["unit"], "deg·s");
  ASSERT_EQ(j["summaries"].size(), 2u);
  const nlohmann::json& a = j["summaries"][0];
  EXPECT_EQ(a["count"], 3);
  EXPECT_DOUBLE_EQ(a["mean"].get<double>(), 2.0);
  EXPECT_EQ(a["mean_ci95"].size(), 2u);
  const nlohmann::json& b = j["summaries"][1];
  EXPECT_EQ(b["arm"], "b");
  EXPECT_EQ(b["count"], 0);
  for (const char* key : {"mean", "mean_ci95", "std", "median", "p5", "p95", "worst"}) {
    EXPECT_TRUE(b[key].is_null()) << key << " of an arm with no finished run: " << b[key];
  }
  ASSERT_EQ(j["comparisons"].size(), 1u);
  EXPECT_EQ(j["comparisons"][0]["pairs"], 0);
  EXPECT_TRUE(j["comparisons"][0]["mean_difference"].is_null());
  EXPECT_EQ(j["failures"][1]["diverged"], 3);
  EXPECT_TRUE(j["worst"].is_array());
  EXPECT_TRUE(j["sensitivities"].is_array());
}

// A metric that depends on a direction through |sin θ| (a current across survey lines flown
// both ways): a rank correlation with the angle sees almost nothing and changes when 0° moves;
// the circular–linear R sees it, and is the same wherever 0° is put.
TEST(CampaignReport, ADirectionGetsACircularSensitivityThatDoesNotDependOnWhereZeroIs) {
  const auto store_with_offset = [](double offset_deg) {
    StoreContents s;
    s.name = "circular";
    s.samples = 360;
    s.arms = {"a"};
    s.metrics = {"path_cross_track_RMS"};
    s.parameters = {"current.heading_deg", "current.speed_mps"};
    s.values.assign(1, {});
    s.status.assign(1, {});
    for (std::uint64_t i = 0; i < s.samples; ++i) {
      const double theta = static_cast<double>(i);  // deg
      const double speed = 0.1 + 0.001 * static_cast<double>((i * 37) % 100);
      s.draws.push_back({std::fmod(theta + offset_deg, 360.0), speed});
      s.values[0].push_back({std::abs(std::sin(theta * std::numbers::pi / 180)) + 0.01 * speed});
      s.status[0].push_back("ok");
    }
    return analyse(s, 10);
  };
  const auto find = [](const CampaignReport& r, const std::string& parameter) {
    for (const Sensitivity& x : r.sensitivities) {
      if (x.parameter == parameter) return x;
    }
    ADD_FAILURE() << "no sensitivity to " << parameter;
    return Sensitivity{};
  };
  const Sensitivity at_zero = find(store_with_offset(0), "current.heading_deg");
  const Sensitivity moved = find(store_with_offset(100), "current.heading_deg");
  EXPECT_TRUE(at_zero.circular);
  EXPECT_GT(at_zero.spearman, 0.95);
  EXPECT_NEAR(moved.spearman, at_zero.spearman, 1e-9);
  EXPECT_FALSE(find(store_with_offset(0), "current.speed_mps").circular);
  EXPECT_TRUE(is_circular_parameter("initial.psi_deg"));
  EXPECT_FALSE(is_circular_parameter("current.elevation_deg"));
}

}  // namespace
}  // namespace auvsim::campaign

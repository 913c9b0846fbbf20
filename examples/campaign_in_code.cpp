// A campaign built and run from C++, with its results kept in memory by a sink of our own
// instead of the SQLite store: the Case 2 scenario under currents of random speed and direction,
// BC against BISMC on the same draws. (The command `auvsim campaign run` does the same from a
// file, into a store.)
#include <cstdio>
#include <map>
#include <string>

#include "auvsim/campaign/campaign.hpp"
#include "auvsim/io/scenario_file.hpp"

namespace {

using namespace auvsim;

/// Keeps each run's heading IAE, by arm and sample.
class HeadingIaeSink final : public campaign::CampaignSink {
 public:
  void on_result(const campaign::SampleDraw& draw, const campaign::RunRecord& run) override {
    if (run.status == campaign::RunStatus::ok)
      iae[run.arm][draw.index] = run.metrics.heading_deg.IAE;
  }
  std::map<std::size_t, std::map<std::uint64_t, double>> iae;  // [arm][sample]
};

campaign::Variation uniform(const std::string& parameter, double min, double max) {
  campaign::Variation v;
  v.parameter = parameter;
  v.distribution.kind = campaign::DistributionKind::uniform;
  v.distribution.min = min;
  v.distribution.max = max;
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string scenario = argc > 1 ? argv[1] : AUVSIM_EXAMPLE_DATA_DIR "/scenarios/case2.toml";
  campaign::CampaignSpec spec;
  spec.name = "in-code";
  spec.base = load_scenario(scenario);
  spec.samples = 8;
  spec.seed = 2026;
  spec.metrics = campaign::metric_names();
  for (ControllerType family : {ControllerType::bc, ControllerType::bismc}) {
    campaign::Arm arm;
    arm.name = to_string(family);
    arm.heading = arm.depth = family;
    arm.heading_gains = spec.base.heading.gains;
    arm.depth_gains = spec.base.depth.gains;
    spec.arms.push_back(arm);
  }
  spec.variations = {uniform("current.speed_mps", 0.0, 0.6),
                     uniform("current.heading_deg", 0.0, 360.0)};
  if (auto error = spec.validate()) {
    std::fprintf(stderr, "invalid campaign: %s: %s\n", error->key.c_str(), error->message.c_str());
    return 2;
  }

  HeadingIaeSink sink;
  campaign::CampaignRunOptions options;
  options.threads = 2;
  const std::size_t runs = campaign::run_campaign(spec, campaign::all_runs(spec), options, sink);

  std::printf("%zu runs of '%s' (Case 2, random current speed and direction)\n", runs,
              spec.name.c_str());
  int bismc_wins = 0;
  for (std::uint64_t i = 0; i < spec.samples; ++i) {
    const campaign::SampleDraw draw = campaign::draw_sample(spec, i);
    const double bc = sink.iae[0][i], bismc = sink.iae[1][i];
    bismc_wins += bismc < bc;
    std::printf("  sample %llu: U_c = %.2f m/s from %5.1f deg: heading IAE BC %6.1f, BISMC %6.1f\n",
                static_cast<unsigned long long>(i), draw.values[0], draw.values[1], bc, bismc);
  }
  std::printf("BISMC has the lower heading IAE on %d of %llu samples\n", bismc_wins,
              static_cast<unsigned long long>(spec.samples));
  return sink.iae[0].size() == spec.samples && sink.iae[1].size() == spec.samples ? 0 : 1;
}

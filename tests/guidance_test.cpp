// The guidance block: the schedules as one Guidance law, a law of the test's own installed on
// the Autopilot, its log fields reaching the records, the sinks and the trace CSV, and the
// metrics taking their reference segments from the law.
#include "auvsim/guidance/guidance.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "auvsim/core/numeric.hpp"
#include "auvsim/guidance/schedule_guidance.hpp"
#include "auvsim/io/outputs.hpp"
#include "auvsim/sim/simulate.hpp"
#include "auvsim/sim/simulator.hpp"
#include "auvsim/sim/trace_recorder.hpp"
#include "file_edit_support.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

using test::paper_case;

/// A toy law, defined here only: head for a fixed point in the horizontal plane at a fixed
/// depth, logging the distance to it and the bearing error.
class HeadForPoint final : public Guidance {
 public:
  HeadForPoint(double north_m, double east_m, double depth_m)
      : north_m_(north_m), east_m_(east_m), depth_m_(depth_m) {}
  void reset() override { ++resets; }
  GuidanceOutput update(const Measurement& m, double /*dt_s*/) override {
    const double dx = north_m_ - m.x_m, dy = east_m_ - m.y_m;
    const double bearing = std::atan2(dy, dx);
    GuidanceOutput out;
    out.heading_tracked = {bearing, 0, 0};
    out.depth_tracked = {depth_m_, 0, 0};
    out.heading_reported = out.heading_tracked;
    out.depth_reported = out.depth_tracked;
    out.log.count = 2;
    out.log.values[0] = std::hypot(dx, dy);
    out.log.values[1] = rad_to_deg(wrap_angle(m.psi_rad - bearing));
    return out;
  }
  std::span<const GuidanceLogField> log_fields() const override { return fields_; }
  std::string_view name() const override { return "head-for-point"; }
  int resets = 0;

 private:
  double north_m_, east_m_, depth_m_;
  std::array<GuidanceLogField, 2> fields_{
      GuidanceLogField{"distance_m", "m", "distance to the point"},
      GuidanceLogField{"bearing_error_deg", "deg", "heading minus bearing to the point"}};
};

/// A sink that keeps what on_start told it.
class StartSink final : public TickSink {
 public:
  void on_start(const RunStart& run) override {
    ++starts;
    for (const GuidanceLogField& f : run.guidance_fields) names.push_back(f.name);
  }
  void on_tick(const LogRecord& record) override {
    ++ticks;
    if (ticks == 1) first_tick_had_start = starts == 1;
    last = record;
  }
  int starts = 0, ticks = 0;
  bool first_tick_had_start = false;
  std::vector<std::string> names;
  LogRecord last{};
};

TEST(GuidanceTest, ScheduleGuidanceReportsTheScheduleAndTracksItThroughThePrefilter) {
  ReferenceGuidance config;
  config.heading = ReferenceSchedule(ReferenceSchedule::Kind::steps, {0, 10}, {0, 1});
  config.depth = ReferenceSchedule(ReferenceSchedule::Kind::breakpoints, {0, 10}, {0, 5});
  config.heading_prefilter.time_constant_s = 2;
  ScheduleGuidance guidance(config);
  Measurement m;
  EXPECT_EQ(guidance.update(m, 0.01).heading_tracked.value, 0.0);
  m.time_s = 10;  // the step to 1 rad, one tick after the filter started at 0
  const GuidanceOutput out = guidance.update(m, 0.01);
  EXPECT_EQ(out.heading_reported.value, 1.0);
  EXPECT_LT(out.heading_tracked.value, 0.01);
  EXPECT_EQ(out.depth_reported.value, 5.0);
  EXPECT_EQ(out.depth_tracked.value, 5.0);  // no depth prefilter: passed through
  EXPECT_EQ(out.log.count, 0u);
  const ReferenceSegments segments = guidance.reference_segments();
  EXPECT_EQ(segments.heading_starts_s, (std::vector<double>{0, 10}));
  EXPECT_TRUE(segments.heading_steps);
  EXPECT_FALSE(segments.depth_steps);
}

TEST(GuidanceTest, TwoScheduleLawsGiveTheSameOutputsExactlyWhenTheirSchedulesAndStatesAgree) {
  ReferenceGuidance config;
  config.heading = ReferenceSchedule(ReferenceSchedule::Kind::steps, {0, 10}, {0, 1});
  config.depth = ReferenceSchedule(ReferenceSchedule::Kind::breakpoints, {0, 10}, {0, 5});
  config.heading_prefilter.time_constant_s = 2;
  ScheduleGuidance a(config), b(config);
  EXPECT_TRUE(a.gives_the_same_as(b));
  // The same outputs tick for tick, whatever else the measurements say: time alone counts.
  Measurement m, other;
  other.x_m = 5;
  other.psi_rad = 1;
  for (int k = 0; k < 2000; ++k) {
    m.time_s = other.time_s = k * 0.01;
    const GuidanceOutput x = a.update(m, 0.01), y = b.update(other, 0.01);
    ASSERT_EQ(x.heading_tracked.value, y.heading_tracked.value) << k;
    ASSERT_EQ(x.depth_tracked.rate, y.depth_tracked.rate) << k;
  }
  EXPECT_TRUE(a.gives_the_same_as(b));
  (void)a.update(m, 0.01);  // one update more: its prefilter is elsewhere
  EXPECT_FALSE(a.gives_the_same_as(b));
  a.reset();
  b.reset();
  EXPECT_TRUE(a.gives_the_same_as(b));
  // Another value, another time, another kind, another prefilter: not the same.
  for (int change = 0; change < 4; ++change) {
    ReferenceGuidance changed = config;
    if (change == 0)
      changed.heading = ReferenceSchedule(ReferenceSchedule::Kind::steps, {0, 10}, {0, 2});
    if (change == 1)
      changed.depth = ReferenceSchedule(ReferenceSchedule::Kind::breakpoints, {0, 11}, {0, 5});
    if (change == 2)
      changed.depth = ReferenceSchedule(ReferenceSchedule::Kind::steps, {0, 10}, {0, 5});
    if (change == 3) changed.depth_prefilter.time_constant_s = 1;
    EXPECT_FALSE(ScheduleGuidance(changed).gives_the_same_as(b)) << change;
  }
}

TEST(GuidanceTest, AnInstalledLawSteersTheVehicleAndItsLogFieldsReachEverySink) {
  Scenario s = paper_case(1, "bc");
  s.timing.duration_s = 120;
  Simulator simulator = make_simulator(s);
  auto law = std::make_unique<HeadForPoint>(100.0, 150.0, 3.0);
  HeadForPoint* toy = law.get();
  simulator.autopilot().set_guidance(std::move(law));
  EXPECT_EQ(toy->resets, 1);
  StartSink sink;
  TraceRecorder trace;
  simulator.add_sink(sink);
  simulator.add_sink(trace);
  simulator.run();

  EXPECT_EQ(sink.starts, 1);
  EXPECT_TRUE(sink.first_tick_had_start);
  EXPECT_EQ(sink.names, (std::vector<std::string>{"distance_m", "bearing_error_deg"}));
  const std::vector<LogRecord>& records = trace.records();
  ASSERT_GT(records.size(), 2u);
  // The logged references are the law's, and its log values are in every record.
  const LogRecord& first = records.front();
  EXPECT_EQ(first.guidance_log.count, 2u);
  EXPECT_NEAR(first.guidance_log.values[0], std::hypot(100.0, 150.0), 1e-9);
  EXPECT_NEAR(first.psi_reference_rad, std::atan2(150.0, 100.0), 1e-12);
  EXPECT_EQ(first.z_reference_m, 3.0);
  // Closed loop: the vehicle turns onto the bearing and closes on the point, reaching depth.
  double closest = first.guidance_log.values[0];
  for (const LogRecord& r : records) closest = std::min(closest, r.guidance_log.values[0]);
  EXPECT_LT(closest, 10.0);
  const LogRecord& at_60s = records[6000];
  EXPECT_NEAR(at_60s.time_s, 60.0, 1e-9);
  EXPECT_LT(std::abs(at_60s.guidance_log.values[1]), 5.0);
  EXPECT_NEAR(at_60s.vehicle.z_m, 3.0, 0.3);
}

/// A fresh folder under the system's temporary folder, removed at the end of the test.
struct ScratchFolder {
  explicit ScratchFolder(const std::string& name)
      : path(std::filesystem::temp_directory_path() / name) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchFolder() { std::filesystem::remove_all(path); }
  std::filesystem::path path;
};

/// The first `n` lines of `text`, without their newlines.
std::vector<std::string> first_lines(const std::string& text, std::size_t n) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (out.size() < n && at < text.size()) {
    const std::size_t end = text.find('\n', at);
    out.push_back(text.substr(at, end - at));
    at = end == std::string::npos ? text.size() : end + 1;
  }
  return out;
}

TEST(GuidanceTest, TheTraceFilesGainTheLawsColumnsAfterTheLoopsOwn) {
  Scenario s = paper_case(1, "bc");
  s.timing.duration_s = 2;
  Simulator simulator = make_simulator(s);
  simulator.autopilot().set_guidance(std::make_unique<HeadForPoint>(100.0, 0.0, 3.0));
  const ScratchFolder dir("auvsim_guidance_trace_test");
  const std::string streamed = (dir.path / "streamed.csv").string();
  TraceRecorder trace;
  MetricsAccumulator metrics = metrics_accumulator(s, simulator.autopilot().guidance());
  {
    CsvTraceSink csv(streamed);
    simulator.add_sink(csv);
    simulator.add_sink(trace);
    simulator.add_sink(metrics);
    simulator.run();
  }
  const std::string loop_header = trace_csv_header();
  const std::string expected_header =
      loop_header.substr(0, loop_header.size() - 1) + ",distance_m,bearing_error_deg";
  const std::vector<std::string> lines = first_lines(test::read_text(streamed), 2);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], expected_header);
  // Tick 0: 100 m ahead on the bearing (the rows end with the law's two values).
  EXPECT_EQ(lines[1].substr(lines[1].size() - 6), ",100,0") << lines[1];

  // The run's files as `auvsim run` writes them, from a result that carries the fields.
  const std::span<const GuidanceLogField> fields = simulator.autopilot().guidance().log_fields();
  const SimulationResult result{
      trace.take(), metrics.result(), {fields.begin(), fields.end()}, std::nullopt};
  write_run_outputs(dir.path.string(), s, result);
  EXPECT_EQ(test::read_text(dir.path / "trace.csv"), test::read_text(streamed));
}

TEST(GuidanceTest, WithoutALawOfItsOwnARunKeepsExactlyTheLoopsColumns) {
  Scenario s = paper_case(2, "smc");
  s.timing.duration_s = 3;
  const SimulationResult plain = simulate(s);
  EXPECT_TRUE(plain.guidance_fields.empty());
  EXPECT_EQ(plain.trace.front().guidance_log.count, 0u);
  EXPECT_EQ(first_lines(trace_to_csv(plain.trace), 1).front() + "\n", trace_csv_header());
}

TEST(GuidanceTest, MetricsTakeTheirReferenceSegmentsFromTheLaw) {
  const Scenario s = paper_case(1, "bismc");
  const MetricsSpec from_schedule = metrics_spec(s);
  EXPECT_EQ(from_schedule.heading_reference_times_s, s.guidance.heading.times_s());
  const HeadForPoint toy(1.0, 1.0, 1.0);
  const MetricsSpec from_toy = metrics_spec(s, toy);
  EXPECT_TRUE(from_toy.heading_reference_times_s.empty());
  EXPECT_TRUE(from_toy.depth_reference_times_s.empty());
  EXPECT_EQ(from_toy.heading_end_s, from_schedule.heading_end_s);  // the windows stay the file's
}

TEST(GuidanceTest, FieldsThatCannotBeTraceColumnsAreRefused) {
  const auto problem = [](std::vector<GuidanceLogField> fields) {
    return guidance_log_fields_problem(fields);
  };
  EXPECT_EQ(problem({{"cross_track_m", "m", ""}, {"leg", "-", ""}}), "");
  EXPECT_NE(problem({{"Cross", "m", ""}}).find("lower-case identifier"), std::string::npos);
  EXPECT_NE(problem({{"a,b", "m", ""}}).find("lower-case identifier"), std::string::npos);
  EXPECT_NE(problem({{"", "m", ""}}).find("lower-case identifier"), std::string::npos);
  EXPECT_NE(problem({{"leg", "-", ""}, {"leg", "-", ""}}).find("named twice"), std::string::npos);
  EXPECT_NE(problem(std::vector<GuidanceLogField>(9, {"a", "-", ""})).find("at most 8"),
            std::string::npos);
  // A name of the loop's own columns would give the CSV two columns of one name.
  const std::array<GuidanceLogField, 1> clash{GuidanceLogField{"psi_ref_deg", "deg", ""}};
  EXPECT_THROW(trace_csv_header(clash), InvalidParameterError);
}

/// A law whose log does not match its fields.
class MiscountingLaw final : public Guidance {
 public:
  void reset() override {}
  GuidanceOutput update(const Measurement&, double) override { return {}; }
  std::span<const GuidanceLogField> log_fields() const override { return fields_; }
  std::string_view name() const override { return "miscounting"; }

 private:
  std::array<GuidanceLogField, 1> fields_{GuidanceLogField{"leg", "-", "active leg"}};
};

TEST(GuidanceTest, TheAutopilotRefusesNoLawAndALogThatDoesNotMatchItsFields) {
  const Scenario s = paper_case(1, "bc");
  Autopilot autopilot(s.autopilot_config(), s.vehicle);
  EXPECT_THROW(autopilot.set_guidance(nullptr), std::invalid_argument);
  autopilot.set_guidance(std::make_unique<MiscountingLaw>());
  try {
    autopilot.update(Measurement{});
    FAIL() << "a log of 0 values for 1 field was taken";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("returned 0 log values for its 1 log fields"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace auvsim

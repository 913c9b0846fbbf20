// Scenario files: every shipped file loads, and every kind of bad input is refused with a message
// that names the file, the line (where one is knowable) and the dotted key, and says what would
// be valid. Each bad file is a shipped file with one thing changed, written to a temporary
// folder that mirrors data/ (so "../vehicles/..." paths still resolve).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/sim/scenario_parameters.hpp"
#include "file_edit_support.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

namespace fs = std::filesystem;
using test::edit_lines;
using test::Edits;
using test::line_containing;
using test::read_text;

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

/// 1-based line of the first line of `text` that contains `needle`; 0 if none.

/// Checks that `load` throws an InputError for `file`, `line` and `key` whose message contains
/// every one of `parts` and starts with "file:line".
::testing::AssertionResult FailsWith(const std::function<void()>& load, const std::string& file,
                                     int line, const std::string& key,
                                     const std::vector<std::string>& parts) {
  try {
    load();
  } catch (const InputError& error) {
    const std::string message = error.what();
    std::string problems;
    if (error.file() != file)
      problems += "\n  file '" + error.file() + "', expected '" + file + "'";
    if (error.line() != line) {
      problems += "\n  line " + std::to_string(error.line()) + ", expected " + std::to_string(line);
    }
    if (error.key() != key) problems += "\n  key '" + error.key() + "', expected '" + key + "'";
    const std::string shown = file.empty() ? std::string("<input>") : file;
    const std::string where = line > 0 ? shown + ":" + std::to_string(line) + ":" : shown + ":";
    if (message.rfind(where, 0) != 0) problems += "\n  message does not start with '" + where + "'";
    if (!key.empty() && message.find("'" + key + "'") == std::string::npos) {
      problems += "\n  message does not name the key";
    }
    for (const std::string& part : parts) {
      if (message.find(part) == std::string::npos) problems += "\n  missing text '" + part + "'";
    }
    if (problems.empty()) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "wrong InputError:" << problems << "\n  message: " << message;
  } catch (const std::exception& error) {
    return ::testing::AssertionFailure() << "threw a non-InputError: " << error.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

/// A temporary copy of data/scenarios and data/vehicles, removed at the end of the test.
class ScenarioFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "auvsim_scenario_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
    for (const char* folder : {"scenarios", "vehicles"}) {
      fs::create_directories(root_ / folder);
      for (const auto& entry : fs::directory_iterator(test::source_path("data/") + folder)) {
        if (!entry.is_regular_file()) continue;  // data/scenarios/remus100/ is not needed
        fs::copy_file(entry.path(), root_ / folder / entry.path().filename());
      }
    }
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }

  std::string scenario_path(const std::string& name) const {
    return (root_ / "scenarios" / (name + ".toml")).string();
  }
  std::string vehicle_path(const std::string& name) const {
    return (root_ / "vehicles" / (name + ".toml")).string();
  }

  /// Writes scenarios/<name>.toml: scenarios/<base>.toml with the first `from` replaced by `to`.
  std::string variant(const std::string& base, const std::string& from, const std::string& to,
                      const std::string& name = "bad") {
    std::string text = read_text(scenario_path(base));
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' not in " << base << ".toml";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    const std::string path = scenario_path(name);
    write_text(path, text);
    return path;
  }
  /// Writes scenarios/<name>.toml: scenarios/<base>.toml with, for each {key, value}, the first
  /// line that sets `key` replaced by "key = value" (an empty value removes the line). Values
  /// already in the shipped files are not assumed, so the tests survive retuning them.
  std::string edit(const std::string& base, const Edits& edits, const std::string& name = "bad") {
    const std::string path = scenario_path(name);
    write_text(path, edit_lines(read_text(scenario_path(base)), edits));
    return path;
  }
  /// Writes vehicles/<name>.toml: vehicles/sprite200.toml edited the same way.
  std::string vehicle_edit(const Edits& edits, const std::string& name) {
    const std::string path = vehicle_path(name);
    write_text(path, edit_lines(read_text(vehicle_path("sprite200")), edits));
    return path;
  }
  /// Line of the first line containing `needle` in a written file.
  static int line_in(const std::string& path, const std::string& needle) {
    const int line = line_containing(read_text(path), needle);
    EXPECT_GT(line, 0) << "'" << needle << "' not in " << path;
    return line;
  }

  /// Asserts that loading `path` fails at the line holding `needle` (0: no line) on `key`.
  ::testing::AssertionResult Rejects(const std::string& path, const std::string& needle,
                                     const std::string& key,
                                     const std::vector<std::string>& parts) {
    const int line = needle.empty() ? 0 : line_in(path, needle);
    return FailsWith([&] { (void)load_scenario(path); }, path, line, key, parts);
  }

  fs::path root_;
};

// --- shipped files -------------------------------------------------------------------------------

TEST(ScenarioTest, EveryShippedScenarioLoads) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(test::source_path("data/scenarios"))) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    Scenario s;
    ASSERT_NO_THROW(s = load_scenario(entry.path().string()));
    EXPECT_EQ(s.name, entry.path().stem().string());
    EXPECT_EQ(s.file, entry.path().string());
    EXPECT_FALSE(s.vehicle.name.empty());
    EXPECT_GT(s.timing.duration_s, 0);
    EXPECT_LE(s.timing.plant_step_s, s.vehicle.servo.time_constant_s / 10 * (1 + 1e-9));
    EXPECT_NO_THROW(validate_scenario(s));
    ++count;
  }
  EXPECT_GE(count, 5);  // case1..4 and turning
}

TEST(ScenarioTest, ShippedCasesReadAsDocumented) {
  const Scenario c1 = load_scenario(test::source_path("data/scenarios/case1.toml"));
  EXPECT_EQ(c1.current.model, CurrentModel::none);
  EXPECT_DOUBLE_EQ(c1.timing.control_period_s, 0.01);
  EXPECT_DOUBLE_EQ(c1.timing.duration_s, 200);
  EXPECT_DOUBLE_EQ(c1.propeller_rpm, 1200);
  EXPECT_EQ(c1.heading.type, ControllerType::bismc);
  EXPECT_EQ(c1.depth.type, ControllerType::bismc);
  ASSERT_EQ(c1.guidance.heading.values().size(), 4u);
  EXPECT_NEAR(c1.guidance.heading.values()[1], deg_to_rad(20), 1e-15);  // degrees in, rad inside
  EXPECT_DOUBLE_EQ(c1.guidance.depth.values()[1], -10.0);               // metres, NED, as given
  EXPECT_DOUBLE_EQ(c1.metrics.heading_end_s, 120);

  const Scenario c2 = load_scenario(test::source_path("data/scenarios/case2.toml"));
  EXPECT_EQ(c2.current.model, CurrentModel::constant);
  EXPECT_DOUBLE_EQ(c2.current.speed_mps, 0.3);
  EXPECT_NEAR(c2.current.heading_rad, deg_to_rad(45), 1e-15);
  EXPECT_DOUBLE_EQ(c2.current.start_s, 30);

  const Scenario c3 = load_scenario(test::source_path("data/scenarios/case3.toml"));
  EXPECT_EQ(c3.current.model, CurrentModel::varying_direction);
  EXPECT_DOUBLE_EQ(c3.current.angular_frequency_radps, 0.2);

  const Scenario c4 = load_scenario(test::source_path("data/scenarios/case4.toml"));
  EXPECT_EQ(c4.current.model, CurrentModel::random_speed);
  EXPECT_GT(c4.current.correlation_time_s, 0);

  const Scenario turning = load_scenario(test::source_path("data/scenarios/turning.toml"));
  EXPECT_EQ(turning.heading.type, ControllerType::fixed);
  EXPECT_NEAR(turning.heading.fixed_fin_rad, deg_to_rad(20), 1e-15);
  EXPECT_DOUBLE_EQ(turning.initial.u_r_mps, 2.5);
}

// --- keys ----------------------------------------------------------------------------------------

TEST_F(ScenarioFileTest, UnknownTopLevelKeySuggestsTheRightOne) {
  const std::string path = variant("case1", "seed =", "sede =");  // swapped letters
  EXPECT_TRUE(Rejects(path, "sede =", "sede", {"unknown key", "did you mean 'seed'?"}));
  const std::string other = variant("case1", "description =", "descripton =", "other");
  EXPECT_TRUE(Rejects(other, "descripton", "descripton", {"did you mean 'description'?"}));
}

TEST_F(ScenarioFileTest, UnknownKeyInATableSuggestsTheRightOne) {
  const std::string path = variant("case1", "duration_s =", "duraton_s =");
  EXPECT_TRUE(Rejects(path, "duraton_s", "timing.duraton_s",
                      {"unknown key in table [timing]", "did you mean 'duration_s'?"}));
  const std::string metrics =
      variant("case1", "asse_tail_fraction =", "asse_tail_fracion =", "metrics");
  EXPECT_TRUE(Rejects(metrics, "asse_tail_fracion", "metrics.asse_tail_fracion",
                      {"did you mean 'asse_tail_fraction'?"}));
  const std::string current = variant("case2", "heading_deg =", "heading_dg =", "current");
  EXPECT_TRUE(Rejects(current, "heading_dg", "current.heading_deg",
                      {"'heading_dg'", "did you mean 'heading_deg'?"}));
}

TEST_F(ScenarioFileTest, UnknownKeyFarFromAnyListsTheValidKeys) {
  const std::string path = variant("case1", "[propulsion]\n", "[propulsion]\nbananas = 3\n");
  EXPECT_TRUE(Rejects(path, "bananas", "propulsion.bananas", {"unknown key", "valid: rpm"}));
}

TEST_F(ScenarioFileTest, UnknownTableIsRejected) {
  const std::string path = variant("case1", "[metrics]", "[metric]");
  EXPECT_TRUE(Rejects(path, "[metric]", "metric", {"unknown key", "did you mean 'metrics'?"}));
}

TEST_F(ScenarioFileTest, MissingRequiredKey) {
  const std::string name = edit("case1", {{"name", ""}});
  EXPECT_TRUE(Rejects(name, "", "name", {"missing required key", "a string"}));
  // Inside a table the line is the table's header.
  const std::string times = edit("case1", {{"times_s", ""}}, "times");
  EXPECT_TRUE(Rejects(times, "[heading.reference]", "heading.reference.times_s",
                      {"missing required key", "[heading.reference]", "an array of numbers"}));
  const std::string speed = edit("case2", {{"speed_mps", ""}}, "speed");
  EXPECT_TRUE(Rejects(speed, "[current]", "current.speed_mps", {"missing required key"}));
  const std::string axis = variant("case1", "[depth]\n", "[dep]\n", "axis");
  std::string text = read_text(axis);
  text.replace(text.find("[depth.reference]"), 17, "[dep.reference]");
  write_text(axis, text);
  EXPECT_TRUE(Rejects(axis, "", "depth", {"missing required key", "a table"}));
}

TEST_F(ScenarioFileTest, MisspeltRequiredKeyIsPointedAtWhereItIs) {
  const std::string path = variant("case1", "values_deg =", "valeus_deg =");
  EXPECT_TRUE(Rejects(path, "valeus_deg", "heading.reference.values_deg",
                      {"missing required key", "'valeus_deg'", "did you mean 'values_deg'?"}));
}

TEST_F(ScenarioFileTest, WrongTypes) {
  const std::string duration = edit("case1", {{"duration_s", "\"200\""}}, "duration");
  EXPECT_TRUE(
      Rejects(duration, "duration_s", "timing.duration_s", {"expected a number, got a string"}));
  const std::string seed = edit("case1", {{"seed", "1.5"}}, "seed");
  EXPECT_TRUE(Rejects(seed, "seed = 1.5", "seed", {"expected an integer, got a number"}));
  const std::string negative_seed = edit("case1", {{"seed", "-1"}}, "seed2");
  EXPECT_TRUE(Rejects(negative_seed, "seed = -1", "seed", {"≥ 0"}));
  const std::string table = variant("case1", "seed =", "initial = 3\nseed =", "table");
  EXPECT_TRUE(Rejects(table, "initial = 3", "initial", {"expected a table, got an integer"}));
  const std::string array = edit("case1", {{"times_s", "0"}}, "array");
  EXPECT_TRUE(Rejects(array, "times_s = 0", "heading.reference.times_s",
                      {"expected an array of numbers, got an integer"}));
  const std::string element = edit("case1", {{"times_s", "[0, 30, \"60\", 90]"}}, "element");
  EXPECT_TRUE(Rejects(element, "times_s = [0, 30, \"60\"", "heading.reference.times_s[2]",
                      {"expected a number, got a string"}));
  const std::string kind = edit("case1", {{"kind", "1"}}, "kind");
  EXPECT_TRUE(Rejects(kind, "kind = 1", "heading.reference.kind", {"expected a string"}));
  const std::string vehicle = edit("case1", {{"vehicle", "200"}}, "vehicle");
  EXPECT_TRUE(Rejects(vehicle, "vehicle = 200", "vehicle", {"expected a string"}));
  const std::string date = edit("case1", {{"duration_s", "2024-01-01"}}, "date");
  EXPECT_TRUE(Rejects(date, "duration_s", "timing.duration_s", {"expected a number"}));
}

TEST_F(ScenarioFileTest, IntegersAreAcceptedWhereNumbersAre) {
  const std::string path = edit("case1", {{"duration_s", "200"}}, "ok");
  EXPECT_DOUBLE_EQ(load_scenario(path).timing.duration_s, 200.0);
}

// --- timing --------------------------------------------------------------------------------------

TEST_F(ScenarioFileTest, PlantStepMustBePositive) {
  for (const char* value : {"0.0", "-0.005", "0"}) {
    SCOPED_TRACE(value);
    const std::string path = edit("case1", {{"plant_step_s", value}});
    EXPECT_TRUE(
        Rejects(path, "plant_step_s", "timing.plant_step_s", {"must be a finite number > 0"}));
  }
}

TEST_F(ScenarioFileTest, PlantStepTooLargeForTheServoTimeConstant) {
  // 0.02 s is a fifth of the vehicle's 0.1 s servo lag; the limit is a tenth, 0.01 s.
  const std::string path = edit(
      "case1", {{"plant_step_s", "0.02"}, {"control_period_s", "0.02"}, {"log_period_s", "0.02"}});
  EXPECT_TRUE(Rejects(path, "plant_step_s", "timing.plant_step_s",
                      {"too large", "servo.time_constant_s", "0.1 s", "≤ 0.01 s", "got 0.02 s"}));
  // Exactly a tenth is accepted.
  const std::string edge = edit(
      "case1", {{"plant_step_s", "0.01"}, {"control_period_s", "0.01"}, {"log_period_s", "0.01"}},
      "edge");
  EXPECT_NO_THROW((void)load_scenario(edge));
  // A step that is fine for the shipped servo is too large for a faster one.
  vehicle_edit({{"time_constant_s", "0.02"}}, "fast_servo");
  std::string fast = edit("case1", {{"plant_step_s", "0.005"}}, "fast");
  std::string text = read_text(fast);
  text.replace(text.find("sprite200.toml"), 14, "fast_servo.toml");
  write_text(fast, text);
  EXPECT_TRUE(Rejects(fast, "plant_step_s", "timing.plant_step_s", {"(0.02 s)", "≤ 0.002 s"}));
}

TEST_F(ScenarioFileTest, ControlPeriodShorterThanThePlantStep) {
  const std::string path =
      edit("case1", {{"plant_step_s", "0.005"}, {"control_period_s", "0.0025"}});
  EXPECT_TRUE(Rejects(path, "control_period_s", "timing.control_period_s",
                      {"must be ≥ plant_step_s (0.005 s)", "got 0.0025 s"}));
}

TEST_F(ScenarioFileTest, PeriodsMustBeWholeMultiples) {
  const std::string control =
      edit("case1", {{"plant_step_s", "0.005"}, {"control_period_s", "0.0125"}}, "control");
  EXPECT_TRUE(Rejects(control, "control_period_s", "timing.control_period_s",
                      {"whole multiple of plant_step_s (0.005 s)", "got 0.0125 s"}));
  const std::string log = edit(
      "case1", {{"plant_step_s", "0.005"}, {"control_period_s", "0.01"}, {"log_period_s", "0.015"}},
      "log");
  EXPECT_TRUE(Rejects(log, "log_period_s", "timing.log_period_s",
                      {"whole multiple of control_period_s (0.01 s)", "got 0.015 s"}));
  const std::string duration =
      edit("case1", {{"control_period_s", "0.01"}, {"duration_s", "200.004"}}, "duration");
  EXPECT_TRUE(Rejects(duration, "duration_s", "timing.duration_s",
                      {"whole multiple of control_period_s", "got 200.004 s"}));
  const std::string good = edit(
      "case1", {{"plant_step_s", "0.005"}, {"control_period_s", "0.01"}, {"log_period_s", "0.05"}},
      "good");
  EXPECT_DOUBLE_EQ(load_scenario(good).timing.log_period_s, 0.05);
}

TEST_F(ScenarioFileTest, LogPeriodDefaultsToTheControlPeriod) {
  const std::string path =
      edit("case1", {{"plant_step_s", "0.01"}, {"control_period_s", "0.02"}, {"log_period_s", ""}});
  EXPECT_DOUBLE_EQ(load_scenario(path).timing.log_period_s, 0.02);
}

TEST_F(ScenarioFileTest, DurationShorterThanAControlPeriod) {
  const std::string path = edit("case1", {{"duration_s", "0.001"}});
  EXPECT_TRUE(Rejects(path, "duration_s", "timing.duration_s", {"[control_period_s, 1e6]"}));
}

// --- numbers -------------------------------------------------------------------------------------

TEST_F(ScenarioFileTest, NonFiniteNumbersAreRefused) {
  struct Case {
    const char* base;
    const char* key;
    const char* value;
    const char* dotted;
  };
  for (const Case& c :
       {Case{"case1", "duration_s", "inf", "timing.duration_s"},
        Case{"case1", "plant_step_s", "nan", "timing.plant_step_s"},
        Case{"case1", "rpm", "-inf", "propulsion.rpm"},
        Case{"case2", "speed_mps", "nan", "current.speed_mps"},
        Case{"case2", "heading_deg", "+inf", "current.heading_deg"},
        Case{"case4", "correlation_time_s", "inf", "current.correlation_time_s"},
        Case{"turning", "fixed_fin_deg", "nan", "heading.fixed_fin_deg"},
        Case{"turning", "u_r_mps", "inf", "initial.u_r_mps"},
        Case{"case1", "asse_tail_fraction", "-nan", "metrics.asse_tail_fraction"}}) {
    SCOPED_TRACE(c.dotted);
    const std::string path = edit(c.base, {{c.key, c.value}});
    const std::string value = c.value;
    const std::string shown = value.find("nan") != std::string::npos ? "nan"
                              : value[0] == '+'                      ? value.substr(1)
                                                                     : value;
    EXPECT_TRUE(Rejects(path, std::string(c.key) + " = " + c.value, c.dotted,
                        {"must be a finite number, got " + shown}));
  }
  const std::string element = edit("case1", {{"values_deg", "[0, 20, inf, 10]"}}, "element");
  EXPECT_TRUE(Rejects(element, "values_deg", "heading.reference.values_deg[2]",
                      {"must be a finite number", "inf"}));
  const std::string window = edit("case1", {{"heading_window_s", "[0, nan]"}}, "window");
  EXPECT_TRUE(Rejects(window, "heading_window_s", "metrics.heading_window_s[1]",
                      {"must be a finite number"}));
}

// --- files ---------------------------------------------------------------------------------------

TEST_F(ScenarioFileTest, MissingFile) {
  const std::string path = (root_ / "scenarios" / "does_not_exist.toml").string();
  EXPECT_TRUE(FailsWith([&] { (void)load_scenario(path); }, path, 0, "", {"file not found"}));
  const std::string folder = (root_ / "scenarios").string();
  EXPECT_TRUE(FailsWith([&] { (void)load_scenario(folder); }, folder, 0, "", {"is a directory"}));
}

TEST_F(ScenarioFileTest, MissingVehicleFile) {
  const std::string path = variant("case1", "../vehicles/sprite200.toml", "../vehicles/nope.toml");
  EXPECT_TRUE(Rejects(path, "vehicle =", "vehicle",
                      {"nope.toml", "not found", "relative to the scenario file"}));
}

TEST_F(ScenarioFileTest, BadVehicleFileIsNamedNotTheScenario) {
  const std::string vehicle = vehicle_edit({{"mass_kg", "-11.0"}}, "negative");
  const std::string path =
      variant("case1", "../vehicles/sprite200.toml", "../vehicles/negative.toml");
  try {
    (void)load_scenario(path);
    ADD_FAILURE() << "did not throw";
  } catch (const InputError& error) {
    EXPECT_EQ(fs::path(error.file()).lexically_normal(), fs::path(vehicle).lexically_normal());
    EXPECT_EQ(error.key(), "body.mass_kg");
    EXPECT_EQ(error.line(), line_in(vehicle, "mass_kg ="));
  }
}

TEST_F(ScenarioFileTest, SyntaxErrorNamesTheLine) {
  const std::string path = variant("case1", "seed =", "seed = =");
  EXPECT_TRUE(Rejects(path, "seed = =", "", {"TOML syntax error"}));
  const std::string unterminated =
      variant("case1", "kind = \"steps\"", "kind = \"steps", "unterminated");
  EXPECT_TRUE(Rejects(unterminated, "kind = \"steps", "", {"TOML syntax error"}));
  const std::string duplicate = variant("case1", "\n[timing]", "\nseed = 99\n[timing]", "dup");
  EXPECT_TRUE(Rejects(duplicate, "seed = 99", "", {"TOML syntax error", "seed"}));
  const std::string header = variant("case1", "[timing]", "[timing", "header");
  EXPECT_TRUE(Rejects(header, "[timing", "", {"TOML syntax error"}));
}

// --- references ----------------------------------------------------------------------------------

TEST_F(ScenarioFileTest, ReferenceArraysOfUnequalLength) {
  const std::string path =
      edit("case1", {{"times_s", "[0, 30, 60, 90]"}, {"values_deg", "[0, 20, 40]"}});
  EXPECT_TRUE(Rejects(path, "values_deg", "heading.reference.values_deg",
                      {"as many entries as times_s (4)", "has 3"}));
  const std::string depth =
      edit("case1", {{"values_m", "[0, 1, 2, 3, 4, 5, 6, 7, 8, 9]"}}, "depth");
  EXPECT_TRUE(Rejects(depth, "values_m", "depth.reference.values_m", {"has 10"}));
  const std::string empty = edit("case1", {{"times_s", "[]"}, {"values_deg", "[]"}}, "empty");
  EXPECT_TRUE(Rejects(empty, "times_s = []", "heading.reference.times_s", {"at least one"}));
}

TEST_F(ScenarioFileTest, ReferenceTimesMustIncrease) {
  const std::string equal =
      edit("case1", {{"times_s", "[0, 30, 30, 90]"}, {"values_deg", "[0, 1, 2, 3]"}}, "equal");
  EXPECT_TRUE(
      Rejects(equal, "times_s", "heading.reference.times_s", {"strictly increasing", "entry 2"}));
  const std::string decreasing =
      edit("case1", {{"times_s", "[0, 50, 40, 150]"}, {"values_deg", "[0, 1, 2, 3]"}}, "dec");
  EXPECT_TRUE(Rejects(decreasing, "times_s", "heading.reference.times_s",
                      {"strictly increasing", "(40 s) does not follow entry 1 (50 s)"}));
  const std::string negative =
      edit("case1", {{"times_s", "[-1, 30, 60, 90]"}, {"values_deg", "[0, 1, 2, 3]"}}, "neg");
  EXPECT_TRUE(Rejects(negative, "times_s", "heading.reference.times_s", {"≥ 0"}));
}

TEST_F(ScenarioFileTest, ReferenceKindAndPrefilter) {
  const std::string kind = edit("case1", {{"kind", "\"step\""}}, "kind");
  EXPECT_TRUE(Rejects(kind, "kind = \"step\"", "heading.reference.kind",
                      {"did you mean 'steps'?", "breakpoints"}));
  const std::string prefilter =
      variant("case1", "kind =", "prefilter_time_constant_s = -1\nkind =", "prefilter");
  EXPECT_TRUE(Rejects(prefilter, "prefilter_time_constant_s",
                      "heading.reference.prefilter_time_constant_s", {"≥ 0"}));
  const std::string breakpoints = edit("case1", {{"kind", "\"breakpoints\""}}, "breakpoints");
  EXPECT_EQ(load_scenario(breakpoints).guidance.heading.kind(),
            ReferenceSchedule::Kind::breakpoints);
}

// --- current -------------------------------------------------------------------------------------

TEST_F(ScenarioFileTest, CurrentKeysNotUsedByTheChosenModel) {
  // Case 3's keys with the constant model: the direction oscillation is not used.
  const std::string path = edit("case3", {{"model", "\"constant\""}});
  EXPECT_TRUE(Rejects(path, "heading_amplitude_deg", "current.heading_amplitude_deg",
                      {"not used by current model 'constant'", "speed_mps"}));
  // Case 4's random-speed keys with the varying-direction model.
  const std::string random = edit("case4", {{"model", "\"varying_direction\""}}, "random");
  EXPECT_TRUE(Rejects(random, "speed_std_mps", "current.speed_std_mps",
                      {"not used by current model 'varying_direction'"}));
  // Case 2's keys with no current at all.
  const std::string none = edit("case2", {{"model", "\"none\""}}, "none");
  EXPECT_TRUE(
      Rejects(none, "speed_mps", "current.speed_mps", {"not used by current model 'none'"}));
}

TEST_F(ScenarioFileTest, ChangingCurrentNeedsItsKeysAndOthersRefuseThem) {
  // The changing model's own keys are required (the time constants default to 0)...
  const std::string missing = edit("case2", {{"model", "\"changing\""}}, "changing");
  EXPECT_TRUE(Rejects(missing, "[current]", "current.final_speed_mps", {"missing"}));
  // ... and refused under a model that does not read them.
  const std::string constant =
      edit("case2", {{"heading_deg", "45.0\nfinal_speed_mps = 0.6"}}, "constant-final");
  EXPECT_TRUE(Rejects(constant, "final_speed_mps", "current.final_speed_mps",
                      {"not used by current model 'constant'"}));
}

TEST_F(ScenarioFileTest, UnknownCurrentModelSuggests) {
  const std::string path = edit("case4", {{"model", "\"random_sped\""}});
  EXPECT_TRUE(Rejects(path, "model = ", "current.model",
                      {"unknown value 'random_sped'", "did you mean 'random_speed'?",
                       "none, constant, varying_direction, random_speed"}));
  const std::string swapped = edit("case2", {{"model", "\"constnat\""}}, "swapped");
  EXPECT_TRUE(Rejects(swapped, "model = ", "current.model", {"did you mean 'constant'?"}));
  const std::string far = edit("case2", {{"model", "\"tidal\""}}, "far");
  EXPECT_TRUE(Rejects(far, "model = ", "current.model", {"valid: none, constant"}));
}

TEST_F(ScenarioFileTest, CurrentValuesOutOfRange) {
  struct Case {
    const char* base;
    const char* key;
    const char* value;
    const char* valid;
  };
  for (const Case& c :
       {Case{"case2", "speed_mps", "-0.1", "[0, 5]"}, Case{"case2", "speed_mps", "6", "[0, 5]"},
        Case{"case2", "elevation_deg", "100", "90"}, Case{"case2", "start_s", "-1", "≥ 0"},
        Case{"case4", "speed_std_mps", "-0.1", "≥ 0"},
        Case{"case4", "correlation_time_s", "0", "> 0"},
        Case{"case4", "sample_period_s", "1000", "correlation_time_s"}}) {
    SCOPED_TRACE(std::string(c.key) + " = " + c.value);
    const std::string path = edit(c.base, {{c.key, c.value}});
    EXPECT_TRUE(Rejects(path, std::string(c.key) + " = " + c.value, std::string("current.") + c.key,
                        {c.valid}));
  }
}

// --- controllers and gains -----------------------------------------------------------------------

TEST_F(ScenarioFileTest, UnknownControllerType) {
  const std::string path = edit("case1", {{"controller", "\"bismcc\""}});
  EXPECT_TRUE(Rejects(path, "controller = \"bismcc\"", "heading.controller",
                      {"unknown value 'bismcc'", "did you mean 'bismc'?", "bc, smc, bismc"}));
  const std::string far = edit("case1", {{"controller", "\"pid\""}}, "far");
  EXPECT_TRUE(Rejects(far, "controller = \"pid\"", "heading.controller",
                      {"valid: none, fixed, bc, smc, bismc"}));
}

TEST_F(ScenarioFileTest, FixedFinOnlyWithTheFixedControllerAndWithinTheServoLimit) {
  const std::string unused =
      variant("case1", "controller =", "fixed_fin_deg = 3\ncontroller =", "unused");
  EXPECT_TRUE(Rejects(unused, "fixed_fin_deg", "heading.fixed_fin_deg",
                      {"only used with controller = \"fixed\""}));
  const std::string beyond = edit("turning", {{"fixed_fin_deg", "45.0"}}, "beyond");
  EXPECT_TRUE(Rejects(beyond, "fixed_fin_deg = 45", "heading.fixed_fin_deg",
                      {"servo.max_angle_deg", "got 45"}));
  const std::string missing = edit("turning", {{"fixed_fin_deg", ""}}, "missing");
  EXPECT_TRUE(Rejects(missing, "[heading]", "heading.fixed_fin_deg", {"missing required key"}));
}

// A gain table under the heading axis, inserted before [depth].
std::string with_gains(const std::string& table, const std::string& body) {
  return "\n" + table + "\n" + body + "\n\n[depth]\n";
}

TEST_F(ScenarioFileTest, BadGainsAreRefusedWithTheirLine) {
  struct Case {
    const char* table;
    const char* body;
    const char* key;
    std::vector<std::string> parts;
  };
  const std::vector<Case> cases = {
      {"[heading.gains.bismc]", "k1 = 0.0", "heading.gains.bismc.k1", {"0"}},
      {"[heading.gains.smc]", "c1 = -1.0", "heading.gains.smc.c1", {"-1"}},
      {"[heading.gains.bismc]",
       "kk1 = 1.0",
       "heading.gains.bismc.kk1",
       {"unknown", "did you mean 'k1'?"}},
      {"[heading.gains.bismc]", "k1 = \"one\"", "heading.gains.bismc.k1", {"expected a number"}},
      {"[heading.gains.bc]", "k1 = inf", "heading.gains.bc.k1", {"finite"}},
      {"[heading.gains]", "k1 = 1.0", "heading.gains.k1", {"unknown controller family 'k1'"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.body);
    const std::string path = variant("case1", "\n[depth]\n", with_gains(c.table, c.body));
    EXPECT_TRUE(Rejects(path, c.body, c.key, c.parts));
  }
  // Depth gains too; a zero or negative gain is refused as not positive.
  const std::string depth =
      variant("case1", "\n[metrics]", "\n[depth.gains.bismc]\nouter_c1 = -2.0\n\n[metrics]", "d");
  try {
    (void)load_scenario(depth);
    ADD_FAILURE() << "did not throw";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), depth);
    EXPECT_EQ(error.key(), "depth.gains.bismc.outer_c1");
    EXPECT_EQ(error.line(), line_in(depth, "outer_c1"));
    const std::string message = error.what();
    EXPECT_TRUE(message.find("positive") != std::string::npos ||
                message.find("> 0") != std::string::npos)
        << message;
  }
}

TEST_F(ScenarioFileTest, GainTableOfAnUnknownFamilySuggests) {
  const std::string path =
      variant("case1", "\n[depth]\n", with_gains("[heading.gains.bimsc]", "k1 = 1.0"));
  EXPECT_TRUE(Rejects(path, "[heading.gains.bimsc]", "heading.gains.bimsc",
                      {"did you mean 'bismc'?", "bc, smc, bismc"}));
  const std::string none =
      variant("case1", "\n[depth]\n", with_gains("[heading.gains.none]", "k1 = 1.0"), "none");
  EXPECT_TRUE(
      Rejects(none, "[heading.gains.none]", "heading.gains.none", {"unknown controller family"}));
}

TEST_F(ScenarioFileTest, GoodGainsAreKept) {
  const std::string path =
      variant("case1", "\n[depth]\n", with_gains("[heading.gains.bc]", "k1 = 2.5"));
  const Scenario s = load_scenario(path);
  EXPECT_DOUBLE_EQ(s.heading.gains.of<control::BcHeadingGains>().k1, 2.5);
  EXPECT_DOUBLE_EQ(s.heading.gains.of<control::BcHeadingGains>().k2,
                   control::BcHeadingGains{}.k2);  // the rest: Table 2
  Scenario switched = s;
  select_controller_family(switched, ControllerType::bc, ControllerType::smc);
  EXPECT_EQ(switched.heading.type, ControllerType::bc);
  EXPECT_DOUBLE_EQ(switched.heading.gains.of<control::BcHeadingGains>().k1,
                   2.5);  // the override travels with the family
  EXPECT_EQ(switched.depth.type, ControllerType::smc);
  EXPECT_DOUBLE_EQ(switched.depth.gains.of<control::SmcDepthGains>().c1,
                   control::SmcDepthGains{}.c1);
}

// --- other limits --------------------------------------------------------------------------------

TEST_F(ScenarioFileTest, MetricWindowsMustBeOrdered) {
  for (const char* window : {"[120, 0]", "[0]", "[-5, 10]", "[10, 10]", "[0, 50, 120]"}) {
    SCOPED_TRACE(window);
    const std::string path = edit("case1", {{"heading_window_s", window}});
    EXPECT_TRUE(Rejects(path, "heading_window_s", "metrics.heading_window_s",
                        {"[start, end] with 0 ≤ start < end"}));
  }
  for (const char* fraction : {"0", "1.5", "-0.5"}) {
    SCOPED_TRACE(fraction);
    const std::string path = edit("case1", {{"asse_tail_fraction", fraction}});
    EXPECT_TRUE(Rejects(path, "asse_tail_fraction", "metrics.asse_tail_fraction", {"(0, 1]"}));
  }
}

TEST_F(ScenarioFileTest, RpmWithinTheThrusterLimit) {
  const std::string path = edit("case1", {{"rpm", "5000"}});
  EXPECT_TRUE(Rejects(path, "rpm = 5000", "propulsion.rpm", {"thruster.max_rpm", "got 5000"}));
  const std::string reverse = edit("case1", {{"rpm", "-1200"}}, "reverse");
  EXPECT_DOUBLE_EQ(load_scenario(reverse).propeller_rpm, -1200);
}

TEST_F(ScenarioFileTest, InitialPitchAwayFromTheSingularity) {
  const std::string path = variant("turning", "u_r_mps =", "theta_deg = 85\nu_r_mps =");
  EXPECT_TRUE(Rejects(path, "theta_deg", "initial.theta_deg", {"±80°"}));
}

TEST_F(ScenarioFileTest, MessageFormatIsFileLineKeyWhat) {
  const std::string path = edit("case1", {{"duration_s", "-1"}});
  const int line = line_in(path, "duration_s = -1");
  try {
    (void)load_scenario(path);
    ADD_FAILURE() << "did not throw";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              path + ":" + std::to_string(line) +
                  ": key 'timing.duration_s': must be a finite number > 0, got -1");
  }
}

TEST(ScenarioTest, ValidateScenarioChecksAScenarioBuiltInCode) {
  Scenario s = test::open_loop_scenario(10.0);
  EXPECT_NO_THROW(validate_scenario(s));
  s.timing.plant_step_s = 0.02;
  s.timing.control_period_s = 0.02;
  s.timing.log_period_s = 0.02;
  EXPECT_TRUE(FailsWith([&] { validate_scenario(s); }, "", 0, "timing.plant_step_s",
                        {"too large", "servo.time_constant_s"}));
  s = test::open_loop_scenario(10.0);
  s.timing.control_period_s = std::nan("");
  EXPECT_TRUE(FailsWith([&] { validate_scenario(s); }, "", 0, "timing.control_period_s",
                        {"finite number > 0"}));
  s = test::open_loop_scenario(10.0);
  s.current.model = CurrentModel::constant;
  s.current.speed_mps = 9;
  EXPECT_TRUE(FailsWith([&] { validate_scenario(s); }, "", 0, "current.speed_mps", {"[0, 5] m/s"}));
}

}  // namespace
}  // namespace auvsim

// The registry of scenario parameters by name (sim/scenario_parameters.hpp).
namespace auvsim {
namespace {

TEST(ScenarioParametersTest, EveryParameterRoundTripsAndReachesItsField) {
  const Scenario base = load_scenario(test::source_path("data/scenarios/case4.toml"));
  std::set<std::string> names;
  for (const ScenarioParameter& p : scenario_parameters()) {
    EXPECT_TRUE(names.insert(p.name).second) << "duplicate " << p.name;
    if (p.is_choice() && p.choices.size() < 2) continue;  // nothing else to choose
    Scenario s = base;
    const double before = get_scenario_parameter(s, p.name);
    // A choice moves to another index, a real number to another value.
    const double value = p.is_choice()                       ? (before == 0 ? 1 : 0)
                         : p.name == "seed"                  ? before + 7
                         : before == 0 || std::isnan(before) ? 0.25
                                                             : before * 1.5;
    set_scenario_parameter(s, p.name, value);
    EXPECT_NEAR(get_scenario_parameter(s, p.name), value, 1e-12 * std::abs(value)) << p.name;
    // Every other parameter is unchanged.
    for (const ScenarioParameter& q : scenario_parameters()) {
      if (q.name == p.name) continue;
      const double a = q.get(s), b = q.get(base);
      EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << p.name << " changed " << q.name;
    }
  }
  EXPECT_GT(names.size(), 100u);
}

TEST(ScenarioParametersTest, EveryEntryHasItsDefaultWithinItsRange) {
  const Scenario defaults;
  for (const ScenarioParameter& p : scenario_parameters()) {
    if (p.name.starts_with("vehicle.")) {
      EXPECT_TRUE(std::isnan(p.default_value)) << p.name << ": a vehicle has no defaults";
      continue;
    }
    EXPECT_TRUE(p.default_value == p.get(defaults) ||
                (std::isnan(p.default_value) && std::isnan(p.get(defaults))))
        << p.name;
    if (!p.is_choice() && !std::isnan(p.default_value)) {
      EXPECT_TRUE(p.range.contains(p.default_value)) << p.name << " " << p.range.describe();
    }
  }
  const ScenarioParameter* k1 = find_scenario_parameter("heading.gains.bismc.k1");
  ASSERT_NE(k1, nullptr);
  EXPECT_EQ(k1->default_value, 2);      // Table 2
  EXPECT_FALSE(k1->range.contains(0));  // > 0, as its table says
  EXPECT_EQ(find_scenario_parameter("timing.plant_step_s")->default_value, 0.01);
}

TEST(ScenarioParametersTest, NamesFollowTheFilesAndUnitsConvert) {
  Scenario s = load_scenario(test::source_path("data/scenarios/case2.toml"));
  EXPECT_DOUBLE_EQ(get_scenario_parameter(s, "current.heading_deg"), 45.0);
  set_scenario_parameter(s, "current.heading_deg", 90.0);
  EXPECT_DOUBLE_EQ(s.current.heading_rad, std::numbers::pi / 2);
  set_scenario_parameter(s, "heading.gains.bismc.k1", 3.5);
  EXPECT_EQ(s.heading.gains.of<control::BismcHeadingGains>().k1, 3.5);
  set_scenario_parameter(s, "vehicle.hydro.X_udot", -1.25);
  EXPECT_EQ(s.vehicle.hydro.X_udot, -1.25);
  set_scenario_parameter(s, "heading.controller",
                         scenario_parameter_choice("heading.controller", "smc"));
  EXPECT_EQ(s.heading.type, ControllerType::smc);
}

TEST(ScenarioParametersTest, BadNamesAndChoicesAreRefusedWithWhatIsValid) {
  Scenario s;
  try {
    set_scenario_parameter(s, "heading.gains.bismc.kk1", 1.0);
    FAIL() << "no error";
  } catch (const InvalidParameterError& e) {
    EXPECT_EQ(e.error().key, "heading.gains.bismc.kk1");
    EXPECT_NE(std::string(e.what()).find("heading.gains.bismc.k1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(set_scenario_parameter(s, "heading.controller", 7), InvalidParameterError);
  EXPECT_THROW(set_scenario_parameter(s, "seed", -1), InvalidParameterError);
  EXPECT_THROW(set_scenario_parameter(s, "seed", 1.5), InvalidParameterError);
  try {
    (void)scenario_parameter_choice("current.model", "random");
    FAIL() << "no error";
  } catch (const InvalidParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("random_speed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace auvsim

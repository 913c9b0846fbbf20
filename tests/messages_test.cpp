// Messages a user acts on: a range error shows the value it refused, a file that cannot be
// read says why (not "syntax error"), and a divergence can name its scenario file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/io/vehicle_file.hpp"
#include "file_edit_support.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

/// The message of the error `validate_scenario` throws for `s` ("" when it does not throw).
std::string validation_message(const Scenario& s) {
  try {
    validate_scenario(s);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

struct RangeCase {
  const char* name;
  std::function<void(Scenario&)> edit;
  const char* key;
  const char* value;  ///< as the message must show it
};

TEST(MessagesTest, EveryRangeErrorShowsTheValueItRefused) {
  const auto current = [](CurrentModel model) {
    return [model](Scenario& s) {
      s.current.model = model;
      s.current.speed_mps = 0.3;
    };
  };
  const RangeCase cases[] = {
      {"current start", [](Scenario& s) { s.current.start_s = -3; }, "current.start_s", "got -3"},
      {"current speed",
       [&](Scenario& s) {
         current(CurrentModel::constant)(s);
         s.current.speed_mps = 7.5;
       },
       "current.speed_mps", "got 7.5"},
      {"current heading",
       [&](Scenario& s) {
         current(CurrentModel::constant)(s);
         s.current.heading_rad = std::nan("");
       },
       "current.heading_deg", "got nan"},
      {"current elevation",
       [&](Scenario& s) {
         current(CurrentModel::constant)(s);
         s.current.elevation_rad = deg_to_rad(120);
       },
       "current.elevation_deg", "got 120"},
      {"current amplitude",
       [&](Scenario& s) {
         current(CurrentModel::varying_direction)(s);
         s.current.heading_amplitude_rad = INFINITY;
       },
       "current.heading_amplitude_deg", "got inf"},
      {"current speed std",
       [&](Scenario& s) {
         current(CurrentModel::random_speed)(s);
         s.current.speed_std_mps = -0.25;
       },
       "current.speed_std_mps", "got -0.25"},
      {"current sample period",
       [&](Scenario& s) {
         current(CurrentModel::random_speed)(s);
         s.current.correlation_time_s = 0.5;
         s.current.sample_period_s = 2;
       },
       "current.sample_period_s", "(0.5 s), got 2 s"},
      {"prefilter", [](Scenario& s) { s.guidance.heading_prefilter.time_constant_s = -1.5; },
       "heading.reference.prefilter_time_constant_s", "got -1.5"},
      {"metric window",
       [](Scenario& s) {
         s.metrics.heading_start_s = 8;
         s.metrics.heading_end_s = 4;
       },
       "metrics.heading_window_s", "got [8, 4]"},
      {"asse tail", [](Scenario& s) { s.metrics.asse_tail_fraction = 1.5; },
       "metrics.asse_tail_fraction", "got 1.5"},
      {"initial pitch", [](Scenario& s) { s.initial.theta_rad = deg_to_rad(85); },
       "initial.theta_deg", "got 85°"},
      {"initial depth", [](Scenario& s) { s.initial.z_m = std::nan(""); }, "initial.z_m",
       "got nan"},
  };
  for (const RangeCase& c : cases) {
    Scenario s = test::open_loop_scenario(10.0);
    c.edit(s);
    const std::string message = validation_message(s);
    EXPECT_NE(message.find(std::string("key '") + c.key + "'"), std::string::npos)
        << c.name << ": " << message;
    EXPECT_NE(message.find(c.value), std::string::npos) << c.name << ": " << message;
  }
}

TEST(MessagesTest, FileThatCannotBeReadSaysWhyNotSyntax) {
  const fs::path dir = fs::temp_directory_path() / "auvsim_messages_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "file") << "x";
  const auto message_of = [](const std::string& path) -> std::string {
    try {
      (void)load_vehicle(path);
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  };
  // A path through a file, and a file whose reading fails even for root.
  for (const auto& [path, reason] :
       {std::pair<std::string, std::string>{(dir / "file" / "v.toml").string(), "Not a directory"},
        {"/proc/self/mem", "Input/output error"}}) {
    const std::string message = message_of(path);
    EXPECT_EQ(message, path + ": could not be read: " + reason);
    EXPECT_EQ(message.find("syntax"), std::string::npos) << message;
  }
  EXPECT_EQ(message_of((dir / "missing.toml").string()),
            (dir / "missing.toml").string() + ": file not found");
}

TEST(MessagesTest, DivergenceNamesTheScenarioFileOnceKnown) {
  const SimulationError error(12.5, "theta", "pitch reached 86°");
  EXPECT_STREQ(error.what(), "at t = 12.5 s, theta: pitch reached 86°");
  const SimulationError located = error.in_file("case9.toml");
  EXPECT_STREQ(located.what(), "case9.toml: at t = 12.5 s, theta: pitch reached 86°");
  EXPECT_EQ(located.file(), "case9.toml");
  EXPECT_EQ(located.situation(), "at t = 12.5 s, theta: pitch reached 86°");
  EXPECT_EQ(located.time_s(), 12.5);
  EXPECT_EQ(located.variable(), "theta");
}

}  // namespace
}  // namespace auvsim

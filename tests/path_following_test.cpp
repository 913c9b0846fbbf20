// Path following (guidance/path.hpp, path_following.hpp and the LOS, ILOS and ALOS laws):
// the path's rules, the closed loop's invariants (no current: on the line to rounding; a
// mirrored path and current: the mirrored track bit for bit), each law's predicted steady
// state under a cross current (docs/guidance.md), switching, and bad input in files.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "auvsim/control/factory.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/guidance/guidance_registry.hpp"
#include "auvsim/guidance/path.hpp"
#include "auvsim/io/outputs.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/sim/scenario_parameters.hpp"
#include "auvsim/sim/simulate.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

const std::string kLine = "data/scenarios/paths/sprite200-line-cross-current.toml";

Scenario line_scenario(const std::string& law, double current_mps) {
  Scenario s = load_scenario(test::source_path(kLine));
  set_scenario_parameter(s, "guidance.law", scenario_parameter_choice("guidance.law", law));
  s.current.speed_mps = current_mps;
  if (current_mps == 0) s.current.model = CurrentModel::none;
  return s;
}

/// The index of a guidance log field of a run.
std::size_t field(const SimulationResult& r, const std::string& name) {
  for (std::size_t i = 0; i < r.guidance_fields.size(); ++i) {
    if (r.guidance_fields[i].name == name) return i;
  }
  ADD_FAILURE() << "no field " << name;
  return 0;
}

double last(const SimulationResult& r, const std::string& name) {
  return r.trace.back().guidance_log.values[field(r, name)];
}

TEST(PathTest, RefusesWhatCannotBeFollowed) {
  Path path;
  path.waypoints = {{0, 0, 5}};
  EXPECT_EQ(check_path(path)->key, "waypoints_m");
  path.waypoints = {{0, 0, 5}, {100, 0, 5}, {100, 0, 20}};
  auto e = check_path(path);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->key, "waypoints_m[2]");
  EXPECT_NE(e->message.find("vertical leg"), std::string::npos) << e->message;
  path.waypoints = {{0, 0, 5}, {100, std::nan(""), 5}};
  EXPECT_EQ(check_path(path)->key, "waypoints_m[1]");
  path.waypoints = {{0, 0, 5}, {100, 0, 5}, {100, 30, 5}};
  path.following.acceptance_radius_m = 16;
  e = check_path(path);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->key, "acceptance_radius_m");
  EXPECT_NE(e->message.find("half the shortest leg, 15 m"), std::string::npos) << e->message;
  path.following.acceptance_radius_m = 0;
  EXPECT_EQ(check_path(path)->key, "acceptance_radius_m");
  path.following.acceptance_radius_m = 15;
  EXPECT_FALSE(check_path(path));
}

TEST(PathTest, GeometryIsSignedToStarboardAndDepthFollowsTheLeg) {
  Path path;
  path.waypoints = {{0, 0, 0}, {100, 0, 20}};
  const LegGeometry g = leg_geometry(path, 0, 25, 3, 9);
  EXPECT_DOUBLE_EQ(g.along_track_m, 25);
  EXPECT_DOUBLE_EQ(g.cross_track_m, 3);  // east of a leg due north: starboard
  EXPECT_DOUBLE_EQ(g.path_depth_m, 5);
  EXPECT_DOUBLE_EQ(g.vertical_track_m, 4);
  const LegGeometry west = leg_geometry(path, 0, 25, -3, 5);
  EXPECT_DOUBLE_EQ(west.cross_track_m, -3);
}

TEST(PathTest, LawnmowerAlternatesAndTurnsToTheGivenSide) {
  const Path p = lawnmower_path({0, 0, 10}, 0, 3, 200, 40, TurnDirection::starboard);
  ASSERT_EQ(p.waypoints.size(), 6u);
  const std::vector<std::pair<double, double>> expected{{0, 0},  {200, 0}, {200, 40},
                                                        {0, 40}, {0, 80},  {200, 80}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(p.waypoints[i].x_m, expected[i].first, 1e-12) << i;
    EXPECT_NEAR(p.waypoints[i].y_m, expected[i].second, 1e-12) << i;
    EXPECT_EQ(p.waypoints[i].z_m, 10);
  }
  const Path port = lawnmower_path({0, 0, 10}, 0, 2, 200, 40, TurnDirection::port);
  EXPECT_NEAR(port.waypoints[2].y_m, -40, 1e-12);
}

TEST(PathFollowingTest, WithoutCurrentEveryLawStaysOnTheLine) {
  for (const std::string law : {"los", "ilos", "alos", "alos3d"}) {
    const SimulationResult r = simulate(line_scenario(law, 0));
    const std::size_t y = field(r, "cross_track_m");
    double worst = 0;
    for (const LogRecord& rec : r.trace)
      worst = std::max(worst, std::abs(rec.guidance_log.values[y]));
    EXPECT_LE(worst, 1e-12) << law;
    ASSERT_TRUE(r.path);
    EXPECT_LE(r.path->cross_track_max_m, 1e-12) << law;
  }
}

TEST(PathFollowingTest, MirroredPathAndCurrentGiveTheMirroredTrackBitForBit) {
  for (const std::string law : {"los", "ilos", "alos", "alos3d"}) {
    Scenario a = line_scenario(law, 0.5);
    a.guidance.path.waypoints = {{0, 0, 10}, {400, 150, 10}, {700, -50, 10}};
    a.current.heading_rad = deg_to_rad(70);
    a.timing.duration_s = 250;
    Scenario b = a;
    for (Waypoint& w : b.guidance.path.waypoints) w.y_m = -w.y_m;
    b.current.heading_rad = -a.current.heading_rad;
    const SimulationResult ra = simulate(a);
    const SimulationResult rb = simulate(b);
    ASSERT_EQ(ra.trace.size(), rb.trace.size());
    for (std::size_t k = 0; k < ra.trace.size(); ++k) {
      ASSERT_EQ(ra.trace[k].vehicle.x_m, rb.trace[k].vehicle.x_m) << law << " tick " << k;
      ASSERT_EQ(ra.trace[k].vehicle.y_m, -rb.trace[k].vehicle.y_m) << law << " tick " << k;
      ASSERT_EQ(ra.trace[k].vehicle.psi_rad, -rb.trace[k].vehicle.psi_rad) << law << " tick " << k;
    }
    EXPECT_EQ(ra.path->switch_times_s, rb.path->switch_times_s) << law;
  }
}

// Under a constant cross current c⊥ at the speed U through the water (docs/guidance.md):
// LOS settles at y_e* = Δ c⊥ / √(U² − c⊥²); ILOS at y_e* = 0 with κ y_int* = that value;
// ALOS at y_e* = 0 with β̂* = asin(c⊥ / U), the crab angle the vehicle flies.
TEST(PathFollowingTest, SteadyStatesUnderACrossCurrentAreThoseTheLawsPredict) {
  const double c = 0.5, delta = 20;
  {
    const SimulationResult r = simulate(line_scenario("los", c));
    const double u = r.trace.back().vehicle.u_r_mps;
    const double predicted = delta * c / std::sqrt(u * u - c * c);
    EXPECT_NEAR(last(r, "cross_track_m"), predicted, 1e-3 * predicted);
    EXPECT_NEAR(r.path->legs.back().steady_cross_track_m, predicted, 2e-3 * predicted);
  }
  {
    const SimulationResult r = simulate(line_scenario("ilos", c));
    const double u = r.trace.back().vehicle.u_r_mps;
    const double shift = delta * c / std::sqrt(u * u - c * c);
    EXPECT_NEAR(last(r, "cross_track_m"), 0, 0.05);
    EXPECT_NEAR(0.25 * last(r, "cross_track_integral_m"), shift, 0.02 * shift);
  }
  {
    const SimulationResult r = simulate(line_scenario("alos", c));
    const double u = r.trace.back().vehicle.u_r_mps;
    const double crab_deg = rad_to_deg(std::asin(c / u));
    EXPECT_NEAR(last(r, "cross_track_m"), 0, 1e-3);
    EXPECT_NEAR(last(r, "crab_estimate_deg"), crab_deg, 0.01);
    EXPECT_NEAR(last(r, "crab_angle_deg"), crab_deg, 1e-3);
  }
}

TEST(PathFollowingTest, SwitchesOncePerWaypointWhereTheRuleSays) {
  for (const WaypointSwitching rule : {WaypointSwitching::along_track, WaypointSwitching::circle}) {
    Scenario s = line_scenario("alos", 0);
    s.guidance.path = lawnmower_path({0, 0, 10}, 0, 3, 200, 40, TurnDirection::starboard);
    s.guidance.path.following.switching = rule;
    s.guidance.path.following.acceptance_radius_m = 10;
    s.timing.duration_s = 600;
    s.timing.log_period_s = s.timing.control_period_s;
    const SimulationResult r = simulate(s);
    ASSERT_TRUE(r.path);
    const std::size_t leg = field(r, "leg");
    std::vector<double> switches;
    for (std::size_t k = 1; k < r.trace.size(); ++k) {
      const double before = r.trace[k - 1].guidance_log.values[leg];
      const double now = r.trace[k].guidance_log.values[leg];
      ASSERT_TRUE(now == before || now == before + 1) << "tick " << k;
      if (now == before + 1) {
        switches.push_back(r.trace[k].time_s);
        // The rule holds at the switch and did not one tick before.
        const Path& p = s.guidance.path;
        const auto at = [&](std::size_t i) {
          const VehicleLog& v = r.trace[i].vehicle;
          const LegGeometry g =
              leg_geometry(p, static_cast<std::size_t>(before), v.x_m, v.y_m, v.z_m);
          return reached_leg_end(p, static_cast<std::size_t>(before), g, v.x_m, v.y_m);
        };
        EXPECT_TRUE(at(k));
        EXPECT_FALSE(at(k - 1));
      }
    }
    ASSERT_EQ(switches.size(), 4u);
    ASSERT_EQ(r.path->switch_times_s.size(), 5u) << "every waypoint after the first, once";
    for (std::size_t i = 0; i < switches.size(); ++i) {
      EXPECT_EQ(r.path->switch_times_s[i], switches[i]);
    }
    EXPECT_EQ(r.path->waypoints_reached, 5u);
    EXPECT_EQ(r.path->completion_time_s, r.path->switch_times_s.back());
    EXPECT_EQ(r.path->legs.size(), 5u);
  }
}

TEST(PathFollowingTest, SummaryCarriesThePathAndItsMetrics) {
  const Scenario s = line_scenario("los", 0.5);
  const SimulationResult r = simulate(s);
  const std::string json = summary_to_json(s, r.metrics, {}, &*r.path);
  for (const char* key : {"\"path\"", "\"waypoints_m\"", "\"cross_track_rms_m\"",
                          "\"steady_cross_track_m\"", "\"completion_time_s\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
}

// 3-D ALOS steers the pitch itself: on a descending line without current it holds both the
// horizontal and the vertical track, through BISMC's inner loop or BC's pitch steps.
TEST(PathFollowingTest, Alos3dHoldsADescendingLineInBothPlanesThroughThePitchLoop) {
  for (const char* depth : {"bismc", "bc"}) {
    Scenario s = line_scenario("alos3d", 0);
    s.guidance.path.waypoints = {{0, 0, 5}, {900, 0, 50}};  // 2.9° down
    s.initial.z_m = 5;
    s.depth.type = *parse_controller_type(depth);
    s.timing.duration_s = 300;
    const SimulationResult r = simulate(s);
    EXPECT_LE(std::abs(last(r, "cross_track_m")), 1e-12) << depth;
    EXPECT_LT(std::abs(last(r, "vertical_track_m")), 0.05) << depth;
    EXPECT_LT(r.path->vertical_track_rms_m, 1.0) << depth;
    // The depth law tracked the guidance's θ_d: the logged pitch reference is set.
    EXPECT_TRUE(std::isfinite(r.trace.back().theta_reference_rad)) << depth;
  }
}

TEST(PathFollowingTest, Alos3dRefusesADepthLawWithoutAPitchLoop) {
  Scenario s = line_scenario("alos3d", 0);
  s.depth.type = ControllerType::smc;
  try {
    validate_scenario(s);
    ADD_FAILURE() << "SMC depth accepted under alos3d";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "depth.controller") << e.what();
    EXPECT_NE(std::string(e.what()).find("choose bc, bismc"), std::string::npos) << e.what();
  }
}

// --- bad input in a scenario file: file, line, key, the value and what is valid ---

std::string line_text() {
  std::ifstream in(test::source_path(kLine));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void expect_refused(const std::string& text, const std::string& key, const std::string& part) {
  try {
    (void)load_scenario_from_text(text, test::source_path(kLine));
    ADD_FAILURE() << "accepted; expected an error on " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(PathFileTest, BadPathsAndLawParametersAreRefusedBeforeAnyRun) {
  const std::string text = line_text();
  const std::string line_table =
      "[guidance.path.line]\nstart_m = [0, 0, 10]      # NED [m]: north, east, down\n"
      "course_deg = 0\nlength_m = 1000\n";
  expect_refused(replaced(text, line_table, "waypoints_m = [[0, 0, 10]]\n"),
                 "guidance.path.waypoints_m", "at least two waypoints");
  expect_refused(replaced(text, line_table, "waypoints_m = [[0, 0, 10], [0, 0, 30]]\n"),
                 "guidance.path.waypoints_m[1]", "vertical leg");
  expect_refused(replaced(text, line_table, "waypoints_m = [[0, 0, 10], [100, nan, 10]]\n"),
                 "guidance.path.waypoints_m[1][1]", "finite");
  expect_refused(replaced(text, line_table, "waypoints_m = [[0, 0, 10], [100, 10]]\n"),
                 "guidance.path.waypoints_m[1]", "three numbers");
  expect_refused(replaced(text, "acceptance_radius_m = 10", "acceptance_radius_m = 0"),
                 "guidance.path.acceptance_radius_m", "> 0");
  expect_refused(replaced(text, "length_m = 1000", "length_m = 15"),
                 "guidance.path.acceptance_radius_m", "half the shortest leg");
  expect_refused(
      replaced(text, "[guidance.los]\nlookahead_m = 20", "[guidance.los]\nlookahead_m = 0"),
      "guidance.los.lookahead_m", "> 0");
  expect_refused(replaced(text, "[guidance.los]\nlookahead_m = 20",
                          "[guidance.los]\nlookahead_m = 20\nkappa = 0.3"),
                 "guidance.los.kappa", "unknown");
  expect_refused(replaced(text, "law = \"ilos\"", "law = \"schedule\""), "guidance.path",
                 "does not follow a path");
  expect_refused(replaced(text, "[heading]\ncontroller = \"bismc\"",
                          "[heading]\ncontroller = \"bismc\"\n[heading.reference]\ntimes_s = [0]"),
                 "heading.reference.times_s", "follows [guidance.path]");
}

TEST(PathFileTest, APathLawWithoutAPathIsRefused) {
  Scenario s = test::paper_case(1, "bismc");
  s.guidance.law = "alos";
  try {
    validate_scenario(s);
    ADD_FAILURE() << "accepted a path law without a path";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "guidance.path") << e.what();
    EXPECT_NE(std::string(e.what()).find("give [guidance.path]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace auvsim

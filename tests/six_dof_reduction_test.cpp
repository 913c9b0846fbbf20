// The 6-DOF model with roll locked and the Sprite 200's coefficients (roll_locked_sprite200: no
// fin forces, diagonal added mass, the paper's V² fin law) is the paper's 5-DOF plant: its
// derivative equals the plant's to round-off, and the paper's four cases run through the same
// Simulator and Autopilot give the same trace and metrics to round-off. So the 6-DOF model
// carries the reproduction's physics, and the reproduction (still on the 5-DOF plant) does not
// move.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "auvsim/analysis/manoeuvre_figures.hpp"
#include "auvsim/analysis/metrics.hpp"
#include "auvsim/control/factory.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/io/six_dof_vehicle_file.hpp"
#include "auvsim/model/six_dof_model.hpp"
#include "auvsim/model/sprite200.hpp"
#include "auvsim/sim/manoeuvre.hpp"
#include "auvsim/sim/simulate.hpp"
#include "auvsim/sim/simulator.hpp"
#include "auvsim/sim/six_dof_closed_loop.hpp"
#include "auvsim/sim/trace_recorder.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

using test::source_path;

/// The 6-DOF state of a 5-DOF plant state (φ = p = 0).
SixDofModel::State six_dof_state(const PlantState& s) {
  SixDofModel::State x{};
  x[k6X] = s[kX], x[k6Y] = s[kY], x[k6Z] = s[kZ];
  x[k6Theta] = s[kTheta], x[k6Psi] = s[kPsi];
  x[k6U] = s[kUr], x[k6V] = s[kVr], x[k6W] = s[kWr];
  x[k6Q] = s[kQ], x[k6R] = s[kR];
  x[kSixDofRudder] = s[kRudder], x[kSixDofStern] = s[kElevator];
  return x;
}

void expect_close(double six_dof, double five_dof, double scale, const std::string& what) {
  EXPECT_NEAR(six_dof, five_dof, 1e-12 * (std::abs(five_dof) + scale)) << what;
}

TEST(SixDofReductionTest, TheDerivativeIsTheSprite200PlantsToRoundOff) {
  for (const char* file :
       {"data/vehicles/sprite200.toml", "data/vehicles/sprite200-corrected.toml"}) {
    const Vehicle sprite = load_vehicle(source_path(file));
    const SixDofModel six_dof(roll_locked_sprite200(sprite), sprite);
    std::mt19937_64 random(20261216);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (int trial = 0; trial < 200; ++trial) {
      PlantState s{};
      s[kX] = 10 * unit(random), s[kY] = 10 * unit(random), s[kZ] = 5 + unit(random);
      s[kTheta] = 0.5 * unit(random), s[kPsi] = 3 * unit(random);
      s[kUr] = 1.5 + 0.5 * unit(random), s[kVr] = 0.3 * unit(random), s[kWr] = 0.3 * unit(random);
      s[kQ] = 0.3 * unit(random), s[kR] = 0.3 * unit(random);
      s[kRudder] = 0.4 * unit(random), s[kElevator] = 0.4 * unit(random);
      const PlantInput input{0.5 * unit(random), 0.5 * unit(random), 5 + 2 * unit(random)};
      const Vector3 current{0.3 * unit(random), 0.3 * unit(random), 0.05 * unit(random)};
      const PlantState d5 = plant_derivative(sprite, s, input, current);
      const SixDofModel::State d6 = six_dof.derivative(six_dof_state(s), input, current);
      const SixDofModel::State expected = six_dof_state(d5);
      for (int i = 0; i < kSixDofModelStateSize; ++i) {
        expect_close(d6[i], expected[i], 1.0,
                     std::string(file) + " " + std::string(SixDofModel::state_layout()[i].name));
      }
      EXPECT_EQ(d6[k6Phi], 0.0);
      EXPECT_EQ(d6[k6P], 0.0);
    }
  }
}

TEST(SixDofReductionTest, ThePapersFourCasesRunTheSameToRoundOff) {
  for (int c = 1; c <= 4; ++c) {
    const std::string file = source_path("data/scenarios/case" + std::to_string(c) + ".toml");
    SCOPED_TRACE(file);
    const Scenario scenario = load_scenario(file);
    const SimulationResult five_dof = simulate(scenario);

    BasicSimulator<SixDofModel> simulator(
        SixDofModel(roll_locked_sprite200(scenario.vehicle), scenario.vehicle), scenario.current,
        scenario.seed, scenario.autopilot_config(), scenario.timing, scenario.initial,
        scenario.autopilot_vehicle ? &*scenario.autopilot_vehicle : nullptr, scenario.sensors);
    MetricsAccumulator metrics(metrics_spec(scenario), static_cast<double>(simulator.ticks()) *
                                                           scenario.timing.control_period_s);
    TraceRecorder trace(scenario.timing.log_stride(), simulator.ticks() + 1);
    simulator.add_sink(metrics);
    simulator.add_sink(trace);
    simulator.run();
    const std::vector<LogRecord> six_dof_trace = trace.take();

    ASSERT_EQ(six_dof_trace.size(), five_dof.trace.size());
    // The closed loop amplifies round-off a little over 20 000 ticks; 1e-9 of each value's
    // scale is still far below any effect (a coefficient changed by 1e-6 moves them more).
    for (std::size_t k = 0; k < six_dof_trace.size(); k += 500) {
      const VehicleLog& a = six_dof_trace[k].vehicle;
      const VehicleLog& b = five_dof.trace[k].vehicle;
      EXPECT_NEAR(a.x_m, b.x_m, 1e-9 * (1 + std::abs(b.x_m))) << "tick " << k;
      EXPECT_NEAR(a.y_m, b.y_m, 1e-9 * (1 + std::abs(b.y_m))) << "tick " << k;
      EXPECT_NEAR(a.z_m, b.z_m, 1e-9 * (1 + std::abs(b.z_m))) << "tick " << k;
      EXPECT_NEAR(a.psi_rad, b.psi_rad, 1e-9) << "tick " << k;
      EXPECT_NEAR(a.theta_rad, b.theta_rad, 1e-9) << "tick " << k;
      EXPECT_NEAR(a.rudder_rad, b.rudder_rad, 1e-9) << "tick " << k;
      EXPECT_NEAR(a.elevator_rad, b.elevator_rad, 1e-9) << "tick " << k;
      EXPECT_EQ(a.phi_rad, 0.0);
    }
    const std::vector<double> a = run_metric_values(metrics.result());
    const std::vector<double> b = run_metric_values(five_dof.metrics);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (std::isnan(b[i])) {
        EXPECT_TRUE(std::isnan(a[i])) << run_metric_fields()[i].name;
        continue;
      }
      EXPECT_NEAR(a[i], b[i], 1e-9 * (1 + std::abs(b[i]))) << run_metric_fields()[i].name;
    }
  }
}

/// The smallest and largest pitch [rad] of a trace from `from_s` on.
std::pair<double, double> pitch_range(const std::vector<LogRecord>& trace, double from_s) {
  double lo = 1e9, hi = -1e9;
  for (const LogRecord& r : trace) {
    if (r.time_s < from_s) continue;
    lo = std::min(lo, r.vehicle.theta_rad);
    hi = std::max(hi, r.vehicle.theta_rad);
  }
  return {lo, hi};
}

TEST(SixDofControlTest, ThePapersControllersOnRemus100) {
  // The paper's Case 1 schedules and gains with REMUS-100 as the plant: the controllers read
  // its 5-DOF view; the plant has roll, the off-diagonal masses and the fin forces they do not
  // know of, is directionally unstable with its fins fixed, and its fins stop at 13.6°.
  const SixDofVehicle remus = load_six_dof_vehicle(source_path("data/vehicles/remus100.toml"));
  const double deg = 3.14159265358979323846 / 180;
  for (const char* family : {"bc", "smc", "bismc"}) {
    SCOPED_TRACE(family);
    Scenario scenario = load_scenario(source_path("data/scenarios/case1.toml"));
    scenario.heading.type = scenario.depth.type = *parse_controller_type(family);
    scenario = with_six_dof_plant(scenario, remus);
    const SimulationResult run = simulate_six_dof(scenario, remus);
    // Heading: every family settles on every step, rolling little.
    EXPECT_LT(run.metrics.heading_deg.ASSE, 0.05);
    double largest_roll = 0;
    for (const LogRecord& r : run.trace) {
      largest_roll = std::max(largest_roll, std::abs(r.vehicle.phi_rad));
    }
    EXPECT_LT(largest_roll, 0.1) << "rad";
    EXPECT_GT(largest_roll, 1e-4) << "the 6-DOF plant does roll";
    EXPECT_NEAR(run.trace[12000].vehicle.psi_rad, 10 * deg, 1 * deg) << "the last step by 120 s";
    EXPECT_EQ(scenario.vehicle.servo.max_angle_rad, remus.servo.max_angle_rad);
    // Depth (the last step, to −20 m, from 150 s): SMC holds it; BC and BISMC end in a pitch
    // limit cycle against the fin limit (a characterisation: docs/remus100.md).
    const auto [lo, hi] = pitch_range(run.trace, 170);
    if (std::string(family) == "smc") {
      EXPECT_LT(hi - lo, 1 * deg);
      EXPECT_NEAR(run.trace.back().vehicle.z_m, -20, 0.1);
    } else {
      EXPECT_GT(hi - lo, 40 * deg);
    }
  }
}

TEST(SixDofControlTest, TheRemus100GainsEndThePitchLimitCycleInEveryCase) {
  // data/scenarios/remus100/caseN.toml name REMUS-100 as their plant and carry the gains of the
  // study in scripts/remus100_gains.py (chosen on Case 1 only). With them every family settles
  // in depth, Case 1 without current to within a degree of pitch, and in the currents (Cases
  // 2-4, not used to choose) BC and BISMC no longer swing over ±20° against the fin limit.
  const double deg = 3.14159265358979323846 / 180;
  for (int case_number = 1; case_number <= 4; ++case_number) {
    const std::string file =
        source_path("data/scenarios/remus100/case" + std::to_string(case_number) + ".toml");
    const Scenario loaded = load_scenario_with_plant(file);
    ASSERT_TRUE(loaded.six_dof_plant.has_value()) << file;
    for (const char* family : {"bc", "smc", "bismc"}) {
      SCOPED_TRACE(file + " " + family);
      Scenario scenario = loaded;
      scenario.heading.type = scenario.depth.type = *parse_controller_type(family);
      const SimulationResult run = simulate_six_dof(scenario, *loaded.six_dof_plant);
      const auto [lo, hi] = pitch_range(run.trace, 180);
      EXPECT_LT(hi - lo, (case_number == 1 ? 1 : 10) * deg);
      EXPECT_NEAR(run.trace.back().vehicle.z_m, -20, case_number == 1 ? 0.5 : 1.0);
      EXPECT_LT(run.metrics.elevator.saturated_fraction, 0.15);
      EXPECT_NEAR(run.trace[12000].vehicle.psi_rad, 10 * deg, 2 * deg) << "the last heading step";
    }
  }
}

TEST(SixDofControlTest, AZigZagHoldingDepthSwitchesOnTheTickAndMirrorsExactly) {
  // The 20/20 zig-zag through the Simulator, SMC holding depth: the rudder reverses on the
  // autopilot tick at which the heading change reaches ±20°, the depth holds, port-first is the
  // exact mirror image of starboard-first, and the figures are those of the reference driver's
  // zig-zag under the same servo and fin limit to a few per cent.
  const SixDofVehicle remus = load_six_dof_vehicle(source_path("data/vehicles/remus100.toml"));
  const double deg = 3.14159265358979323846 / 180;
  DepthControlConfig depth;
  depth.type = ControllerType::smc;
  const ManoeuvreSettings settings = ManoeuvreSettings::realistic();
  const ManoeuvreRun a = run_zigzag_holding_depth(remus, 20 * deg, 20 * deg, 60, depth, settings);
  const ManoeuvreRun b = run_zigzag_holding_depth(remus, -20 * deg, 20 * deg, 60, depth, settings);
  ASSERT_GE(a.switch_times_s.size(), 4u);
  ASSERT_EQ(a.switch_times_s, b.switch_times_s);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t k = 0; k < a.trace.size(); ++k) {
    EXPECT_EQ(a.trace[k].psi_rad, -b.trace[k].psi_rad) << k;
    EXPECT_EQ(a.trace[k].y_m, -b.trace[k].y_m) << k;
    EXPECT_EQ(a.trace[k].phi_rad, -b.trace[k].phi_rad) << k;
    EXPECT_EQ(a.trace[k].rudder_rad, -b.trace[k].rudder_rad) << k;
    EXPECT_EQ(a.trace[k].z_m, b.trace[k].z_m) << k;
    EXPECT_EQ(a.trace[k].theta_rad, b.trace[k].theta_rad) << k;
  }
  // Each switch is the first tick at or beyond the switch angle, alternately ±.
  double sign = 1;
  for (const double t : a.switch_times_s) {
    const auto at = std::find_if(a.trace.begin(), a.trace.end(),
                                 [t](const ManoeuvreSample& s) { return s.t_s == t; });
    ASSERT_NE(at, a.trace.end());
    ASSERT_NE(at, a.trace.begin());
    EXPECT_GE(sign * at->psi_rad, 20 * deg) << t;
    EXPECT_LT(sign * std::prev(at)->psi_rad, 20 * deg) << t;
    sign = -sign;
  }
  double depth_error = 0;
  for (const ManoeuvreSample& s : a.trace) {
    depth_error = std::max(depth_error, std::abs(s.z_m - settings.initial_depth_m));
  }
  EXPECT_LT(depth_error, 0.5) << "m";
  const ZigZagFigures held =
      zigzag_figures(a.trace, a.switch_times_s, 20 * deg, ZigZagPlane::horizontal);
  const ManoeuvreRun driver =
      run_zigzag(SixDofRigidBody(remus), 20 * deg, 20 * deg, ZigZagPlane::horizontal, 60, settings);
  const ZigZagFigures reference =
      zigzag_figures(driver.trace, driver.switch_times_s, 20 * deg, ZigZagPlane::horizontal);
  EXPECT_NEAR(held.first_overshoot_rad, reference.first_overshoot_rad,
              0.05 * reference.first_overshoot_rad);
  EXPECT_NEAR(held.period_s, reference.period_s, 0.05 * reference.period_s);
  EXPECT_THROW(run_zigzag_holding_depth(remus, 0, 20 * deg, 60, depth, settings),
               InvalidParameterError);
  EXPECT_THROW(run_zigzag_holding_depth(remus, 20 * deg, 0, 60, depth, settings),
               InvalidParameterError);
}

TEST(SixDofControlTest, ASpiralHoldingDepthMatchesTheDriversSpiral) {
  // The spiral's sweep in one Simulator run, SMC holding depth, against the driver's spiral with
  // its pitch hold (realistic conditions both): the same steady yaw rates, the same hysteresis
  // (the printed set turns at 0° of rudder, to the side it came from), the depth held.
  const SixDofVehicle remus = load_six_dof_vehicle(source_path("data/vehicles/remus100.toml"));
  const double deg = 3.14159265358979323846 / 180;
  const std::vector<double> rudders{20 * deg, 5 * deg, 0, -5 * deg, -20 * deg, -5 * deg, 0};
  DepthControlConfig depth;
  depth.type = ControllerType::smc;
  const ManoeuvreSettings settings = ManoeuvreSettings::realistic();
  double deviation = 0;
  const std::vector<SpiralPoint> held =
      run_spiral_holding_depth(remus, rudders, 60, 20, depth, settings, deviation);
  const std::vector<SpiralPoint> driver =
      run_spiral(SixDofRigidBody(remus), rudders, 60, 20, settings);
  ASSERT_EQ(held.size(), rudders.size());
  for (std::size_t i = 0; i < held.size(); ++i) {
    EXPECT_EQ(held[i].rudder_rad, rudders[i]);
    EXPECT_NEAR(held[i].yaw_rate_radps, driver[i].yaw_rate_radps,
                0.01 * std::abs(driver[i].yaw_rate_radps))
        << i;
  }
  EXPECT_LT(held[2].yaw_rate_radps, -1 * deg) << "from +20°, still turning at 0°";
  EXPECT_GT(held[6].yaw_rate_radps, 1 * deg) << "from −20°, the other way at 0°";
  EXPECT_LT(deviation, 0.05) << "m";
  EXPECT_THROW(run_spiral_holding_depth(remus, rudders, 60.005, 20, depth, settings, deviation),
               InvalidParameterError);
  EXPECT_THROW(run_spiral_holding_depth(remus, rudders, 20, 60, depth, settings, deviation),
               InvalidParameterError);
}

TEST(SixDofControlTest, AScenarioFileNamingA6DofVehicleGivesThePlantAndItsView) {
  const std::string file = source_path("data/scenarios/remus100/case1.toml");
  const Scenario loaded = load_scenario_with_plant(file);
  ASSERT_TRUE(loaded.six_dof_plant.has_value());
  const SixDofVehicle remus = load_six_dof_vehicle(source_path("data/vehicles/remus100.toml"));
  EXPECT_EQ(loaded.six_dof_plant->name, remus.name);
  // The autopilot reads the plant's 5-DOF view at the scenario's rpm.
  const Vehicle view = autopilot_view(remus, loaded.propeller_rpm);
  EXPECT_EQ(loaded.vehicle.name, view.name);
  EXPECT_EQ(loaded.vehicle.servo.max_angle_rad, remus.servo.max_angle_rad);
  EXPECT_EQ(loaded.vehicle.body.mass_kg, view.body.mass_kg);
  // The same file through the paper's case and --vehicle gives the same run: one path.
  Scenario paper = load_scenario(source_path("data/scenarios/case1.toml"));
  paper = with_six_dof_plant(paper, remus);
  Scenario shipped = loaded;
  paper.heading = shipped.heading;
  paper.depth = shipped.depth;
  const SimulationResult a = simulate_six_dof(shipped, *loaded.six_dof_plant);
  const SimulationResult b = simulate_six_dof(paper, remus);
  EXPECT_EQ(run_metric_values(a.metrics), run_metric_values(b.metrics));
  // A Sprite 200 scenario has no 6-DOF plant; load_scenario refuses a 6-DOF one, saying why.
  EXPECT_FALSE(load_scenario_with_plant(source_path("data/scenarios/case1.toml")).six_dof_plant);
  // One value: the loaded scenario runs on its plant through simulate() alone.
  EXPECT_EQ(run_metric_values(simulate(shipped).metrics), run_metric_values(a.metrics));
  try {
    (void)load_scenario(file);
    ADD_FAILURE() << "load_scenario took a 6-DOF vehicle";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "vehicle");
    EXPECT_NE(std::string(error.what()).find("6-DOF"), std::string::npos) << error.what();
  }
}

TEST(SixDofControlTest, ATurnHoldingDepthThroughTheSimulatorMatchesTheManoeuvreDriver) {
  // Two independent paths to the same turn: sim/manoeuvre.hpp's own RK4 with the sampled pitch
  // hold, and the Simulator with the Autopilot's SMC depth controller. Both hold the depth to
  // millimetres, so the steady turn must agree.
  const SixDofVehicle remus = load_six_dof_vehicle(source_path("data/vehicles/remus100.toml"));
  const SixDofRigidBody body(remus);
  const ManoeuvreSettings settings = ManoeuvreSettings::realistic();
  const double rudder = -10 * 3.14159265358979323846 / 180;
  const TurningCircleFigures driver =
      turning_circle_figures(run_turning_circle(body, rudder, 300, settings).trace, 240, 300);
  DepthControlConfig smc;
  smc.type = ControllerType::smc;
  const ManoeuvreRun simulated =
      run_turning_circle_holding_depth(remus, rudder, 300, smc, settings);
  const TurningCircleFigures loop = turning_circle_figures(simulated.trace, 240, 300);
  EXPECT_NEAR(loop.turning_radius_m, driver.turning_radius_m, 0.01 * driver.turning_radius_m);
  EXPECT_NEAR(loop.steady_yaw_rate_radps, driver.steady_yaw_rate_radps,
              0.01 * std::abs(driver.steady_yaw_rate_radps));
  EXPECT_NEAR(loop.steady_speed_mps, driver.steady_speed_mps, 0.01 * driver.steady_speed_mps);
  EXPECT_NEAR(loop.tactical_diameter_m, driver.tactical_diameter_m,
              0.01 * driver.tactical_diameter_m);
  double depth_error = 0;
  for (const ManoeuvreSample& s : simulated.trace) {
    depth_error = std::max(depth_error, std::abs(s.z_m - settings.initial_depth_m));
  }
  EXPECT_LT(depth_error, 0.05);
  EXPECT_LT(simulated.trace.back().rudder_rad, 0) << "in the vehicle's convention";
  // BISMC holding depth in the same turn falls into a pitch limit cycle (characterisation).
  DepthControlConfig bismc;
  bismc.type = ControllerType::bismc;
  // Not the roll: a roll-locked REMUS does the same.
  SixDofVehicle locked = remus;
  locked.roll_locked = true;
  for (const SixDofVehicle* plant : {&remus, static_cast<const SixDofVehicle*>(&locked)}) {
    const ManoeuvreRun cycling =
        run_turning_circle_holding_depth(*plant, rudder, 300, bismc, settings);
    double lo = 1e9, hi = -1e9;
    for (const ManoeuvreSample& s : cycling.trace) {
      if (s.t_s < 240) continue;
      lo = std::min(lo, s.theta_rad);
      hi = std::max(hi, s.theta_rad);
    }
    EXPECT_GT(hi - lo, 0.7) << "rad, roll locked: " << plant->roll_locked;
  }
  EXPECT_THROW(run_turning_circle_holding_depth(remus, rudder, 300, DepthControlConfig{}, settings),
               InvalidParameterError);
}

}  // namespace
}  // namespace auvsim

// The 6-DOF model with roll locked and the Sprite 200's coefficients (roll_locked_sprite200: no
// fin forces, diagonal added mass, the paper's V² fin law) is the paper's 5-DOF plant: its
// derivative equals the plant's to round-off, and the paper's four cases run through the same
// Simulator and Autopilot give the same trace and metrics to round-off. So the 6-DOF model
// carries the reproduction's physics, and the reproduction (still on the 5-DOF plant) does not
// move.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "auvsim/analysis/metrics.hpp"
#include "auvsim/control/factory.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/io/six_dof_vehicle_file.hpp"
#include "auvsim/model/six_dof_model.hpp"
#include "auvsim/model/sprite200.hpp"
#include "auvsim/sim/simulate.hpp"
#include "auvsim/sim/simulator.hpp"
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

TEST(SixDofControlTest, ThePapersControllersHoldHeadingAndDepthOnRemus100) {
  // The paper's Case 1 schedules and gains with REMUS-100 as the plant: the controllers read
  // its 5-DOF view; the plant has roll, the off-diagonal masses and the fin forces they do not
  // know of, and is directionally unstable with its fins fixed. Each family still settles on
  // every heading step, rolls little, and brings the depth toward the last step.
  const SixDofVehicle remus = load_six_dof_vehicle(source_path("data/vehicles/remus100.toml"));
  for (const char* family : {"bc", "smc", "bismc"}) {
    SCOPED_TRACE(family);
    Scenario scenario = load_scenario(source_path("data/scenarios/case1.toml"));
    scenario.heading.type = scenario.depth.type = *parse_controller_type(family);
    scenario = with_six_dof_plant(scenario, remus);
    const SimulationResult run = simulate_six_dof(scenario, remus);
    EXPECT_LT(run.metrics.heading_deg.ASSE, 0.05);
    double largest_roll = 0;
    for (const LogRecord& r : run.trace) {
      largest_roll = std::max(largest_roll, std::abs(r.vehicle.phi_rad));
    }
    EXPECT_LT(largest_roll, 0.1) << "rad";
    EXPECT_GT(largest_roll, 1e-4) << "the 6-DOF plant does roll";
    // The heading reference ends at 10° (from 90 s): reached within 1° by 120 s.
    const LogRecord& at_120 = run.trace[12000];
    EXPECT_NEAR(at_120.vehicle.psi_rad, 10 * 3.14159265358979323846 / 180, 0.0175);
    // Depth: the last step is −20 m (from 150 s); at 200 s within 3 m of it.
    EXPECT_NEAR(run.trace.back().vehicle.z_m, -20, 3.0);
    // The autopilot's view has the plant's fin limit: the metrics count saturation against it.
    EXPECT_EQ(scenario.vehicle.servo.max_angle_rad, remus.servo.max_angle_rad);
  }
}

}  // namespace
}  // namespace auvsim

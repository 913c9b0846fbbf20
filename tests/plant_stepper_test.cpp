// The plant apart from its autopilot (sim/plant.hpp): stepped from outside with the commands
// the closed loop gave, it retraces the closed loop bit for bit; a snapshot restored gives the
// same future twice.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "auvsim/sim/plant.hpp"
#include "auvsim/sim/simulator.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

using test::paper_case;

bool same_log(const VehicleLog& a, const VehicleLog& b) {
  const std::array<double, 17> av = test::vehicle_log_values(a), bv = test::vehicle_log_values(b);
  return std::memcmp(av.data(), bv.data(), sizeof av) == 0;  // bits, not values
}

/// What the closed loop logged at each tick: the vehicle and the commands it sent.
struct Recorded {
  std::vector<VehicleLog> vehicle;
  std::vector<ActuatorCommand> commands;
};

class CommandRecorder final : public TickSink {
 public:
  CommandRecorder(Recorded& out, double rpm) : out_(out), rpm_(rpm) {}
  void on_tick(const LogRecord& r) override {
    out_.vehicle.push_back(r.vehicle);
    out_.commands.push_back({r.rudder_command_rad, r.elevator_command_rad, rpm_});
  }

 private:
  Recorded& out_;
  double rpm_;
};

TEST(PlantStepperTest, SteppedFromOutsideWithTheLoopsCommandsItRetracesTheLoopBitForBit) {
  for (const int number : {2, 4}) {  // a switch-on inside a step; a random current
    Scenario s = paper_case(number, "bismc");
    s.timing.duration_s = 60;
    s.timing.plant_step_s = 0.005;  // two substeps per tick
    Simulator loop = make_simulator(s);
    Recorded recorded;
    CommandRecorder recorder(recorded, s.propeller_rpm);
    loop.add_sink(recorder);
    loop.run();

    Plant plant = make_plant(s);
    ASSERT_EQ(plant.ticks() + 1, recorded.commands.size());
    for (std::size_t k = 0; k < recorded.commands.size(); ++k) {
      const Measurement m = plant.measure();
      ASSERT_TRUE(same_log(plant.model().log(plant.state(), m), recorded.vehicle[k]))
          << "case " << number << ", tick " << k;
      if (k + 1 < recorded.commands.size()) plant.step(recorded.commands[k]);
    }
    EXPECT_TRUE(plant.done());
    EXPECT_EQ(plant.state(), loop.state());
    EXPECT_THROW(plant.step(recorded.commands.back()), std::logic_error);
  }
}

TEST(PlantStepperTest, ASnapshotRestoredGivesTheSameHundredStepsTwice) {
  Scenario s = paper_case(4, "smc");
  s.sensors.heading_white_rad = 0.01;  // the sensed measurement depends on the tick too
  Plant plant = make_plant(s);
  const ActuatorCommand command{0.1, -0.05, s.propeller_rpm};
  for (int k = 0; k < 250; ++k) plant.step(command);
  const Plant::Snapshot snapshot = plant.snapshot();

  const auto hundred_steps = [&] {
    std::vector<double> out;
    for (int k = 0; k < 100; ++k) {
      const Measurement sensed = plant.sensed(plant.measure());
      out.push_back(sensed.psi_rad);
      plant.step({0.2 * std::sin(0.1 * k), -0.05, s.propeller_rpm});
      out.insert(out.end(), plant.state().begin(), plant.state().end());
    }
    return out;
  };
  const std::vector<double> first = hundred_steps();
  EXPECT_EQ(plant.tick(), 350u);
  plant.restore(snapshot);
  EXPECT_EQ(plant.tick(), 250u);
  const std::vector<double> second = hundred_steps();
  ASSERT_EQ(first.size(), second.size());
  EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size() * sizeof(double)), 0);
}

TEST(PlantStepperTest, TheClosedLoopsPlantIsThePlantOfItsScenario) {
  const Scenario s = paper_case(1, "bc");
  Simulator loop = make_simulator(s);
  for (int k = 0; k < 10; ++k) loop.step();
  Plant plant = make_plant(s);
  plant.restore(loop.plant().snapshot());
  EXPECT_EQ(plant.tick(), 10u);
  EXPECT_EQ(plant.state(), loop.state());
  EXPECT_EQ(plant.time_s(), loop.time_s());
}

}  // namespace
}  // namespace auvsim

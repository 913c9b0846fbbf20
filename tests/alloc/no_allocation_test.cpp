// No heap allocation inside the step loop or a controller update. The global operator new of
// this test binary counts allocations while counting is switched on. A separate binary, so the
// replacement affects nothing else; not built under the sanitizers, which replace new
// themselves.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>

#include "auvsim/control/factory.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/sim/simulate.hpp"
#include "auvsim/sim/simulator.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace auvsim {
namespace {

long allocations_of(const auto& work) {
  g_allocations = 0;
  g_counting = true;
  work();
  g_counting = false;
  return g_allocations;
}

Scenario case_scenario(int number, const std::string& family) {
  Scenario s = load_scenario((std::filesystem::path(AUVSIM_SOURCE_DIR) / "data/scenarios" /
                              ("case" + std::to_string(number) + ".toml"))
                                 .string());
  const ControllerType type = *parse_controller_type(family);
  select_controller_family(s, type, type);
  return s;
}

TEST(NoAllocationTest, ControllerUpdatesDoNotAllocate) {
  for (const char* family : {"bc", "smc", "bismc"}) {
    const Scenario s = case_scenario(1, family);
    auto heading = make_heading_controller(s.heading, s.vehicle);
    auto depth = make_depth_controller(s.depth, s.vehicle);
    Measurement m;
    m.u_mps = 2.5;
    const long count = allocations_of([&] {
      for (int k = 0; k < 1000; ++k) {
        m.time_s = k * 0.01;
        m.psi_rad = 0.001 * k;
        m.z_m = -0.01 * k;
        heading->update(m, {0.35, 0, 0}, 0.01);
        depth->update(m, {-10, 0, 0}, 0.01);
      }
    });
    EXPECT_EQ(count, 0) << family;
  }
}

TEST(NoAllocationTest, AutopilotUpdatesDoNotAllocate) {
  for (const char* family : {"bc", "smc", "bismc"}) {
    Scenario s = case_scenario(1, family);
    s.guidance.heading_prefilter.time_constant_s = 2.0;
    Autopilot autopilot(s.autopilot_config(), s.vehicle);
    Measurement m;
    m.u_mps = 2.5;
    const long count = allocations_of([&] {
      for (int k = 0; k < 1000; ++k) {
        m.time_s = k * 0.01;
        m.psi_rad = 0.001 * k;
        m.z_m = -0.01 * k;
        (void)autopilot.update(m);
      }
    });
    EXPECT_EQ(count, 0) << family;
  }
}

// The allocations of a run do not grow with its length: set-up (controllers, the reserved
// trace, the current path) allocates, the step loop does not.
TEST(NoAllocationTest, StepLoopDoesNotAllocate) {
  for (int number : {1, 4}) {
    Scenario short_run = case_scenario(number, "bismc");
    Scenario long_run = short_run;
    short_run.timing.duration_s = 20;
    long_run.timing.duration_s = 200;
    const long a = allocations_of([&] { (void)simulate(short_run); });
    const long b = allocations_of([&] { (void)simulate(long_run); });
    EXPECT_EQ(a, b) << "case " << number;
  }
}

}  // namespace
}  // namespace auvsim

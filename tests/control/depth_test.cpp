// Closed-loop tests of the depth controllers on a longitudinal plant (paper eqs. 6, 7 in the
// vertical plane, surge speed through the water held at u_r = 2.5 m/s):
//   ż = −u_r sin θ + w_r cos θ + w_c,  θ̇ = q
//   (m − Z_ẇ) ẇ_r = Z_uq u_r q + Z_ww w_r|w_r| + Z_qq q|q| + Z_uw u_r w_r + m u_r q
//   I_q q̇ = f_M(u_r, w_r, q, θ) + τ_fin,  τ_fin = K u_r² δ,  δ̇ = (δ_cmd − δ)/T, |δ| ≤ 30°
// with an optional vertical current w_c (down) that the controllers do not know: they see the
// absolute body velocity u = u_r − w_c sin θ, w = w_r + w_c cos θ. The fin authority K is that
// of data/vehicles/sprite200.toml (½ρ A C_L x = 9.72 N·m/(rad·(m/s)²)). RK4 at 1 ms, control
// every 5 ms.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "../test_support.hpp"
#include "auvsim/control/bc.hpp"
#include "auvsim/control/bismc.hpp"
#include "auvsim/control/common.hpp"
#include "auvsim/control/smc.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/sim/simulate.hpp"

namespace {

using namespace auvsim;
using namespace auvsim::control;

// The shipped Table 1 vehicle: the controllers use its inertias and N/M coefficients.
Vehicle table1_vehicle() { return auvsim::test::sprite200(); }

constexpr double kControlDt = 0.005;
constexpr int kSubsteps = 5;
// Elevator and servo of the same vehicle, so the test plant and the controllers agree.
const Vehicle kVehicle = table1_vehicle();
const double kFinK = kVehicle.elevator.moment_coefficient(kVehicle.body.water_density_kg_m3);
const double kFinMax = kVehicle.servo.max_angle_rad;
const double kServoT = kVehicle.servo.time_constant_s;

struct LongitudinalPlant {
  Vehicle v = table1_vehicle();
  PitchModel pitch = PitchModel::from(v);
  double u_r = 2.5;
  double w_c = 0;             // vertical current, down positive [m/s]
  std::array<double, 5> x{};  // z, θ, q, w_r, δ

  std::array<double, 5> rate(const std::array<double, 5>& s, double cmd) const {
    const double z_dot = -u_r * std::sin(s[1]) + s[3] * std::cos(s[1]) + w_c;
    const auto& h = v.hydro;
    const double q = s[2], w = s[3];
    const double w_dot = (h.Z_uq * u_r * q + h.Z_ww * w * std::abs(w) + h.Z_qq * q * std::abs(q) +
                          h.Z_uw * u_r * w + v.body.mass_kg * u_r * q) /
                         v.heave_mass();
    const double fin = kFinK * u_r * u_r * s[4];
    const double q_dot = (pitch.moment(u_r, w, q, s[1]) + fin) / pitch.inertia;
    double d_dot = (cmd - s[4]) / kServoT;
    if ((s[4] >= kFinMax && d_dot > 0) || (s[4] <= -kFinMax && d_dot < 0)) d_dot = 0;
    return {z_dot, q, q_dot, w_dot, d_dot};
  }
  void step(double tau_cmd, double dt) {
    const double cmd = std::clamp(tau_cmd / (kFinK * u_r * u_r), -kFinMax, kFinMax);
    const double h = dt / kSubsteps;
    for (int i = 0; i < kSubsteps; ++i) {
      auto add = [](std::array<double, 5> a, const std::array<double, 5>& b, double f) {
        for (int j = 0; j < 5; ++j) a[j] += f * b[j];
        return a;
      };
      const auto k1 = rate(x, cmd);
      const auto k2 = rate(add(x, k1, 0.5 * h), cmd);
      const auto k3 = rate(add(x, k2, 0.5 * h), cmd);
      const auto k4 = rate(add(x, k3, h), cmd);
      for (int j = 0; j < 5; ++j) x[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
      x[4] = std::clamp(x[4], -kFinMax, kFinMax);
    }
  }
  Measurement measure(double t) const {
    Measurement m;
    m.time_s = t;
    m.z_m = x[0];
    m.theta_rad = x[1];
    m.q_radps = x[2];
    m.u_mps = u_r - w_c * std::sin(x[1]);
    m.w_mps = x[3] + w_c * std::cos(x[1]);
    return m;
  }
};

struct DepthRun {
  std::vector<double> tau, z, theta, theta_d, theta_d_rate, integral;
  double max_abs_theta = 0;
};

DepthRun simulate(DepthController& controller, double z_d, double duration_s, double w_c = 0) {
  LongitudinalPlant plant;
  plant.w_c = w_c;
  DepthRun run;
  ReferenceSample ref;
  ref.value = z_d;
  const int ticks = static_cast<int>(std::lround(duration_s / kControlDt));
  auto* bismc = dynamic_cast<BismcDepthController*>(&controller);
  for (int k = 0; k < ticks; ++k) {
    const Measurement m = plant.measure(k * kControlDt);
    const double tau = controller.update(m, ref, kControlDt);
    run.tau.push_back(tau);
    run.z.push_back(m.z_m);
    run.theta.push_back(m.theta_rad);
    run.theta_d.push_back(controller.pitch_reference_rad());
    if (bismc != nullptr) {
      run.theta_d_rate.push_back(bismc->pitch_reference_rate());
      run.integral.push_back(bismc->depth_integral());
    }
    run.max_abs_theta = std::max(run.max_abs_theta, std::abs(m.theta_rad));
    plant.step(tau, kControlDt);
  }
  run.z.push_back(plant.x[0]);
  return run;
}

std::vector<std::unique_ptr<DepthController>> all_depth_controllers() {
  const Vehicle v = table1_vehicle();
  std::vector<std::unique_ptr<DepthController>> out;
  out.push_back(std::make_unique<BcDepthController>(v));
  out.push_back(std::make_unique<SmcDepthController>(v));
  for (PitchRateMethod method :
       {PitchRateMethod::zero, PitchRateMethod::filtered, PitchRateMethod::analytic}) {
    BismcDepthGains g;
    g.theta_d_rate = method;
    out.push_back(std::make_unique<BismcDepthController>(v, g));
  }
  return out;
}

TEST(DepthBismc, OuterLoopSignIsNedConsistent) {
  // z positive down. At z = 0 with z_d = −10 m the vehicle is 10 m too deep (z_e = +10): it
  // must pitch nose-up (θ_d > 0), since ż ≈ −u θ then makes z decrease. And the reverse.
  BismcDepthController c(table1_vehicle());
  Measurement m;
  m.u_mps = 2.5;
  ReferenceSample ref;
  ref.value = -10;
  c.update(m, ref, kControlDt);
  EXPECT_DOUBLE_EQ(c.pitch_reference_rad(), deg_to_rad(30));
  c.reset();
  ref.value = 10;
  c.update(m, ref, kControlDt);
  EXPECT_DOUBLE_EQ(c.pitch_reference_rad(), -deg_to_rad(30));

  // Closed loop: commanded to −10 m the vehicle rises (z decreases) and nose-up pitch does it.
  BismcDepthController d(table1_vehicle());
  const DepthRun run = simulate(d, -10.0, 5.0);
  EXPECT_LT(run.z.back(), -3.0);
  EXPECT_GT(run.theta[600], deg_to_rad(20));
}

TEST(DepthBismc, PitchReferenceSaturatesAndTheIntegralDoesNotWindUp) {
  for (double limit_deg : {30.0, 15.0}) {
    SCOPED_TRACE(limit_deg);
    BismcDepthGains g;
    g.theta_limit_deg = limit_deg;
    BismcDepthController c(table1_vehicle(), g);
    const DepthRun run = simulate(c, -10.0, 60.0);
    const double limit = deg_to_rad(limit_deg);
    // θ_d sits exactly at the limit from the first tick until the error is small, and the
    // integral is frozen there (it starts at zero, so it stays exactly zero).
    std::size_t k = 0;
    double unfrozen = 0;  // what ∫z_e would have become without anti-windup
    while (k < run.theta_d.size() && run.theta_d[k] == limit) {
      EXPECT_EQ(run.integral[k], 0.0);
      unfrozen += (run.z[k] + 10.0) * kControlDt;
      ++k;
    }
    ASSERT_GT(k, 1000u);        // at least 5 s of saturated descent (10 m at ≤ 1.25 m/s)
    EXPECT_GT(unfrozen, 20.0);  // without anti-windup the integral would be > 20 m·s
    for (double th : run.theta_d) ASSERT_LE(std::abs(th), limit + 1e-15);
    // After the limited phase the integral stays modest (a fraction of a m·s) and the vehicle
    // settles: 0.01 m after 60 s (slowest mode: outer c1 = 1/s, inner c2 = 0.5/s).
    double max_integral = 0;
    for (double i : run.integral) max_integral = std::max(max_integral, std::abs(i));
    EXPECT_LT(max_integral, 1.0);
    EXPECT_NEAR(run.z.back(), -10.0, 0.01);
  }
}

TEST(DepthControllers, EachConvergesToAStep) {
  for (auto& controller : all_depth_controllers()) {
    auto* bismc = dynamic_cast<BismcDepthController*>(controller.get());
    // θ̇_d = 0 (method 0) is left out: with the paper's gains the ISMC outer loop (gain about
    // (E1/M1 + P1 + c1) ≈ 6/s) is faster than the pitch loop (k1 = 1.5/s); without the
    // feed-forward θ̇_d the inner loop lags, the fins saturate, ∫q_e winds up and the depth
    // settles into a ±0.7 m limit cycle on this plant (docs/controllers.md, "θ̇_d").
    if (bismc != nullptr && bismc->gains().theta_d_rate == PitchRateMethod::zero) continue;
    SCOPED_TRACE(
        std::string(controller->name()) +
        (bismc ? " theta_d_rate=" + std::to_string(static_cast<int>(bismc->gains().theta_d_rate))
               : ""));
    const DepthRun run = simulate(*controller, -10.0, 80.0);
    // 10 m at ≈ 1.25 m/s takes ≈ 8 s; every law settles well within the remaining 70 s.
    EXPECT_NEAR(run.z.back(), -10.0, 0.01);
  }
}

TEST(DepthControllers, BcAndSmcRespectTheSharedPitchLimit) {
  // BC and SMC bound the depth error they use so that the pitch they settle at while limited
  // is the pitch limit. The vehicle can overshoot that settled pitch only by the transient of
  // the pitch loop: 2° of margin.
  const Vehicle v = table1_vehicle();
  for (double limit_deg : {30.0, 20.0}) {
    SCOPED_TRACE(limit_deg);
    BcDepthGains bc_gains;
    bc_gains.theta_limit_deg = limit_deg;
    SmcDepthGains smc_gains;
    smc_gains.theta_limit_deg = limit_deg;
    BcDepthController bc(v, bc_gains);
    SmcDepthController smc(v, smc_gains);
    const DepthRun bc_run = simulate(bc, -10.0, 40.0);
    const DepthRun smc_run = simulate(smc, -10.0, 40.0);
    EXPECT_LT(rad_to_deg(bc_run.max_abs_theta), limit_deg + 2.0);
    EXPECT_LT(rad_to_deg(smc_run.max_abs_theta), limit_deg + 2.0);
    // And they do use it: the descent reaches within 2° of the limit.
    EXPECT_GT(rad_to_deg(bc_run.max_abs_theta), limit_deg - 2.0);
    EXPECT_GT(rad_to_deg(smc_run.max_abs_theta), limit_deg - 2.0);
    // BC's virtual pitch is bounded by the limit; SMC has none.
    for (double th : bc_run.theta_d) ASSERT_LE(std::abs(th), deg_to_rad(limit_deg) + 1e-15);
    EXPECT_TRUE(std::isnan(smc.pitch_reference_rad()));
  }
}

TEST(DepthControllers, BcSteadyClimbPitchIsThePitchLimit) {
  // While BC's depth error is limited (ẑ_e = ±z_lim) its inner loops settle where q = 0 and
  // q̇_d = 0, so q_e = −θ_e/k3 and θ = ẑ_e (k1/u + k3 u/(1 + k2 k3)): z_lim must make that
  // θ_lim. A 40 m climb keeps the error limited for about 25 s; 10 s in, the pitch has
  // settled. (A bound derived with q_d = 0 instead gave 29.05° for 30°.)
  const Vehicle v = table1_vehicle();
  for (double limit_deg : {30.0, 20.0}) {
    for (double k3 : {2.0, 0.5}) {
      SCOPED_TRACE(std::to_string(limit_deg) + "° k3 = " + std::to_string(k3));
      BcDepthGains gains;
      gains.theta_limit_deg = limit_deg;
      gains.k3 = k3;
      BcDepthController bc(v, gains);
      const DepthRun run = simulate(bc, -40.0, 12.0);
      const auto at_10s = static_cast<std::size_t>(std::lround(10.0 / kControlDt));
      ASSERT_GT(std::abs(run.z[at_10s] + 40.0), 10.0) << "the error must still be limited";
      EXPECT_NEAR(rad_to_deg(std::abs(run.theta[at_10s])), limit_deg, 0.05);
    }
  }
}

TEST(DepthControllers, IntegralRemovesSteadyErrorUnderVerticalCurrent) {
  // A 0.2 m/s downward current the controllers do not know. BC and SMC design their laws on
  // ż ≈ −u θ and keep a steady depth error; the integral sliding surface of BISMC removes it.
  const Vehicle v = table1_vehicle();
  BcDepthController bc(v);
  SmcDepthController smc(v);
  BismcDepthController bismc(v);
  const double w_c = 0.2;
  const DepthRun bc_run = simulate(bc, -10.0, 80.0, w_c);
  const DepthRun smc_run = simulate(smc, -10.0, 80.0, w_c);
  const DepthRun bismc_run = simulate(bismc, -10.0, 80.0, w_c);
  EXPECT_GT(std::abs(bc_run.z.back() + 10.0), 0.02);
  EXPECT_GT(std::abs(smc_run.z.back() + 10.0), 0.02);
  EXPECT_LT(std::abs(bismc_run.z.back() + 10.0), 1e-3);
}

TEST(DepthBismc, AnalyticPitchRateMatchesTheDerivativeOfThePitchReference) {
  // A 0.05 m step keeps θ_d inside the limit (θ_d(0) = (E1·0.01 + P1·0.05 + c1·0.05)/u
  // ≈ 0.1 rad), so the analytic θ̇_d must match the central difference of θ_d. The
  // difference is O(dt): the rectangle-rule integral and u̇ ≈ 0 (u here is constant) —
  // 2 % of the largest rate plus 1e-3 rad/s.
  BismcDepthGains g;
  g.theta_d_rate = PitchRateMethod::analytic;
  BismcDepthController c(table1_vehicle(), g);
  const DepthRun run = simulate(c, -0.05, 10.0);
  double max_rate = 0;
  for (double r : run.theta_d_rate) max_rate = std::max(max_rate, std::abs(r));
  ASSERT_GT(max_rate, 0.01);
  for (std::size_t k = 1; k + 1 < run.theta_d.size(); ++k) {
    ASSERT_LT(std::abs(run.theta_d[k]), deg_to_rad(30));
    const double central = (run.theta_d[k + 1] - run.theta_d[k - 1]) / (2 * kControlDt);
    ASSERT_NEAR(run.theta_d_rate[k], central, 0.02 * max_rate + 1e-3) << "tick " << k;
  }
}

TEST(DepthBismc, PitchRateMethods) {
  const Vehicle v = table1_vehicle();
  BismcDepthGains zero;
  zero.theta_d_rate = PitchRateMethod::zero;
  BismcDepthGains filtered;
  filtered.theta_d_rate = PitchRateMethod::filtered;
  filtered.theta_d_rate_tau = 0.1;
  BismcDepthController c0(v, zero), c1(v, filtered);
  const DepthRun r0 = simulate(c0, -0.05, 5.0);
  const DepthRun r1 = simulate(c1, -0.05, 5.0);
  for (double r : r0.theta_d_rate) ASSERT_EQ(r, 0.0);
  // Method 1 is the derivative of a first-order-filtered θ_d: it starts at zero (the filter
  // starts at the first θ_d) and then follows the slope of θ_d with a lag of about τ_f.
  EXPECT_EQ(r1.theta_d_rate.front(), 0.0);
  double max_rate = 0;
  for (double r : r1.theta_d_rate) max_rate = std::max(max_rate, std::abs(r));
  EXPECT_GT(max_rate, 0.01);
}

TEST(DepthControllers, ResetRestoresInitialBehaviour) {
  for (auto& controller : all_depth_controllers()) {
    SCOPED_TRACE(std::string(controller->name()));
    const DepthRun first = simulate(*controller, -10.0, 15.0, 0.1);
    controller->reset();
    const DepthRun second = simulate(*controller, -10.0, 15.0, 0.1);
    ASSERT_EQ(first.tau.size(), second.tau.size());
    for (std::size_t k = 0; k < first.tau.size(); ++k) ASSERT_EQ(first.tau[k], second.tau[k]);
  }
}

TEST(DepthSmc, OutputChattersWhileBismcIsSmooth) {
  const Vehicle v = table1_vehicle();
  SmcDepthController smc(v);
  BismcDepthController bismc(v);
  const DepthRun smc_run = simulate(smc, -2.0, 40.0, 0.1);
  const DepthRun bismc_run = simulate(bismc, -2.0, 40.0, 0.1);
  // Settled window 30–40 s: SMC's true sign switches its moment by ≈ 2·E·I_q/u per tick.
  double tv_smc = 0, tv_bismc = 0;
  for (std::size_t k = 6001; k < 8000; ++k) {
    tv_smc += std::abs(smc_run.tau[k] - smc_run.tau[k - 1]);
    tv_bismc += std::abs(bismc_run.tau[k] - bismc_run.tau[k - 1]);
  }
  EXPECT_GT(tv_smc, 1000.0);
  EXPECT_LT(tv_bismc, 1.0);
}

}  // namespace

namespace {

using namespace auvsim;
using namespace auvsim::control;

// Conditional anti-windup freezes ∫ε only on a tick where the command lies beyond what the
// actuator delivers and ε would push it further out (∫ε enters the command negatively).
TEST(BismcLoopAntiWindup, FreezesTheIntegralOnlyWhenItWouldDeepenTheSaturation) {
  BismcLoopGains g;
  g.k1 = 1.5;
  g.tau = 0.025;
  g.c = 0.5;
  g.E = 10;
  g.P = 3;
  g.M = 5;
  const auto integral_after = [&](AntiWindup mode, double rate, AchievableAcceleration range) {
    BismcLoopGains gains = g;
    gains.anti_windup = mode;
    BismcLoop loop(gains);
    loop.update(0.0, 0.0, rate, 0.01, range);  // ω_d = 0, so ε = rate
    return loop.integral();
  };
  const double rate = -0.2;  // ε < 0: s < 0, so the command is positive and ∫ε lowers s
  const AchievableAcceleration below_command{-1e-3, 1e-3};  // the command exceeds the max
  EXPECT_EQ(integral_after(AntiWindup::conditional, rate, below_command), 0.0);
  EXPECT_DOUBLE_EQ(integral_after(AntiWindup::none, rate, below_command), rate * 0.01);
  EXPECT_DOUBLE_EQ(integral_after(AntiWindup::conditional, rate, {}), rate * 0.01);
  // Saturated below (the command is under the min) with ε < 0: integrating raises the command
  // back towards the range, so it goes on.
  EXPECT_DOUBLE_EQ(integral_after(AntiWindup::conditional, rate, {1e3, 2e3}), rate * 0.01);
  EXPECT_EQ(integral_after(AntiWindup::conditional, -rate, {1e3, 2e3}), 0.0);
}

// In the paper's Case 4 the BISMC elevator sits at its stop for seconds after the large depth
// steps because ∫q_e winds up against it (Fig. 15). The conditional anti-windup, which knows
// the moment the saturated elevator delivers at the measured speed, must cut that time by more
// than half without a larger depth error.
TEST(BismcLoopAntiWindup, CutsCase4ElevatorSaturationWithoutWorseDepthTracking) {
  Scenario s = load_scenario(auvsim::test::source_path("data/scenarios/case4.toml"));
  SimulationOptions metrics_only;
  metrics_only.keep_trace = false;
  const RunMetrics paper = simulate(s, metrics_only).metrics;
  s.depth.gains.of<control::BismcDepthGains>().inner_anti_windup = AntiWindup::conditional;
  const RunMetrics guarded = simulate(s, metrics_only).metrics;
  EXPECT_LT(guarded.elevator.saturated_fraction, 0.5 * paper.elevator.saturated_fraction);
  EXPECT_LE(guarded.depth_m.IAE, paper.depth_m.IAE);
  EXPECT_LT(guarded.elevator.total_variation_degps, paper.elevator.total_variation_degps);
}

}  // namespace

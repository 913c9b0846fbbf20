// Closed-loop tests of the heading controllers on a pure yaw plant:
//   ψ̇ = r / cos θ (θ = 0 here),  I_r ṙ = f_N(u, v, r) + τ_r + d,
// with u = 2.5 m/s, v = 0, the controllers' own model f_N, and an unknown constant moment d.
// The plant is integrated with RK4 at 1 ms under the moment held over each 5 ms control tick.
#include <gtest/gtest.h>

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

namespace {

using namespace auvsim;
using namespace auvsim::control;

// The shipped Table 1 vehicle: the controllers use its inertias and N/M coefficients.
Vehicle table1_vehicle() { return auvsim::test::sprite200(); }

constexpr double kControlDt = 0.005;
constexpr int kSubsteps = 5;

struct YawPlant {
  YawModel model;
  double u = 2.5;
  double psi = 0;
  double r = 0;
  double disturbance_Nm = 0;

  double r_dot(double r_now, double tau) const {
    return (model.moment(u, 0.0, r_now) + tau + disturbance_Nm) / model.inertia;
  }
  void step(double tau, double dt) {
    const double h = dt / kSubsteps;
    for (int i = 0; i < kSubsteps; ++i) {
      // RK4 on (ψ, r); ψ̇ = r at θ = 0.
      const double k1r = r_dot(r, tau), k1p = r;
      const double k2r = r_dot(r + 0.5 * h * k1r, tau), k2p = r + 0.5 * h * k1r;
      const double k3r = r_dot(r + 0.5 * h * k2r, tau), k3p = r + 0.5 * h * k2r;
      const double k4r = r_dot(r + h * k3r, tau), k4p = r + h * k3r;
      psi += h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
      r += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    }
    psi = wrap_angle(psi);
  }
};

struct HeadingRun {
  std::vector<double> tau;
  std::vector<double> psi_error;  ///< wrapped ψ − ψ_d at each tick [rad]
  double final_error = 0;
};

HeadingRun simulate(HeadingController& controller, double psi0, double psi_d, double duration_s,
                    double disturbance_Nm = 0) {
  YawPlant plant{YawModel::from(table1_vehicle())};
  plant.psi = psi0;
  plant.disturbance_Nm = disturbance_Nm;
  HeadingRun run;
  const int ticks = static_cast<int>(std::lround(duration_s / kControlDt));
  run.tau.reserve(ticks);
  run.psi_error.reserve(ticks);
  ReferenceSample ref;
  ref.value = psi_d;
  for (int k = 0; k < ticks; ++k) {
    Measurement m;
    m.time_s = k * kControlDt;
    m.psi_rad = plant.psi;
    m.r_radps = plant.r;
    m.u_mps = plant.u;
    const double tau = controller.update(m, ref, kControlDt);
    run.tau.push_back(tau);
    run.psi_error.push_back(wrap_angle(plant.psi - psi_d));
    plant.step(tau, kControlDt);
  }
  run.final_error = wrap_angle(plant.psi - psi_d);
  return run;
}

// Total variation Σ|τ_k − τ_{k−1}| and number of sign changes of τ over [from, to) ticks.
double total_variation(const std::vector<double>& x, std::size_t from, std::size_t to) {
  double tv = 0;
  for (std::size_t k = from + 1; k < to; ++k) tv += std::abs(x[k] - x[k - 1]);
  return tv;
}
int sign_changes(const std::vector<double>& x, std::size_t from, std::size_t to) {
  int n = 0;
  for (std::size_t k = from + 1; k < to; ++k) {
    if ((x[k] > 0 && x[k - 1] < 0) || (x[k] < 0 && x[k - 1] > 0)) ++n;
  }
  return n;
}

std::vector<std::unique_ptr<HeadingController>> all_heading_controllers() {
  const Vehicle v = table1_vehicle();
  std::vector<std::unique_ptr<HeadingController>> out;
  out.push_back(std::make_unique<BcHeadingController>(v));
  out.push_back(std::make_unique<SmcHeadingController>(v));
  out.push_back(std::make_unique<BismcHeadingController>(v));
  BismcHeadingGains lyapunov;
  lyapunov.form = BismcForm::lyapunov;
  out.push_back(std::make_unique<BismcHeadingController>(v, lyapunov));
  return out;
}

TEST(HeadingControllers, EachConvergesToAStepReference) {
  for (auto& controller : all_heading_controllers()) {
    SCOPED_TRACE(std::string(controller->name()));
    const HeadingRun run = simulate(*controller, 0.0, deg_to_rad(20), 30.0);
    // Slowest mode: SMC's surface slope c1 = 1/s and BISMC's integral weight c1 = 0.5/s;
    // after 30 s every error has decayed by far more than the 0.01° asked here. SMC chatters
    // at O(dt) amplitude (≈ E·dt² per tick), far below that too.
    EXPECT_LT(std::abs(rad_to_deg(run.final_error)), 0.01);
    // No runaway on the way: the error never exceeds the initial 20° (plus 1° of overshoot).
    for (double e : run.psi_error) ASSERT_LT(std::abs(rad_to_deg(e)), 21.0);
  }
}

TEST(HeadingControllers, IntegralRemovesSteadyErrorUnderConstantMomentWhileBcKeepsOne) {
  const Vehicle v = table1_vehicle();
  const double d = 2.0;  // N·m, unknown to the controllers
  BcHeadingController bc(v);
  BismcHeadingController bismc(v);
  BismcHeadingGains lyap_gains;
  lyap_gains.form = BismcForm::lyapunov;
  BismcHeadingController bismc_lyapunov(v, lyap_gains);

  const HeadingRun bc_run = simulate(bc, 0.0, deg_to_rad(20), 60.0, d);
  const HeadingRun bismc_run = simulate(bismc, 0.0, deg_to_rad(20), 60.0, d);
  const HeadingRun lyap_run = simulate(bismc_lyapunov, 0.0, deg_to_rad(20), 60.0, d);

  // BC on the model has the equilibrium ψ_e = d / (I_r (1 + k1 k2)) (r = 0, ṙ = 0). It is
  // reached to within 1 %: the only other modes decay at k1 = 2/s, k2 = 10/s.
  const double expected = d / (v.yaw_inertia() * (1 + 2.0 * 10.0));
  EXPECT_NEAR(bc_run.final_error, expected, 0.01 * expected);
  EXPECT_GT(std::abs(bc_run.final_error), deg_to_rad(1.0));

  // The integral of r_e makes r_e → 0 and hence ψ_e → 0 (slowest mode c1 = 0.5/s: after 60 s
  // the residue is orders of magnitude below 1e-4 rad).
  EXPECT_LT(std::abs(bismc_run.final_error), 1e-4);
  EXPECT_LT(std::abs(lyap_run.final_error), 1e-4);
  // The steady moment cancels the disturbance.
  EXPECT_NEAR(bismc_run.tau.back(), -d, 1e-3);
}

TEST(HeadingControllers, SmcChattersWhileBismcIsSmooth) {
  const Vehicle v = table1_vehicle();
  SmcHeadingController smc(v);
  BismcHeadingController bismc(v);
  const HeadingRun smc_run = simulate(smc, 0.0, deg_to_rad(20), 30.0, 1.0);
  const HeadingRun bismc_run = simulate(bismc, 0.0, deg_to_rad(20), 30.0, 1.0);

  // Settled window 20–30 s (2000 ticks). SMC's true sign makes its moment jump by about
  // 2·E·I_r ≈ 45 N·m tick after tick; BISMC's boundary layer (M = 5) leaves a smooth moment.
  const std::size_t from = 4000, to = 6000;
  const double tv_smc = total_variation(smc_run.tau, from, to);
  const double tv_bismc = total_variation(bismc_run.tau, from, to);
  EXPECT_GT(tv_smc, 1000.0);
  EXPECT_LT(tv_bismc, 1e-3);
  EXPECT_GT(tv_smc, 1e6 * tv_bismc);

  // Sign switching: SMC's moment (−d ± E·I_r, with |d| < E·I_r) changes sign in a large
  // fraction of the ticks; BISMC's settles at −d and never changes sign.
  EXPECT_GT(sign_changes(smc_run.tau, from, to), 200);
  EXPECT_EQ(sign_changes(bismc_run.tau, from, to), 0);
}

TEST(HeadingControllers, ErrorIsWrappedAcrossPlusMinus180) {
  for (auto& controller : all_heading_controllers()) {
    SCOPED_TRACE(std::string(controller->name()));
    // ψ = −179°, ψ_d = 179°: the vehicle is 2° past the reference, the same as ψ = 2°,
    // ψ_d = 0. The first output must be identical (the wrap is exact at these values up to
    // rounding: 1e-9 N·m).
    Measurement m;
    m.u_mps = 2.5;
    m.psi_rad = deg_to_rad(-179);
    ReferenceSample ref;
    ref.value = deg_to_rad(179);
    controller->reset();
    const double tau_wrapped = controller->update(m, ref, kControlDt);
    m.psi_rad = deg_to_rad(2);
    ref.value = 0;
    controller->reset();
    const double tau_plain = controller->update(m, ref, kControlDt);
    EXPECT_NEAR(tau_wrapped, tau_plain, 1e-9);
    EXPECT_LT(std::abs(tau_wrapped), 100.0);

    // Closed loop: the heading takes the short way (never more than the 2° plus a small
    // overshoot away from the reference) instead of turning 358°.
    controller->reset();
    const HeadingRun run = simulate(*controller, deg_to_rad(-179), deg_to_rad(179), 20.0);
    for (double e : run.psi_error) ASSERT_LT(std::abs(rad_to_deg(e)), 2.5);
    EXPECT_LT(std::abs(rad_to_deg(run.final_error)), 0.01);
  }
}

TEST(HeadingControllers, ResetRestoresInitialBehaviour) {
  for (auto& controller : all_heading_controllers()) {
    SCOPED_TRACE(std::string(controller->name()));
    const HeadingRun first = simulate(*controller, 0.0, deg_to_rad(20), 10.0, 1.0);
    controller->reset();
    const HeadingRun second = simulate(*controller, 0.0, deg_to_rad(20), 10.0, 1.0);
    // Bitwise identical: reset() must clear every piece of state (filter, integral).
    ASSERT_EQ(first.tau.size(), second.tau.size());
    for (std::size_t k = 0; k < first.tau.size(); ++k) ASSERT_EQ(first.tau[k], second.tau[k]);
  }
}

TEST(HeadingControllers, ReferenceRateAndAccelerationAreFedForward) {
  // Track a ramp ψ_d = ω t (ω = 5°/s) with its rate and acceleration supplied: every law
  // feeds ψ̇_d forward, so the tracking error decays to (nearly) zero instead of the
  // velocity error a law without feed-forward would keep.
  const double omega = deg_to_rad(5);
  for (auto& controller : all_heading_controllers()) {
    SCOPED_TRACE(std::string(controller->name()));
    YawPlant plant{YawModel::from(table1_vehicle())};
    double last_error = 0;
    for (int k = 0; k < 4000; ++k) {
      const double t = k * kControlDt;
      Measurement m;
      m.time_s = t;
      m.psi_rad = plant.psi;
      m.r_radps = plant.r;
      m.u_mps = plant.u;
      ReferenceSample ref{wrap_angle(omega * t), omega, 0.0};
      plant.step(controller->update(m, ref, kControlDt), kControlDt);
      last_error = wrap_angle(plant.psi - omega * (t + kControlDt));
    }
    // After 20 s BC and BISMC track to 0.01° (measured: 1e-10° and 7e-4°). SMC's sampled
    // sign switching leaves a small offset of its mean (measured 0.065°): 0.1° is asked.
    const double tolerance_deg = controller->name() == "smc" ? 0.1 : 0.01;
    EXPECT_LT(std::abs(rad_to_deg(last_error)), tolerance_deg);
  }
}

TEST(HeadingBismc, LyapunovFormAddsTheIntegralTerm) {
  // With ψ_e = 0, r = 0, a constant rate integral ∫r_e ≠ 0 is only visible through the
  // −λ∫r_e term and c1∫r_e in s. Drive both forms with the same nonzero r for one tick, then
  // compare a second tick at r = 0: the difference is exactly I_r·(−λ ∫r_e).
  const Vehicle v = table1_vehicle();
  BismcHeadingGains paper_gains;
  BismcHeadingGains lyap_gains;
  lyap_gains.form = BismcForm::lyapunov;
  lyap_gains.lambda = 0.3;
  BismcHeadingController paper(v, paper_gains);
  BismcHeadingController lyap(v, lyap_gains);
  Measurement m;
  m.u_mps = 2.5;
  m.r_radps = 0.1;
  ReferenceSample ref;
  paper.update(m, ref, kControlDt);
  lyap.update(m, ref, kControlDt);
  m.r_radps = 0;
  const double tau_paper = paper.update(m, ref, kControlDt);
  const double tau_lyap = lyap.update(m, ref, kControlDt);
  const double integral = lyap.loop().integral();
  EXPECT_NEAR(integral, 0.1 * kControlDt, 1e-15);
  EXPECT_NEAR(tau_lyap - tau_paper, -v.yaw_inertia() * 0.3 * integral, 1e-12);
}

TEST(HeadingBismc, LambdaDefaultsToTwiceTheBound) {
  BismcHeadingGains g;
  g.form = BismcForm::lyapunov;
  BismcHeadingController c(table1_vehicle(), g);
  EXPECT_DOUBLE_EQ(c.gains().lambda, 0.5 / (2 * 2.0));
}

}  // namespace

namespace auvsim::control {
namespace {

// BC and SMC take ψ̇ = r by default, as the paper's design model (8–9) and BISMC do: the pitch
// then does not enter the law at all. The named option uses the kinematic r / cos θ.
TEST(HeadingControllers, BcAndSmcUseTheYawRateUnlessToldToUseTheKinematicRate) {
  const Vehicle v = auvsim::test::sprite200();
  Measurement level;
  level.u_mps = 2.5;
  level.v_mps = 0.05;
  level.psi_rad = 0.3;
  level.r_radps = 0.1;
  Measurement pitched = level;
  pitched.theta_rad = deg_to_rad(60);
  const ReferenceSample reference{0.5, 0.02, 0.0};
  for (HeadingRateRule rule : {HeadingRateRule::yaw_rate, HeadingRateRule::r_over_cos_theta}) {
    SCOPED_TRACE(kHeadingRateRuleNames[static_cast<int>(rule)]);
    BcHeadingGains bc_gains;
    bc_gains.heading_rate = rule;
    SmcHeadingGains smc_gains;
    smc_gains.heading_rate = rule;
    BcHeadingController bc(v, bc_gains);
    SmcHeadingController smc(v, smc_gains);
    const double bc_level = bc.update(level, reference, 0.01);
    const double bc_pitched = bc.update(pitched, reference, 0.01);
    const double smc_level = smc.update(level, reference, 0.01);
    const double smc_pitched = smc.update(pitched, reference, 0.01);
    if (rule == HeadingRateRule::yaw_rate) {
      EXPECT_EQ(bc_level, bc_pitched);
      EXPECT_EQ(smc_level, smc_pitched);
    } else {
      // r / cos 60° = 2r: the rate terms double (BC: −k1 ψ̇ in ȧ1; SMC: ψ̇_e in s and −c1 ψ̇_e).
      const YawModel model = YawModel::from(v);
      EXPECT_NEAR(bc_pitched - bc_level, model.inertia * (-bc_gains.k1 * level.r_radps), 1e-9);
      EXPECT_NE(smc_level, smc_pitched);
    }
  }
  EXPECT_EQ(BcHeadingGains{}.heading_rate, HeadingRateRule::yaw_rate);
  EXPECT_EQ(SmcHeadingGains{}.heading_rate, HeadingRateRule::yaw_rate);
}

}  // namespace
}  // namespace auvsim::control

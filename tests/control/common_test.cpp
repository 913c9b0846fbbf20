// The shared pieces: dynamic-surface filter, anti-windup integrator, model terms.
#include "auvsim/control/common.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"

namespace {

using namespace auvsim;
using namespace auvsim::control;

TEST(FirstOrderFilter, InitialisesToTheFirstInput) {
  FirstOrderFilter f(0.025);
  EXPECT_FALSE(f.initialised());
  EXPECT_EQ(f.sample(1.5), 1.5);
  EXPECT_EQ(f.rate(), 0.0);  // r_d(0) = a1(0): no derivative kick at start
  f.advance(0.005);
  EXPECT_EQ(f.value(), 1.5);
  f.reset();
  EXPECT_EQ(f.sample(-2.0), -2.0);
}

TEST(FirstOrderFilter, DiscretisationMatchesTheContinuousSolution) {
  // τ ẋ + x = c with x(0) = x0 has x(t) = c + (x0 − c) e^{−t/τ} and ẋ = (c − x)/τ. The
  // zero-order-hold discretisation is exact for a held input, so the samples agree to
  // rounding (1e-12), for any step length, including steps longer than τ.
  for (double dt : {0.001, 0.005, 0.02, 0.1}) {
    SCOPED_TRACE(dt);
    const double tau = 0.025, x0 = 1.0, c = 3.0;
    FirstOrderFilter f(tau);
    f.sample(x0);
    f.advance(dt);
    double t = dt;
    for (int k = 1; k <= 50; ++k) {
      const double x = f.sample(c);
      const double exact = c + (x0 - c) * std::exp(-(t - dt) / tau);
      ASSERT_NEAR(x, exact, 1e-12) << "k = " << k;
      ASSERT_NEAR(f.rate(), (c - exact) / tau, 1e-9);
      f.advance(dt);
      t += dt;
    }
  }
}

TEST(FirstOrderFilter, TracksASinusoidLikeTheContinuousFilter) {
  // Input sin(ωt), τ = 0.025 s, dt = 1 ms. The continuous steady state is
  // x = sin(ωt − φ)/√(1 + ω²τ²), φ = atan(ωτ). The zero-order hold adds a delay of dt/2,
  // so the samples agree to about ω·dt/2 = 1.5e-3 (ω = 3 rad/s); 3e-3 is asked.
  const double tau = 0.025, dt = 0.001, w = 3.0;
  FirstOrderFilter f(tau);
  const double gain = 1 / std::sqrt(1 + w * w * tau * tau), phase = std::atan(w * tau);
  for (int k = 0; k < 5000; ++k) {
    const double t = k * dt;
    const double x = f.sample(std::sin(w * t));
    if (t > 0.5) {
      ASSERT_NEAR(x, gain * std::sin(w * t - phase), 3e-3) << "t = " << t;
    }
    f.advance(dt);
  }
}

TEST(Integrator, ConditionalIntegrationAndClamping) {
  Integrator i;
  i.advance(2.0, 0.5);
  EXPECT_DOUBLE_EQ(i.value(), 1.0);
  i.advance(2.0, 0.5, +1);  // output at its upper limit, x pushes further: frozen
  EXPECT_DOUBLE_EQ(i.value(), 1.0);
  i.advance(-2.0, 0.25, +1);  // x pulls the output back out of the limit: integrates
  EXPECT_DOUBLE_EQ(i.value(), 0.5);
  i.advance(-2.0, 0.5, -1);  // at the lower limit pushing further down: frozen
  EXPECT_DOUBLE_EQ(i.value(), 0.5);
  i.reset();
  EXPECT_EQ(i.value(), 0.0);

  Integrator clamped(0.3);
  clamped.advance(1.0, 1.0);
  EXPECT_DOUBLE_EQ(clamped.value(), 0.3);
  clamped.advance(-1.0, 1.0);
  EXPECT_DOUBLE_EQ(clamped.value(), -0.3);
}

TEST(ModelTerms, YawAndPitchMomentsFollowEq7) {
  Vehicle v;
  v.body.Izz_kg_m2 = 0.8;
  v.body.Iyy_kg_m2 = 0.8;
  v.body.buoyancy_N = 107.9;
  v.body.z_B_m = 0.0296;
  v.hydro.N_rdot = -2.918;
  v.hydro.N_vv = -2.107;
  v.hydro.N_uv = -1.591;
  v.hydro.N_ur = -1.325;
  v.hydro.N_rr = -56.21;
  v.hydro.M_qdot = -2.918;
  v.hydro.M_uw = 1.591;
  v.hydro.M_qq = -112.4;
  v.hydro.M_ww = 2.107;
  v.hydro.M_uq = -1.325;

  const YawModel yaw = YawModel::from(v);
  EXPECT_DOUBLE_EQ(yaw.inertia, 0.8 + 2.918);
  const double u = 2.0, vv = -0.1, r = 0.2;
  EXPECT_DOUBLE_EQ(yaw.moment(u, vv, r),
                   -2.107 * vv * 0.1 - 1.591 * u * vv - 1.325 * u * r - 56.21 * r * 0.2);

  const double w = 0.05, q = -0.3, theta = 0.4;
  const PitchModel pitch = PitchModel::from(v);
  EXPECT_DOUBLE_EQ(pitch.inertia, 0.8 + 2.918);
  const double hydro = 1.591 * u * w - 112.4 * q * 0.3 + 2.107 * w * 0.05 - 1.325 * u * q;
  // Physical sign: nose-up pitch gives a nose-down (righting) moment.
  EXPECT_NEAR(pitch.moment(u, w, q, theta), hydro - 0.0296 * 107.9 * std::sin(theta), 1e-12);
  EXPECT_LT(pitch.moment(0, 0, 0, theta), 0.0);
  v.model.pitch_restoring_sign = PitchRestoringSign::paper_literal;
  EXPECT_NEAR(PitchModel::from(v).moment(u, w, q, theta), hydro + 0.0296 * 107.9 * std::sin(theta),
              1e-12);
}

TEST(Kinematics, YawRateAndDepthRate) {
  EXPECT_DOUBLE_EQ(yaw_angle_rate(0.1, 0.0), 0.1);
  EXPECT_NEAR(yaw_angle_rate(0.1, kPi / 3), 0.2, 1e-12);
  EXPECT_TRUE(std::isfinite(yaw_angle_rate(0.1, kPi / 2)));
  Measurement m;
  m.u_mps = 2.0;
  m.w_mps = 0.1;
  m.theta_rad = 0.5;
  EXPECT_DOUBLE_EQ(measured_depth_rate(m), -2.0 * std::sin(0.5) + 0.1 * std::cos(0.5));
  EXPECT_EQ(floored_speed(0.1), kSpeedFloor_mps);
  EXPECT_EQ(floored_speed(2.5), 2.5);
}

}  // namespace

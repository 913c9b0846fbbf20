#include "auvsim/control/bismc.hpp"

#include <cmath>
#include <string>

#include "auvsim/util.hpp"

namespace auvsim::control {

namespace {

constexpr std::string_view kFormMeaning = "0 = paper form, 1 = lyapunov form";

// Validates the form option and resolves the lyapunov-form λ (NaN: twice the bound c/(4 k1)).
// Returns the loop gains; throws InputError naming the key on any problem.
BismcLoopGains loop_gains(const GainOrigin& origin, std::string_view prefix, std::string_view c_key,
                          double k1, double tau, double c, double E, double P, double M,
                          double form, double& lambda) {
  const std::string p(prefix);
  origin.require_choice(p + "form", form, {0, 1}, kFormMeaning);
  BismcLoopGains g;
  g.k1 = k1;
  g.tau = tau;
  g.c = c;
  g.E = E;
  g.P = P;
  g.M = M;
  g.form = form == 1 ? BismcForm::lyapunov : BismcForm::paper;
  if (g.form == BismcForm::paper) {
    if (!std::isnan(lambda)) {
      origin.fail(p + "lambda", "applies only to the lyapunov form (" + p +
                                    "form = 1); this controller uses " + p + "form = 0");
    }
    g.lambda = 0;
  } else {
    // Positivity of k1 and c is checked below; guard the division for the default here.
    if (std::isnan(lambda) && k1 > 0) lambda = c / (2 * k1);
    g.lambda = lambda;
  }
  validate_bismc_loop(origin, g, prefix, c_key);
  return g;
}

BismcLoopGains heading_loop(BismcHeadingGains& g, const GainOrigin& origin) {
  return loop_gains(origin, "", "c1", g.k1, g.tau, g.c1, g.E, g.P, g.M, g.form, g.lambda);
}

BismcLoopGains pitch_loop(BismcDepthGains& g, const GainOrigin& origin) {
  return loop_gains(origin, "inner_", "c2", g.inner_k1, g.inner_tau, g.inner_c2, g.inner_E,
                    g.inner_P, g.inner_M, g.inner_form, g.inner_lambda);
}

}  // namespace

BismcHeadingController::BismcHeadingController(const Vehicle& vehicle,
                                               const BismcHeadingGains& gains,
                                               const GainOrigin& origin)
    : g_(gains), model_(YawModel::from(vehicle)), loop_(heading_loop(g_, origin)) {}

double BismcHeadingController::update(const Measurement& m, const ReferenceSample& psi_ref,
                                      double dt_s) {
  const double psi_e = wrap_angle(m.psi_rad - psi_ref.value);
  const double r_dot_cmd = loop_.update(psi_e, psi_ref.rate, m.r_radps, dt_s);
  return model_.inertia * r_dot_cmd - model_.moment(m.u_mps, m.v_mps, m.r_radps);
}

BismcDepthController::BismcDepthController(const Vehicle& vehicle, const BismcDepthGains& gains,
                                           const GainOrigin& origin)
    : g_(gains),
      model_(PitchModel::from(vehicle)),
      inner_(pitch_loop(g_, origin)),
      rate_method_(PitchRateMethod::analytic),
      theta_limit_rad_(0),
      theta_d_filter_(1.0) {
  origin.require_positive("outer_c1", g_.outer_c1);
  origin.require_positive("outer_E", g_.outer_E);
  origin.require_positive("outer_P", g_.outer_P);
  origin.require_positive("outer_M", g_.outer_M);
  origin.require_open_range("theta_limit_deg", g_.theta_limit_deg, 0, 90);
  origin.require_choice("theta_d_rate", g_.theta_d_rate, {0, 1, 2},
                        "0 = zero, 1 = filtered finite difference, 2 = analytic");
  origin.require_positive("theta_d_rate_tau", g_.theta_d_rate_tau);
  theta_limit_rad_ = deg_to_rad(g_.theta_limit_deg);
  rate_method_ = static_cast<PitchRateMethod>(static_cast<int>(g_.theta_d_rate));
  theta_d_filter_ = FirstOrderFilter(g_.theta_d_rate_tau);
}

void BismcDepthController::reset() {
  inner_.reset();
  depth_integral_.reset();
  theta_d_filter_.reset();
  theta_d_ = 0;
  theta_d_rate_ = 0;
  s_z_ = 0;
}

double BismcDepthController::update(const Measurement& m, const ReferenceSample& z_ref,
                                    double dt_s) {
  const double u = floored_speed(m.u_mps);

  // Outer loop: integral sliding mode on depth, eqs. (23)–(26).
  const double z_e = m.z_m - z_ref.value;
  s_z_ = z_e + g_.outer_c1 * depth_integral_.value();
  const double T1 = sat(s_z_ / g_.outer_M);
  const double theta_raw =
      (g_.outer_E * T1 + g_.outer_P * s_z_ + g_.outer_c1 * z_e - z_ref.rate) / u;
  const int limited = theta_raw > theta_limit_rad_ ? 1 : (theta_raw < -theta_limit_rad_ ? -1 : 0);
  theta_d_ = clamp(theta_raw, -theta_limit_rad_, theta_limit_rad_);

  // θ̇_d for the inner loop.
  switch (rate_method_) {
    case PitchRateMethod::zero:
      theta_d_rate_ = 0;
      break;
    case PitchRateMethod::filtered:
      theta_d_filter_.sample(theta_d_);
      theta_d_rate_ = theta_d_filter_.rate();
      theta_d_filter_.advance(dt_s);
      break;
    case PitchRateMethod::analytic:
      if (limited != 0) {
        theta_d_rate_ = 0;
      } else {
        // d/dt of (25) with u̇ ≈ 0 and the reference jerk unknown (0); ż measured.
        const double z_e_dot = measured_depth_rate(m) - z_ref.rate;
        const double s_z_dot = z_e_dot + g_.outer_c1 * z_e;
        const double T1_dot = std::abs(s_z_) <= g_.outer_M ? s_z_dot / g_.outer_M : 0.0;
        theta_d_rate_ =
            (g_.outer_E * T1_dot + g_.outer_P * s_z_dot + g_.outer_c1 * z_e_dot - z_ref.accel) / u;
      }
      break;
  }

  // Anti-windup: ∫z_e enters θ_d with a positive sign; freeze it while θ_d is clamped and
  // z_e would push it further into the limit.
  depth_integral_.advance(z_e, dt_s, limited);

  // Inner loop: BISMC on pitch, eqs. (27)–(29).
  const double theta_e = m.theta_rad - theta_d_;
  const double q_dot_cmd = inner_.update(theta_e, theta_d_rate_, m.q_radps, dt_s);
  return model_.inertia * q_dot_cmd - model_.moment(m.u_mps, m.w_mps, m.q_radps, m.theta_rad);
}

}  // namespace auvsim::control

#include "auvsim/control/bismc.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "auvsim/core/numeric.hpp"

namespace auvsim::control {

namespace {

using R = Range;
using HG = BismcHeadingGains;
using DG = BismcDepthGains;
constexpr std::array kHeadingParameters{
    real_parameter<&HG::k1>("k1", "1/s", R::positive(), gain_meaning::virtual_rate),
    real_parameter<&HG::tau>("tau", "s", R::positive(), gain_meaning::filter_tau),
    real_parameter<&HG::c1>("c1", "1/s", R::positive(), "integral weight of the sliding surface"),
    real_parameter<&HG::E>("E", "rad/s²", R::positive(), "switching gain (through sat(s/M))"),
    real_parameter<&HG::P>("P", "1/s", R::positive(), gain_meaning::proportional),
    real_parameter<&HG::M>("M", "rad/s", R::positive(), "boundary layer of sat(s/M)"),
    choice_parameter<&HG::form>("form", kBismcFormNames, "law of eq. (19), or with −λ∫r_e"),
    derivable_parameter<&HG::lambda>("lambda", "1/s²", R::any(),
                                     "λ of the lyapunov form, > c1/(4 k1); absent: c1/(2 k1)"),
};
constexpr std::array kDepthParameters{
    real_parameter<&DG::outer_c1>("outer_c1", "1/s", R::positive(), "c1 of s_z = z_e + c1∫z_e"),
    real_parameter<&DG::outer_E>("outer_E", "m/s", R::positive(), "E1, switching gain"),
    real_parameter<&DG::outer_P>("outer_P", "1/s", R::positive(), "P1, proportional gain"),
    real_parameter<&DG::outer_M>("outer_M", "m", R::positive(), "M1, boundary layer"),
    real_parameter<&DG::inner_k1>("inner_k1", "1/s", R::positive(), "k1 of a2 = −k1 θ_e + θ̇_d"),
    real_parameter<&DG::inner_tau>("inner_tau", "s", R::positive(), gain_meaning::filter_tau),
    real_parameter<&DG::inner_c2>("inner_c2", "1/s", R::positive(), "c2 of s_θ = q_e + c2∫q_e"),
    real_parameter<&DG::inner_E>("inner_E", "rad/s²", R::positive(), "E2, switching gain"),
    real_parameter<&DG::inner_P>("inner_P", "1/s", R::positive(), "P2, proportional gain"),
    real_parameter<&DG::inner_M>("inner_M", "rad/s", R::positive(), "M2, boundary layer"),
    choice_parameter<&DG::inner_form>("inner_form", kBismcFormNames,
                                      "law of eq. (28), or with −λ∫q_e"),
    derivable_parameter<&DG::inner_lambda>(
        "inner_lambda", "1/s²", R::any(), "λ of the lyapunov form, > c2/(4 k1); absent: c2/(2 k1)"),
    choice_parameter<&DG::inner_anti_windup>(
        "inner_anti_windup", kAntiWindupNames,
        "freeze ∫q_e while the elevator saturates against it (\"conditional\") or not"),
    theta_limit_parameter<&DG::theta_limit_deg>(),
    choice_parameter<&DG::theta_d_rate>("theta_d_rate", kPitchRateMethodNames,
                                        "how θ̇_d is obtained for the inner loop"),
    real_parameter<&DG::theta_d_rate_tau>("theta_d_rate_tau", "s", R::positive(),
                                          "filter time constant of theta_d_rate = \"filtered\""),
};

BismcLoopGains loop_gains(double k1, double tau, double c, double E, double P, double M,
                          BismcForm form, double lambda) {
  BismcLoopGains g;
  g.k1 = k1;
  g.tau = tau;
  g.c = c;
  g.E = E;
  g.P = P;
  g.M = M;
  g.form = form;
  g.lambda = resolved_lambda(form, k1, c, lambda);
  return g;
}

BismcLoopGains heading_loop(const BismcHeadingGains& g) {
  return loop_gains(g.k1, g.tau, g.c1, g.E, g.P, g.M, g.form, g.lambda);
}

BismcLoopGains pitch_loop(const BismcDepthGains& g) {
  BismcLoopGains loop = loop_gains(g.inner_k1, g.inner_tau, g.inner_c2, g.inner_E, g.inner_P,
                                   g.inner_M, g.inner_form, g.inner_lambda);
  loop.anti_windup = g.inner_anti_windup;
  return loop;
}

}  // namespace

std::span<const Parameter<BismcHeadingGains>> BismcHeadingGains::parameters() {
  return kHeadingParameters;
}
std::optional<ParameterError> BismcHeadingGains::validate() const {
  if (auto error = check_ranges(*this)) return error;
  return check_bismc_lambda(form, k1, c1, lambda, "", "c1");
}
std::span<const Parameter<BismcDepthGains>> BismcDepthGains::parameters() {
  return kDepthParameters;
}
std::optional<ParameterError> BismcDepthGains::validate() const {
  if (auto error = check_ranges(*this)) return error;
  return check_bismc_lambda(inner_form, inner_k1, inner_c2, inner_lambda, "inner_", "c2");
}

BismcHeadingController::BismcHeadingController(const Vehicle& vehicle,
                                               const BismcHeadingGains& gains)
    : WithGains(gains), model_(YawModel::from(vehicle)), loop_(heading_loop(g_)) {
  if (g_.form == BismcForm::lyapunov) g_.lambda = loop_.gains().lambda;
}

double BismcHeadingController::update(const Measurement& m, const ReferenceSample& psi_ref,
                                      double dt_s) {
  const double psi_e = wrap_angle(m.psi_rad - psi_ref.value);
  const double r_dot_cmd = loop_.update(psi_e, psi_ref.rate, m.r_radps, dt_s);
  return model_.inertia * r_dot_cmd - model_.moment(m.u_mps, m.v_mps, m.r_radps);
}

BismcDepthController::BismcDepthController(const Vehicle& vehicle, const BismcDepthGains& gains)
    : WithGains(gains),
      model_(PitchModel::from(vehicle)),
      allocation_(vehicle),
      inner_(pitch_loop(g_)),
      theta_limit_rad_(deg_to_rad(g_.theta_limit_deg)),
      theta_d_filter_(g_.theta_d_rate_tau) {
  if (g_.inner_form == BismcForm::lyapunov) g_.inner_lambda = inner_.gains().lambda;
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
  const SinCos theta = trig::sincos_of(m.theta_rad);  // for ż and f_M

  // Outer loop: integral sliding mode on depth, eqs. (23)–(26).
  const double z_e = m.z_m - z_ref.value;
  s_z_ = z_e + g_.outer_c1 * depth_integral_.value();
  const double T1 = sat(s_z_ / g_.outer_M);
  const double theta_raw =
      (g_.outer_E * T1 + g_.outer_P * s_z_ + g_.outer_c1 * z_e - z_ref.rate) / u;
  const int limited = theta_raw > theta_limit_rad_ ? 1 : (theta_raw < -theta_limit_rad_ ? -1 : 0);
  theta_d_ = std::clamp(theta_raw, -theta_limit_rad_, theta_limit_rad_);

  // θ̇_d for the inner loop.
  switch (g_.theta_d_rate) {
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
        const double z_e_dot = measured_depth_rate(m, theta) - z_ref.rate;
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

  return inner_moment(m, theta.sin, dt_s);
}

double BismcDepthController::update_pitch(const Measurement& m, const ReferenceSample& theta_ref,
                                          double dt_s) {
  const bool limited = std::abs(theta_ref.value) > theta_limit_rad_;
  theta_d_ = std::clamp(theta_ref.value, -theta_limit_rad_, theta_limit_rad_);
  theta_d_rate_ = limited ? 0.0 : theta_ref.rate;
  return inner_moment(m, trig::sin(m.theta_rad), dt_s);
}

double BismcDepthController::inner_moment(const Measurement& m, double sin_theta, double dt_s) {
  // Inner loop: BISMC on pitch, eqs. (27)–(29).
  const double theta_e = m.theta_rad - theta_d_;
  const double f_M = model_.moment_given_sin(m.u_mps, m.w_mps, m.q_radps, sin_theta);
  AchievableAcceleration achievable;
  if (g_.inner_anti_windup != AntiWindup::none) {
    const double max_moment = allocation_.max_elevator_moment(measured_speed_mps(m));
    achievable = {(-max_moment + f_M) / model_.inertia, (max_moment + f_M) / model_.inertia};
  }
  const double q_dot_cmd = inner_.update(theta_e, theta_d_rate_, m.q_radps, dt_s, achievable);
  return model_.inertia * q_dot_cmd - f_M;
}

}  // namespace auvsim::control

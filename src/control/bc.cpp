#include "auvsim/control/bc.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "auvsim/core/numeric.hpp"

namespace auvsim::control {

namespace {
using R = Range;
constexpr std::array kHeadingParameters{
    real_parameter<&BcHeadingGains::k1>("k1", "1/s", R::positive(), gain_meaning::virtual_rate),
    real_parameter<&BcHeadingGains::k2>("k2", "1/s", R::positive(), "rate-error gain"),
    heading_rate_parameter<&BcHeadingGains::heading_rate>(),
};
constexpr std::array kDepthParameters{
    real_parameter<&BcDepthGains::k1>("k1", "1/s", R::positive(),
                                      "depth-error gain (step 1, virtual pitch)"),
    real_parameter<&BcDepthGains::k2>("k2", "1/s", R::positive(),
                                      "pitch-error gain (step 2, virtual pitch rate)"),
    real_parameter<&BcDepthGains::k3>("k3", "1/s", R::positive(),
                                      "pitch-rate-error gain (step 3, moment)"),
    theta_limit_parameter<&BcDepthGains::theta_limit_deg>(),
};
}  // namespace

std::span<const Parameter<BcHeadingGains>> BcHeadingGains::parameters() {
  return kHeadingParameters;
}
std::optional<ParameterError> BcHeadingGains::validate() const { return check_ranges(*this); }
std::span<const Parameter<BcDepthGains>> BcDepthGains::parameters() { return kDepthParameters; }
std::optional<ParameterError> BcDepthGains::validate() const { return check_ranges(*this); }

BcHeadingController::BcHeadingController(const Vehicle& vehicle, const BcHeadingGains& gains)
    : WithGains(gains), model_(YawModel::from(vehicle)) {}

double BcHeadingController::update(const Measurement& m, const ReferenceSample& psi_ref,
                                   double /*dt_s*/) {
  const double psi_e = wrap_angle(m.psi_rad - psi_ref.value);
  const double a1 = -g_.k1 * psi_e + psi_ref.rate;
  const double r_e = m.r_radps - a1;
  const double psi_e_dot = heading_rate(g_.heading_rate, m.r_radps, m.theta_rad) - psi_ref.rate;
  const double a1_dot = -g_.k1 * psi_e_dot + psi_ref.accel;
  return model_.inertia * (a1_dot - psi_e - g_.k2 * r_e) -
         model_.moment(m.u_mps, m.v_mps, m.r_radps);
}

BcDepthController::BcDepthController(const Vehicle& vehicle, const BcDepthGains& gains)
    : WithGains(gains), model_(PitchModel::from(vehicle)) {
  theta_limit_rad_ = deg_to_rad(g_.theta_limit_deg);
}

double BcDepthController::update(const Measurement& m, const ReferenceSample& z_ref,
                                 double /*dt_s*/) {
  const double u = floored_speed(m.u_mps);
  const double z_e = m.z_m - z_ref.value;
  const SinCos theta = trig::sincos_of(m.theta_rad);  // for ż and f_M

  // Bounded depth error: inside the bound the law is the textbook three-step backstepping.
  // While limited, the inner loops settle at θ = ẑ_e (k1/u + k3 u/(1 + k2 k3)) (q = q̇_d = 0,
  // so q_e = −θ_e/k3): the bound makes that the pitch limit.
  const double z_lim = theta_limit_rad_ / (g_.k1 / u + g_.k3 * u / (1.0 + g_.k2 * g_.k3));
  const bool error_limited = std::abs(z_e) >= z_lim;
  const double zh = std::clamp(z_e, -z_lim, z_lim);
  const double zh_dot = error_limited ? 0.0 : measured_depth_rate(m, theta) - z_ref.rate;
  const double zh_ddot = error_limited ? 0.0 : -u * m.q_radps - z_ref.accel;

  // Step 1: virtual pitch.
  const double theta_raw = (g_.k1 * zh - z_ref.rate) / u;
  const bool theta_limited = std::abs(theta_raw) > theta_limit_rad_;
  theta_d_ = std::clamp(theta_raw, -theta_limit_rad_, theta_limit_rad_);
  const double theta_d_dot = theta_limited ? 0.0 : (g_.k1 * zh_dot - z_ref.accel) / u;
  const double theta_d_ddot = theta_limited ? 0.0 : g_.k1 * zh_ddot / u;

  // Step 2: virtual pitch rate.
  const double theta_e = m.theta_rad - theta_d_;
  const double q_d = theta_d_dot - g_.k2 * theta_e + u * zh;
  const double q_d_dot = theta_d_ddot - g_.k2 * (m.q_radps - theta_d_dot) + u * zh_dot;

  // Step 3: moment.
  const double q_e = m.q_radps - q_d;
  return model_.inertia * (q_d_dot - theta_e - g_.k3 * q_e) -
         model_.moment_given_sin(m.u_mps, m.w_mps, m.q_radps, theta.sin);
}

double BcDepthController::update_pitch(const Measurement& m, const ReferenceSample& theta_ref,
                                       double /*dt_s*/) {
  const bool limited = std::abs(theta_ref.value) > theta_limit_rad_;
  theta_d_ = std::clamp(theta_ref.value, -theta_limit_rad_, theta_limit_rad_);
  const double theta_d_dot = limited ? 0.0 : theta_ref.rate;
  const double theta_d_ddot = limited ? 0.0 : theta_ref.accel;
  const double theta_e = m.theta_rad - theta_d_;
  const double q_d = theta_d_dot - g_.k2 * theta_e;
  const double q_d_dot = theta_d_ddot - g_.k2 * (m.q_radps - theta_d_dot);
  const double q_e = m.q_radps - q_d;
  return model_.inertia * (q_d_dot - theta_e - g_.k3 * q_e) -
         model_.moment(m.u_mps, m.w_mps, m.q_radps, m.theta_rad);
}

}  // namespace auvsim::control

#include "auvsim/control/smc.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "auvsim/core/numeric.hpp"

namespace auvsim::control {

namespace {
using R = Range;
constexpr std::array kHeadingParameters{
    real_parameter<&SmcHeadingGains::c1>("c1", "1/s", R::positive(),
                                         "slope of the sliding surface"),
    real_parameter<&SmcHeadingGains::E>("E", "1/s²", R::positive(), gain_meaning::switching),
    real_parameter<&SmcHeadingGains::P>("P", "1/s", R::positive(), gain_meaning::proportional),
    heading_rate_parameter<&SmcHeadingGains::heading_rate>(),
};
constexpr std::array kDepthParameters{
    real_parameter<&SmcDepthGains::c1>("c1", "1/s²", R::positive(),
                                       "depth-error weight of the sliding surface"),
    real_parameter<&SmcDepthGains::c2>("c2", "1/s", R::positive(),
                                       "depth-rate weight of the sliding surface"),
    real_parameter<&SmcDepthGains::E>("E", "m/s³", R::positive(), gain_meaning::switching),
    real_parameter<&SmcDepthGains::P>("P", "1/s", R::positive(), gain_meaning::proportional),
    theta_limit_parameter<&SmcDepthGains::theta_limit_deg>(),
};
}  // namespace

std::span<const Parameter<SmcHeadingGains>> SmcHeadingGains::parameters() {
  return kHeadingParameters;
}
std::optional<ParameterError> SmcHeadingGains::validate() const { return check_ranges(*this); }
std::span<const Parameter<SmcDepthGains>> SmcDepthGains::parameters() { return kDepthParameters; }
std::optional<ParameterError> SmcDepthGains::validate() const { return check_ranges(*this); }

SmcHeadingController::SmcHeadingController(const Vehicle& vehicle, const SmcHeadingGains& gains)
    : WithGains(gains), model_(YawModel::from(vehicle)) {}

double SmcHeadingController::update(const Measurement& m, const ReferenceSample& psi_ref,
                                    double /*dt_s*/) {
  const double psi_e = wrap_angle(m.psi_rad - psi_ref.value);
  const double psi_e_dot = heading_rate(g_.heading_rate, m.r_radps, m.theta_rad) - psi_ref.rate;
  s_ = psi_e_dot + g_.c1 * psi_e;
  return model_.inertia * (psi_ref.accel - g_.c1 * psi_e_dot - g_.E * sign(s_) - g_.P * s_) -
         model_.moment(m.u_mps, m.v_mps, m.r_radps);
}

SmcDepthController::SmcDepthController(const Vehicle& vehicle, const SmcDepthGains& gains)
    : WithGains(gains), model_(PitchModel::from(vehicle)) {
  theta_limit_rad_ = deg_to_rad(g_.theta_limit_deg);
}

double SmcDepthController::update(const Measurement& m, const ReferenceSample& z_ref,
                                  double /*dt_s*/) {
  const double u = floored_speed(m.u_mps);
  const double z_e = m.z_m - z_ref.value;
  const double z_lim = theta_limit_rad_ * g_.c2 * u / g_.c1;
  const bool error_limited = std::abs(z_e) >= z_lim;
  const double zh = std::clamp(z_e, -z_lim, z_lim);

  // The paper's depth model (21): ż ≈ −u θ, z̈ ≈ −u q.
  const double z_e_dot = -u * m.theta_rad - z_ref.rate;
  const double z_e_ddot = -u * m.q_radps - z_ref.accel;
  const double zh_dot = error_limited ? 0.0 : z_e_dot;

  s_ = z_e_ddot + g_.c2 * z_e_dot + g_.c1 * zh;
  return model_.inertia / u * (g_.c2 * z_e_ddot + g_.c1 * zh_dot + g_.E * sign(s_) + g_.P * s_) -
         model_.moment(m.u_mps, m.w_mps, m.q_radps, m.theta_rad);
}

}  // namespace auvsim::control

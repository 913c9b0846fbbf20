#include "auvsim/control/smc.hpp"

#include <cmath>

#include "auvsim/util.hpp"

namespace auvsim::control {

SmcHeadingController::SmcHeadingController(const Vehicle& vehicle, const SmcHeadingGains& gains,
                                           const GainOrigin& origin)
    : g_(gains), model_(YawModel::from(vehicle)) {
  origin.require_positive("c1", g_.c1);
  origin.require_positive("E", g_.E);
  origin.require_positive("P", g_.P);
}

double SmcHeadingController::update(const Measurement& m, const ReferenceSample& psi_ref,
                                    double /*dt_s*/) {
  const double psi_e = wrap_angle(m.psi_rad - psi_ref.value);
  const double psi_e_dot = yaw_angle_rate(m.r_radps, m.theta_rad) - psi_ref.rate;
  s_ = psi_e_dot + g_.c1 * psi_e;
  return model_.inertia * (psi_ref.accel - g_.c1 * psi_e_dot - g_.E * sign(s_) - g_.P * s_) -
         model_.moment(m.u_mps, m.v_mps, m.r_radps);
}

SmcDepthController::SmcDepthController(const Vehicle& vehicle, const SmcDepthGains& gains,
                                       const GainOrigin& origin)
    : g_(gains), model_(PitchModel::from(vehicle)) {
  origin.require_positive("c1", g_.c1);
  origin.require_positive("c2", g_.c2);
  origin.require_positive("E", g_.E);
  origin.require_positive("P", g_.P);
  origin.require_open_range("theta_limit_deg", g_.theta_limit_deg, 0, 90);
  theta_limit_rad_ = deg_to_rad(g_.theta_limit_deg);
}

double SmcDepthController::update(const Measurement& m, const ReferenceSample& z_ref,
                                  double /*dt_s*/) {
  const double u = floored_speed(m.u_mps);
  const double z_e = m.z_m - z_ref.value;
  const double z_lim = theta_limit_rad_ * g_.c2 * u / g_.c1;
  const bool error_limited = std::abs(z_e) >= z_lim;
  const double zh = clamp(z_e, -z_lim, z_lim);

  // The paper's depth model (21): ż ≈ −u θ, z̈ ≈ −u q.
  const double z_e_dot = -u * m.theta_rad - z_ref.rate;
  const double z_e_ddot = -u * m.q_radps - z_ref.accel;
  const double zh_dot = error_limited ? 0.0 : z_e_dot;

  s_ = z_e_ddot + g_.c2 * z_e_dot + g_.c1 * zh;
  return model_.inertia / u * (g_.c2 * z_e_ddot + g_.c1 * zh_dot + g_.E * sign(s_) + g_.P * s_) -
         model_.moment(m.u_mps, m.w_mps, m.q_radps, m.theta_rad);
}

}  // namespace auvsim::control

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
    : WithGains(gains), law_(YawModel::from(vehicle), heading_loop(g_)) {
  if (g_.form == BismcForm::lyapunov) g_.lambda = law_.loop().gains().lambda;
}

BismcDepthController::BismcDepthController(const Vehicle& vehicle, const BismcDepthGains& gains)
    : WithGains(gains),
      law_(PitchModel::from(vehicle), FinAllocation(vehicle), pitch_loop(g_),
           {g_.outer_c1, g_.outer_E, g_.outer_P, g_.outer_M, deg_to_rad(g_.theta_limit_deg),
            g_.theta_d_rate_tau},
           g_.theta_d_rate) {
  if (g_.inner_form == BismcForm::lyapunov) g_.inner_lambda = law_.inner_loop().gains().lambda;
}

}  // namespace auvsim::control

#include "auvsim/control/common.hpp"

#include <cmath>
#include <string>

#include "auvsim/core/text.hpp"
#include "auvsim/model/sprite200.hpp"

namespace auvsim::control {

// The models' fields in their declared order, each the vehicle's coefficient of that name.
template <>
YawModel YawModel::from(const Vehicle& vehicle) {
  const HydroCoefficients& h = vehicle.hydro;
  return {vehicle.yaw_inertia(), h.N_vv, h.N_uv, h.N_ur, h.N_rr};
}

template <>
PitchModel PitchModel::from(const Vehicle& vehicle) {
  const HydroCoefficients& h = vehicle.hydro;
  const double restoring_Nm = pitch_restoring_coefficient(vehicle);
  return {vehicle.pitch_inertia(), h.M_uw, h.M_qq, h.M_ww, h.M_uq, restoring_Nm};
}

std::optional<ParameterError> check_bismc_lambda(BismcForm form, double k1, double c, double lambda,
                                                 std::string_view prefix, std::string_view c_key) {
  const std::string p(prefix);
  if (form == BismcForm::paper) {
    if (std::isnan(lambda)) return std::nullopt;
    return ParameterError{p + "lambda", "applies only to the lyapunov form (" + p +
                                            "form = \"lyapunov\"); this controller uses " + p +
                                            "form = \"paper\""};
  }
  if (std::isnan(lambda)) return std::nullopt;  // resolved to twice the bound
  const double bound = c / (4 * k1);
  if (!(lambda > bound) || !std::isfinite(lambda)) {
    return ParameterError{p + "lambda", "must exceed " + p + std::string(c_key) + "/(4 " + p +
                                            "k1) = " + number_text(bound) +
                                            " for the lyapunov form (got " + number_text(lambda) +
                                            ")"};
  }
  return std::nullopt;
}

double resolved_lambda(BismcForm form, double k1, double c, double lambda) {
  if (form == BismcForm::paper) return 0;
  return std::isnan(lambda) ? c / (2 * k1) : lambda;
}

}  // namespace auvsim::control

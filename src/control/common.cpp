#include "auvsim/control/common.hpp"

#include <cmath>
#include <string>

#include "auvsim/core/text.hpp"
#include "auvsim/model/sprite200.hpp"

namespace auvsim::control {

YawModel YawModel::from(const Vehicle& vehicle) {
  YawModel model;
  model.inertia = vehicle.yaw_inertia();
  model.N_vv = vehicle.hydro.N_vv;
  model.N_uv = vehicle.hydro.N_uv;
  model.N_ur = vehicle.hydro.N_ur;
  model.N_rr = vehicle.hydro.N_rr;
  return model;
}

PitchModel PitchModel::from(const Vehicle& vehicle) {
  PitchModel model;
  model.inertia = vehicle.pitch_inertia();
  model.M_uw = vehicle.hydro.M_uw;
  model.M_qq = vehicle.hydro.M_qq;
  model.M_ww = vehicle.hydro.M_ww;
  model.M_uq = vehicle.hydro.M_uq;
  model.restoring_Nm = pitch_restoring_coefficient(vehicle);
  return model;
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

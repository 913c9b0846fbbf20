#include "auvsim/analysis/turning.hpp"

#include <cmath>
#include <limits>

#include "auvsim/core/frames.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/sincos.hpp"

namespace auvsim {

TurningMeasures turning_measures(const std::vector<LogRecord>& trace, double rudder_deg) {
  TurningMeasures out;
  out.rudder_deg = rudder_deg;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  out.tactical_diameter_m = out.advance_m = out.transfer_m = nan;
  if (trace.size() < 4) return out;
  const VehicleLog& first = trace.front().vehicle;
  const double psi0 = first.psi_rad, x0 = first.x_m, y0 = first.y_m;
  const SinCos psi0_trig = trig::sincos_of(psi0);
  const double c = psi0_trig.cos, s = psi0_trig.sin;
  const double direction = rudder_deg >= 0 ? 1.0 : -1.0;
  bool have90 = false, have180 = false;
  for (std::size_t k = 1; k < trace.size(); ++k) {
    // ψ in the plant is not wrapped, so the heading change is continuous.
    const double change0 = direction * (trace[k - 1].vehicle.psi_rad - psi0);
    const double change1 = direction * (trace[k].vehicle.psi_rad - psi0);
    const auto offsets = [&](double target, double& along, double& across) {
      const double f = (target - change0) / (change1 - change0);
      const double x =
          trace[k - 1].vehicle.x_m + f * (trace[k].vehicle.x_m - trace[k - 1].vehicle.x_m);
      const double y =
          trace[k - 1].vehicle.y_m + f * (trace[k].vehicle.y_m - trace[k - 1].vehicle.y_m);
      along = (x - x0) * c + (y - y0) * s;
      across = -(x - x0) * s + (y - y0) * c;
    };
    if (!have90 && change0 < kPi / 2 && change1 >= kPi / 2) {
      offsets(kPi / 2, out.advance_m, out.transfer_m);
      out.transfer_m = std::abs(out.transfer_m);
      have90 = true;
    }
    if (!have180 && change0 < kPi && change1 >= kPi) {
      double along = 0;
      offsets(kPi, along, out.tactical_diameter_m);
      out.tactical_diameter_m = std::abs(out.tactical_diameter_m);
      have180 = true;
    }
  }
  // Steady part: the last quarter of the run.
  const std::size_t begin = trace.size() * 3 / 4;
  double rate_sum = 0, speed_sum = 0;
  for (std::size_t k = begin; k < trace.size(); ++k) {
    const VehicleLog& x = trace[k].vehicle;
    rate_sum += std::abs(x.r_radps / trig::cos(x.theta_rad));
    const Vector3 v = body_to_inertial(x.theta_rad, x.psi_rad, {x.u_mps, x.v_mps, x.w_mps});
    speed_sum += std::hypot(v.x, v.y);
  }
  const double count = static_cast<double>(trace.size() - begin);
  const double rate = rate_sum / count;
  out.steady_turn_rate_degps = rad_to_deg(rate);
  out.turning_radius_m = rate > 0 ? (speed_sum / count) / rate : nan;
  return out;
}

}  // namespace auvsim

#include "auvsim/analysis/straight_line_stability.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "auvsim/core/parameters.hpp"
#include "auvsim/core/text.hpp"

namespace auvsim {

namespace {

/// Eigenvalues of the Jacobian of the derivative over the state indices `indices`, at `base`,
/// with the stern plane given by `stern_of` (a function of the state).
template <class SternLaw>
PlaneStability plane_stability(const SixDofRigidBody& body, const SixDofState& base,
                               const std::vector<int>& indices, SternLaw stern_of) {
  const auto n = static_cast<Eigen::Index>(indices.size());
  Eigen::MatrixXd jacobian(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    // Small: the quadratic drag x|x| has a zero slope at 0 that a difference sees as h·Y_vv.
    const double h = 1e-8;
    SixDofState plus = base, minus = base;
    plus[indices[j]] += h;
    minus[indices[j]] -= h;
    const SixDofState d_plus = body.derivative(plus, {0, stern_of(plus)}, {});
    const SixDofState d_minus = body.derivative(minus, {0, stern_of(minus)}, {});
    for (Eigen::Index i = 0; i < n; ++i) {
      jacobian(i, j) = (d_plus[indices[i]] - d_minus[indices[i]]) / (2 * h);
    }
  }
  const Eigen::VectorXcd values = jacobian.eigenvalues();
  PlaneStability out;
  out.eigenvalues.assign(values.data(), values.data() + values.size());
  std::sort(out.eigenvalues.begin(), out.eigenvalues.end(),
            [](const auto& a, const auto& b) { return a.real() > b.real(); });
  out.stable = std::all_of(out.eigenvalues.begin(), out.eigenvalues.end(),
                           [](const auto& value) { return value.real() < 0; });
  return out;
}

}  // namespace

StraightLineStability straight_line_stability(const SixDofRigidBody& body, double speed_mps,
                                              double pitch_hold_kp, double pitch_hold_kd) {
  if (!(speed_mps > 0) || !std::isfinite(speed_mps)) {
    throw InvalidParameterError(
        {"speed_mps", "must be a finite number > 0, got " + number_text(speed_mps)});
  }
  SixDofState base{};
  base[k6U] = speed_mps;
  StraightLineStability out;
  out.speed_mps = speed_mps;
  const auto fixed = [](const SixDofState&) { return 0.0; };
  const std::vector<int> lateral = body.vehicle().roll_locked
                                       ? std::vector<int>{k6V, k6R}
                                       : std::vector<int>{k6V, k6P, k6R, k6Phi};
  out.horizontal = plane_stability(body, base, lateral, fixed);
  const std::vector<int> longitudinal{k6W, k6Q, k6Theta};
  out.vertical = plane_stability(body, base, longitudinal, fixed);
  out.vertical_with_pitch_hold = plane_stability(
      body, base, longitudinal,
      [&](const SixDofState& s) { return pitch_hold_kp * s[k6Theta] + pitch_hold_kd * s[k6Q]; });
  return out;
}

}  // namespace auvsim

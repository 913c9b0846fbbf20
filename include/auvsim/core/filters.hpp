// Discrete-time building blocks shared by the controllers and the reference prefilter: a
// first-order filter with exact discretisation and an integrator with anti-windup.
//
// Sampling convention: at tick t_k the block is sampled (its output read) and then advanced
// over [t_k, t_k + dt] with the input sampled at t_k held constant (zero-order hold), so the
// discretisation is exact for piecewise-constant inputs.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace auvsim {

/// First-order filter τ ẋ + x = input (the dynamic surface of paper eq. 15, the reference
/// prefilter), discretised exactly:
///   x_{k+1} = x_k + (1 − e^{−dt/τ}) (input_k − x_k),
/// initialised to the first input after construction or reset (x(0) = a(0)), with the
/// derivative ẋ_k = (input_k − x_k)/τ available at every tick.
class FirstOrderFilter {
 public:
  explicit FirstOrderFilter(double tau_s = 1.0) : tau_(tau_s) {}

  void reset() {
    initialised_ = false;
    x_ = 0;
    in_ = 0;
  }
  /// Samples the input at this tick and returns the filter state x_k. The first sample after
  /// construction or reset initialises the state to the input.
  double sample(double input) {
    if (!initialised_) {
      x_ = input;
      initialised_ = true;
    }
    in_ = input;
    return x_;
  }
  double value() const { return x_; }
  /// ẋ = (input − x)/τ with the input last sampled.
  double rate() const { return (in_ - x_) / tau_; }
  /// Advances the state over dt with the last sampled input held.
  void advance(double dt_s) {
    if (!initialised_ || !(dt_s > 0)) return;
    if (dt_s != cached_dt_) {
      cached_dt_ = dt_s;
      cached_alpha_ = -std::expm1(-dt_s / tau_);  // 1 − e^{−dt/τ}, accurate for dt ≪ τ
    }
    x_ += cached_alpha_ * (in_ - x_);
  }
  double tau() const { return tau_; }
  bool initialised() const { return initialised_; }

 private:
  double tau_;
  double x_ = 0;
  double in_ = 0;
  bool initialised_ = false;
  double cached_dt_ = -1;
  double cached_alpha_ = 0;
};

/// Rectangle-rule integrator ∫x dt with two anti-windup devices:
///  * conditional integration: advance() is told whether the output the integral feeds is
///    saturated (+1 at its upper, −1 at its lower limit, 0 free) and skips any increment that
///    would push the output further into that limit (the integral is assumed to enter the
///    output with a positive sign; pass the negated direction otherwise);
///  * clamping: the value is kept in ±limit (infinite by default).
class Integrator {
 public:
  explicit Integrator(double limit = std::numeric_limits<double>::infinity()) : limit_(limit) {}

  void reset() { value_ = 0; }
  double value() const { return value_; }
  /// Adds x·dt unless conditional integration forbids it, then clamps to ±limit.
  void advance(double x, double dt_s, int saturated_direction = 0) {
    if ((saturated_direction > 0 && x > 0) || (saturated_direction < 0 && x < 0)) return;
    value_ += x * dt_s;
    value_ = std::clamp(value_, -limit_, limit_);
  }
  double limit() const { return limit_; }

 private:
  double limit_;
  double value_ = 0;
};

}  // namespace auvsim

// Discrete-time building blocks shared by the controllers and the reference prefilter: a
// first-order filter with exact discretisation and an integrator with anti-windup, each
// written once over the value type (core/value_type.hpp): FirstOrderFilter and Integrator for
// one run, FirstOrderFilterOf<V> and IntegratorOf<V> for runs in lanes, the same bits in each
// lane by construction.
//
// Sampling convention: at tick t_k the block is sampled (its output read) and then advanced
// over [t_k, t_k + dt] with the input sampled at t_k held constant (zero-order hold), so the
// discretisation is exact for piecewise-constant inputs.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "auvsim/core/value_type.hpp"

namespace auvsim {

/// First-order filter τ ẋ + x = input (the dynamic surface of paper eq. 15, the reference
/// prefilter), discretised exactly:
///   x_{k+1} = x_k + (1 − e^{−dt/τ}) (input_k − x_k),
/// initialised to the first input after construction or reset (x(0) = a(0)), with the
/// derivative ẋ_k = (input_k − x_k)/τ available at every tick.
template <class V>
class alignas(sizeof(V)) FirstOrderFilterOf {
 public:
  explicit FirstOrderFilterOf(V tau_s = V{} + 1.0) : tau_(tau_s) {}

  void reset() {
    initialised_ = Mask<V>{};
    x_ = V{};
    in_ = V{};
  }
  /// Samples the input at this tick and returns the filter state x_k. The first sample after
  /// construction or reset initialises the state to the input.
  AUVSIM_VALUE_INLINE V sample(const V& input) {
    x_ = select(initialised_, x_, input);
    initialised_ = mask_all<V>();
    in_ = input;
    return x_;
  }
  V value() const { return x_; }
  /// ẋ = (input − x)/τ with the input last sampled.
  AUVSIM_VALUE_INLINE V rate() const { return (in_ - x_) / tau_; }
  /// Advances the state over dt with the last sampled input held (where initialised and
  /// dt > 0).
  AUVSIM_VALUE_INLINE void advance(const V& dt_s) {
    const Mask<V> active = mask_and(initialised_, mask_of<V>(dt_s > 0.0));
    if (!any_of(active)) return;
    // 1 − e^{−dt/τ}, accurate for dt ≪ τ: the C library's expm1, once per lane and tick length.
    const Mask<V> changed = mask_and(active, mask_of<V>(dt_s != cached_dt_));
    if (any_of(changed)) {
      for (std::size_t i = 0; i < lane_count<V>; ++i) {
        if (!lane_holds(changed, i)) continue;
        const double dt = lane_value(dt_s, i);
        set_lane_value(cached_dt_, i, dt);
        set_lane_value(cached_alpha_, i, -std::expm1(-dt / lane_value(tau_, i)));
      }
    }
    x_ = select(active, x_ + cached_alpha_ * (in_ - x_), x_);
  }
  V tau() const { return tau_; }
  Mask<V> initialised() const { return initialised_; }
  /// Its fields, its state included, for set_lane (core/value_type.hpp).
  static auto lane_fields(auto& f) {
    return std::tie(f.tau_, f.x_, f.in_, f.initialised_, f.cached_dt_, f.cached_alpha_);
  }

 private:
  V tau_;
  V x_{};
  V in_{};
  Mask<V> initialised_{};
  V cached_dt_ = V{} - 1.0;
  V cached_alpha_{};
};

/// Rectangle-rule integrator ∫x dt with two anti-windup devices:
///  * conditional integration: advance() is told whether the output the integral feeds is
///    saturated (at its upper or its lower limit) and skips any increment that would push the
///    output further into that limit (the integral is assumed to enter the output with a
///    positive sign; pass the other limit otherwise);
///  * clamping: the value is kept in ±limit (infinite by default).
template <class V>
class alignas(sizeof(V)) IntegratorOf {
 public:
  explicit IntegratorOf(V limit = V{} + std::numeric_limits<double>::infinity()) : limit_(limit) {}

  void reset() { value_ = V{}; }
  V value() const { return value_; }
  /// Adds x·dt, except where `at_upper` holds and x > 0 or `at_lower` holds and x < 0, then
  /// clamps to ±limit.
  AUVSIM_VALUE_INLINE void advance(const V& x, const V& dt_s, const Mask<V>& at_upper,
                                   const Mask<V>& at_lower) {
    const Mask<V> hold =
        mask_or(mask_and(at_upper, mask_of<V>(x > 0.0)), mask_and(at_lower, mask_of<V>(x < 0.0)));
    const V added = value_ + x * dt_s;
    // std::clamp(added, −limit, limit), lane by lane.
    const V clamped = select(mask_of<V>(added < -limit_), -limit_,
                             select(mask_of<V>(limit_ < added), limit_, added));
    value_ = select(hold, value_, clamped);
  }
  /// advance() of one run with the saturation as a direction: +1 at the upper limit, −1 at the
  /// lower, 0 free.
  void advance(double x, double dt_s,
               int saturated_direction = 0) requires std::is_same_v<V, double> {
    advance(x, dt_s, saturated_direction > 0, saturated_direction < 0);
  }
  V limit() const { return limit_; }
  /// Its fields, its value included, for set_lane (core/value_type.hpp).
  static auto lane_fields(auto& g) { return std::tie(g.limit_, g.value_); }

 private:
  V limit_;
  V value_{};
};

/// The filter and integrator of one run.
using FirstOrderFilter = FirstOrderFilterOf<double>;
using Integrator = IntegratorOf<double>;

}  // namespace auvsim

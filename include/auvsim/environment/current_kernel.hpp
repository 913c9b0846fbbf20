// The current's velocity from its parts at one time, written once over the value type (core/
// value_type.hpp): a double for one run (CurrentField::velocity_I), lanes for runs in lockstep
// (environment/current_lanes.hpp), the same bits in both by construction.
//   ψ = ψ_0 + A_ψ sin(ω t),  θ = θ_0 + A_θ sin(ω t)   where `varying` (models varying_direction
//                                                      and random_speed), else ψ_0, θ_0
//   v_I = U (cos θ cos ψ, cos θ sin ψ, sin θ),  exactly +0 where U = 0
// U and ψ_0 come from the model at that time (CurrentField::parts): the mean, the random
// speed's interpolated path, or the changing model's first-order approaches.
#pragma once

#include "auvsim/core/value_type.hpp"

namespace auvsim {

/// What the velocity at one time is made from (angles in rad, speed in m/s, ω in rad/s).
template <class V>
struct alignas(sizeof(V)) CurrentPartsOf {
  V t_s{};
  V speed_mps{};
  V heading_rad{};
  V elevation_rad{};
  V heading_amplitude_rad{};
  V elevation_amplitude_rad{};
  V angular_frequency_radps{};
  Mask<V> varying{};  ///< the direction oscillates (varying_direction, random_speed)
};

/// A velocity in {I} [m/s].
template <class V>
struct alignas(sizeof(V)) VelocityOf {
  V x{};
  V y{};
  V z{};
};

template <class V>
inline __attribute__((always_inline)) VelocityOf<V> current_velocity(const CurrentPartsOf<V>& p) {
  const Mask<V> still = mask_of<V>(p.speed_mps == 0.0);
  if (all_of(still)) return {};
  V heading = p.heading_rad;
  V elevation = p.elevation_rad;
  if (any_of(p.varying)) {
    const V wave = trig::sincos_value(p.angular_frequency_radps * p.t_s).sin;
    heading = select(p.varying, heading + p.heading_amplitude_rad * wave, heading);
    elevation = select(p.varying, elevation + p.elevation_amplitude_rad * wave, elevation);
  }
  const trig::SinCosOf<V> h = trig::sincos_value(heading);
  const trig::SinCosOf<V> e = trig::sincos_value(elevation);
  const V zero{};
  return {select(still, zero, p.speed_mps * e.cos * h.cos),
          select(still, zero, p.speed_mps * e.cos * h.sin),
          select(still, zero, p.speed_mps * e.sin)};
}

}  // namespace auvsim

// The value type of the simulation's arithmetic: a double for one run, or a vector of lanes
// (core/sincos.hpp's f64x2, f64x4, f64x8) for runs in lockstep. Code written once over it
// gives one run and each lane the same bits by construction: the same operations in the same
// order, branches as selects. The helpers below are what such code needs beyond + − × ÷:
//   Mask<V>            a comparison's result: bool for a double, a vector of all-ones/zero
//                      64-bit lanes for vectors
//   select(m, a, b)    a where m holds, else b (m ? a : b, lane by lane)
//   any_of, all_of     whether m holds in some or every lane (to skip work no lane needs)
//   lane_count<V>      1 for a double, N for N lanes
// and trig::sincos_value (core/sincos.hpp), the sine and cosine over it.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "auvsim/core/sincos.hpp"

namespace auvsim {

template <class V>
inline constexpr std::size_t lane_count = sizeof(V) / sizeof(double);

template <class V>
using Mask = std::conditional_t<std::is_same_v<V, double>, bool, trig::detail::Bits<V>>;

/// `a` where `m` holds, else `b`.
inline double select(bool m, double a, double b) { return m ? a : b; }
template <class V>
requires(!std::is_same_v<V, double>) inline V select(const Mask<V>& m, const V& a, const V& b) {
  using trig::detail::bits_of;
  using trig::detail::value_of;
  return value_of<V>((bits_of(a) & m) | (bits_of(b) & ~m));
}

/// A vector comparison's result as a Mask (the compilers give signed lanes of −1 and 0).
template <class V, class Compared>
inline Mask<V> mask_of(const Compared& compared) {
  if constexpr (std::is_same_v<V, double>) {
    return static_cast<bool>(compared);
  } else {
    return std::bit_cast<Mask<V>>(compared);
  }
}

inline bool any_of(bool m) { return m; }
inline bool all_of(bool m) { return m; }
template <class M>
requires(!std::is_same_v<M, bool>) inline bool any_of(const M& m) {
  for (std::size_t i = 0; i < sizeof(M) / sizeof(std::uint64_t); ++i) {
    if (m[i] != 0) return true;
  }
  return false;
}
template <class M>
requires(!std::is_same_v<M, bool>) inline bool all_of(const M& m) {
  for (std::size_t i = 0; i < sizeof(M) / sizeof(std::uint64_t); ++i) {
    if (m[i] == 0) return false;
  }
  return true;
}

}  // namespace auvsim

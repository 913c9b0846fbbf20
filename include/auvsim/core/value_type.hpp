// The value type of the simulation's arithmetic: a double for one run, or a vector of lanes
// (core/sincos.hpp's f64x2, f64x4, f64x8) for runs in lockstep. Code written once over it
// gives one run and each lane the same bits by construction: the same operations in the same
// order, branches as selects. The helpers below are what such code needs beyond + − × ÷:
//   Mask<V>            a comparison's result: bool for a double, a vector of all-ones/zero
//                      64-bit lanes for vectors
//   select(m, a, b)    a where m holds, else b (m ? a : b, lane by lane)
//   any_of, all_of     whether m holds in some or every lane (to skip work no lane needs)
//   mask_and, mask_or, mask_not, mask_all<V>   masks combined (&&, ||, ! for a double)
//   lane_count<V>      1 for a double, N for N lanes
//   broadcast<V>(x)    x in every lane
//   lane_value, set_lane_value, lane_holds   one lane of a value or a mask (for work done
//                      lane by lane, e.g. a C library call)
//   abs_value, clamp_value, max_value, sqrt_value, finite_mask   std::abs, std::clamp,
//                      std::max, std::sqrt and std::isfinite, lane by lane with their bits
//   wrap_angle_value, rad_to_deg_value   core/numeric.hpp's wrap_angle and rad_to_deg
//   set_lane(lanes, i, one)   lane i of a structure over V takes one run's structure over
//                      double, field by field as its lane_fields lists them; get_lane the
//                      other way
// and trig::sincos_value (core/sincos.hpp), the sine and cosine over it.
//
// Every class template with members of type V is declared alignas(sizeof(V)). Compiled for the
// x86-64 baseline, GCC lays a 32- or 64-byte vector member out at an offset that is a multiple
// of its size but gives the object only 16-byte alignment, while a lane body compiled for AVX2
// or AVX-512 (core/lane_body.hpp) moves such members with aligned instructions of their full
// width: the object itself must then be aligned to the vector's size (for a double the
// declaration changes nothing).
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <tuple>
#include <type_traits>
#include <utility>

#include "auvsim/core/numeric.hpp"
#include "auvsim/core/sincos.hpp"

// Forces the value-type code inline into each lane body (core/lane_body.hpp), so that it is
// compiled for that body's instruction set rather than called at the baseline's.
#if defined(__GNUC__) || defined(__clang__)
#define AUVSIM_VALUE_INLINE __attribute__((always_inline))
#else
#define AUVSIM_VALUE_INLINE
#endif

namespace auvsim {

template <class V>
inline constexpr std::size_t lane_count = sizeof(V) / sizeof(double);

template <class V>
using Mask = std::conditional_t<std::is_same_v<V, double>, bool, trig::detail::Bits<V>>;

/// `a` where `m` holds, else `b`.
inline AUVSIM_VALUE_INLINE double select(bool m, double a, double b) { return m ? a : b; }
template <class V>
requires(!std::is_same_v<V, double>) inline AUVSIM_VALUE_INLINE V
    select(const Mask<V>& m, const V& a, const V& b) {
  using trig::detail::bits_of;
  using trig::detail::value_of;
  return value_of<V>((bits_of(a) & m) | (bits_of(b) & ~m));
}

/// A vector comparison's result as a Mask (the compilers give signed lanes of −1 and 0).
template <class V, class Compared>
inline AUVSIM_VALUE_INLINE Mask<V> mask_of(const Compared& compared) {
  if constexpr (std::is_same_v<V, double>) {
    return static_cast<bool>(compared);
  } else {
    return std::bit_cast<Mask<V>>(compared);
  }
}

inline AUVSIM_VALUE_INLINE bool any_of(bool m) { return m; }
inline AUVSIM_VALUE_INLINE bool all_of(bool m) { return m; }
template <class M>
requires(!std::is_same_v<M, bool>) inline AUVSIM_VALUE_INLINE bool any_of(const M& m) {
  for (std::size_t i = 0; i < sizeof(M) / sizeof(std::uint64_t); ++i) {
    if (m[i] != 0) return true;
  }
  return false;
}
template <class M>
requires(!std::is_same_v<M, bool>) inline AUVSIM_VALUE_INLINE bool all_of(const M& m) {
  for (std::size_t i = 0; i < sizeof(M) / sizeof(std::uint64_t); ++i) {
    if (m[i] == 0) return false;
  }
  return true;
}

/// Masks combined lane by lane: a && b, a || b, !a for a double's bool.
template <class M>
inline AUVSIM_VALUE_INLINE M mask_and(const M& a, const M& b) {
  if constexpr (std::is_same_v<M, bool>) {
    return a && b;
  } else {
    return a & b;
  }
}
template <class M>
inline AUVSIM_VALUE_INLINE M mask_or(const M& a, const M& b) {
  if constexpr (std::is_same_v<M, bool>) {
    return a || b;
  } else {
    return a | b;
  }
}
template <class M>
inline AUVSIM_VALUE_INLINE M mask_not(const M& a) {
  if constexpr (std::is_same_v<M, bool>) {
    return !a;
  } else {
    return ~a;
  }
}
/// The mask that holds in every lane.
template <class V>
inline AUVSIM_VALUE_INLINE Mask<V> mask_all() {
  return mask_not(Mask<V>{});
}

/// x in every lane, bit for bit (V{} + x would turn −0 into +0).
template <class V>
inline AUVSIM_VALUE_INLINE V broadcast(double x) {
  if constexpr (std::is_same_v<V, double>) {
    return x;
  } else {
    V v;
    for (std::size_t i = 0; i < lane_count<V>; ++i) v[i] = x;
    return v;
  }
}

/// Lane i of v (v itself for a double).
template <class V>
inline AUVSIM_VALUE_INLINE double lane_value(const V& v, std::size_t i) {
  if constexpr (std::is_same_v<V, double>) {
    (void)i;
    return v;
  } else {
    return v[i];
  }
}
/// Sets lane i of v to x (v itself for a double); of a mask, to all ones where x holds.
template <class V, class X>
inline AUVSIM_VALUE_INLINE void set_lane_value(V& v, std::size_t i, X x) {
  static_assert(std::is_same_v<X, double> || std::is_same_v<X, bool>);
  if constexpr (std::is_same_v<V, double> || std::is_same_v<V, bool>) {
    (void)i;
    v = x;
  } else if constexpr (std::is_same_v<X, bool>) {
    v[i] = x ? ~std::uint64_t{0} : std::uint64_t{0};
  } else {
    v[i] = x;
  }
}
/// Whether mask m holds in lane i.
template <class M>
inline AUVSIM_VALUE_INLINE bool lane_holds(const M& m, std::size_t i) {
  if constexpr (std::is_same_v<M, bool>) {
    (void)i;
    return m;
  } else {
    return m[i] != 0;
  }
}

/// |x|: the sign bit cleared, as std::abs (|−0| = +0, NaN keeps its payload).
template <class V>
inline AUVSIM_VALUE_INLINE V abs_value(const V& x) {
  if constexpr (std::is_same_v<V, double>) {
    return std::abs(x);
  } else {
    using trig::detail::bits_of;
    using trig::detail::kSignBit;
    using trig::detail::value_of;
    return value_of<V>(bits_of(x) & ~kSignBit);
  }
}

/// std::clamp(x, lo, hi): lo where x < lo, else hi where hi < x, else x (NaN stays NaN).
template <class V>
inline AUVSIM_VALUE_INLINE V clamp_value(const V& x, const V& lo, const V& hi) {
  if constexpr (std::is_same_v<V, double>) {
    return std::clamp(x, lo, hi);
  } else {
    return select(mask_of<V>(x < lo), lo, select(mask_of<V>(hi < x), hi, x));
  }
}

/// std::max(a, b): b where a < b, else a.
template <class V>
inline AUVSIM_VALUE_INLINE V max_value(const V& a, const V& b) {
  if constexpr (std::is_same_v<V, double>) {
    return std::max(a, b);
  } else {
    return select(mask_of<V>(a < b), b, a);
  }
}

/// √x, correctly rounded (IEEE 754), so any instruction that computes it gives the same bits.
template <class V>
inline AUVSIM_VALUE_INLINE V sqrt_value(const V& x) {
  if constexpr (std::is_same_v<V, double>) {
    return std::sqrt(x);
  } else {
    V out;
    for (std::size_t i = 0; i < lane_count<V>; ++i) out[i] = std::sqrt(x[i]);
    return out;
  }
}

/// Whether x is finite (neither infinite nor NaN), lane by lane.
template <class V>
inline AUVSIM_VALUE_INLINE Mask<V> finite_mask(const V& x) {
  if constexpr (std::is_same_v<V, double>) {
    return std::isfinite(x);
  } else {
    return mask_of<V>(abs_value(x) < std::numeric_limits<double>::infinity());
  }
}

/// wrap_angle (core/numeric.hpp) over the value type, lane by lane.
template <class V>
inline AUVSIM_VALUE_INLINE V wrap_angle_value(const V& rad) {
  if constexpr (std::is_same_v<V, double>) {
    return wrap_angle(rad);
  } else {
    // Most ticks every lane is already in (−π, π], which wrap_angle returns unchanged.
    if (all_of(mask_and(mask_of<V>(rad > -kPi), mask_of<V>(rad <= kPi)))) return rad;
    V out;
    for (std::size_t i = 0; i < lane_count<V>; ++i) out[i] = wrap_angle(rad[i]);
    return out;
  }
}

/// rad_to_deg (core/numeric.hpp) over the value type.
template <class V>
inline AUVSIM_VALUE_INLINE V rad_to_deg_value(const V& rad) {
  return rad * 180.0 / kPi;
}

/// Lane i of `lanes` takes `one`: a double or a bool (set_lane_value), an enum
/// (assigned: a mode the block's lanes share, which the caller checks they agree on), or a
/// structure whose static lane_fields(s) ties its fields in one order for every value type.
template <class Lanes, class One>
inline void set_lane(Lanes& lanes, std::size_t i, const One& one) {
  if constexpr (std::is_same_v<One, double> || std::is_same_v<One, bool>) {
    set_lane_value(lanes, i, one);
  } else if constexpr (std::is_enum_v<One>) {
    lanes = one;
  } else {
    auto to = Lanes::lane_fields(lanes);
    const auto from = One::lane_fields(one);
    [&]<std::size_t... k>(std::index_sequence<k...>) {
      (set_lane(std::get<k>(to), i, std::get<k>(from)), ...);
    }
    (std::make_index_sequence<std::tuple_size_v<decltype(to)>>{});
  }
}

/// `one` takes lane i of `lanes`: set_lane the other way.
template <class Lanes, class One>
inline void get_lane(const Lanes& lanes, std::size_t i, One& one) {
  if constexpr (std::is_same_v<One, double>) {
    one = lane_value(lanes, i);
  } else if constexpr (std::is_same_v<One, bool>) {
    one = lane_holds(lanes, i);
  } else if constexpr (std::is_enum_v<One>) {
    one = lanes;
  } else {
    const auto from = Lanes::lane_fields(lanes);
    auto to = One::lane_fields(one);
    [&]<std::size_t... k>(std::index_sequence<k...>) {
      (get_lane(std::get<k>(from), i, std::get<k>(to)), ...);
    }
    (std::make_index_sequence<std::tuple_size_v<decltype(to)>>{});
  }
}

}  // namespace auvsim

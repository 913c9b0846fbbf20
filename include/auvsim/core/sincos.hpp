// auvsim's own sine and cosine, written once over the value type: a double, or a vector of
// lanes (GCC/Clang vector types of 2, 4 or 8 doubles). The same operations in the same order on
// every value type, with no fused multiply-add, give one run and a lane of a batch the same bits
// by construction, on every instruction set; the simulation calls these instead of the C
// library's sin and cos, whose bits differ between processors with and without FMA
// (docs/performance.md, "Sine and cosine").
//
// Method (for |x| ≤ kSinCosReductionLimit_rad = 2^20 rad):
//   reduction  k = round(x · 2/π) (by adding and subtracting 1.5·2^52, round to nearest even),
//              r = x − k·C1 − k·C2 − k·C3 − k·C4 with π/2 = C1 + C2 + C3 + C4 + O(2^-160)
//              (Cody–Waite; C1..C3 carry 33 bits, so k·Ci is exact for |k| < 2^20), |r| ≤ π/4
//   kernels    sin r = r + r z S(z),  cos r = w + ((1 − w) − z/2 + z² C(z)),  z = r², w = 1 − z/2,
//              S and C the Taylor series of sin and cos economised (Chebyshev) to degrees 6
//              and 5 in z on |r| ≤ 1.001·π/4, evaluated by Estrin's scheme; (1 − w) − z/2 is
//              the rounding error of w, exact; r_lo enters to first order
//   quadrant   q = k mod 4 read from the low bits of the rounded sum: sin x = ±(sin r or cos r),
//              cos x = ±(cos r or sin r), chosen and signed by bit operations, not branches
// Beyond 2^20 rad (and for ±∞) both value types take the C library's std::sin and std::cos for
// that element: the same bits in both paths, processor-dependent there only. NaN in, NaN out.
// Accuracy, measured against long double (tests/trig_test.cpp, `auvsim_trig_accuracy`): see
// docs/performance.md.
//
// Every file that instantiates sincos_of must be compiled with -ffp-contract=off and without
// -ffast-math (CMake: every auvsim target; the checks below refuse a build without them where
// the processor could fuse).
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "auvsim/core/lane_body.hpp"

#if defined(__FAST_MATH__)
#error "auvsim's sine and cosine need IEEE arithmetic: build without -ffast-math"
#endif
#if defined(__FMA__) && !defined(AUVSIM_FP_CONTRACT_OFF)
#error \
    "auvsim's sine and cosine need -ffp-contract=off (and -DAUVSIM_FP_CONTRACT_OFF) on a processor with FMA"
#endif
#if defined(__clang__)
#pragma clang fp contract(off)
#endif

namespace auvsim {

/// A sine and a cosine.
struct SinCos {
  double sin = 0;
  double cos = 1;
};

}  // namespace auvsim

namespace auvsim::trig {

/// Vectors of lanes of doubles and of their bits (GCC and Clang vector extensions).
using f64x2 = double __attribute__((vector_size(16)));
using f64x4 = double __attribute__((vector_size(32)));
using f64x8 = double __attribute__((vector_size(64)));
using u64x2 = std::uint64_t __attribute__((vector_size(16)));
using u64x4 = std::uint64_t __attribute__((vector_size(32)));
using u64x8 = std::uint64_t __attribute__((vector_size(64)));

/// The arguments up to which the reduction is exact [rad]; beyond, the C library's functions.
inline constexpr double kSinCosReductionLimit_rad = 0x1p20;

/// A sine and a cosine of one value type.
template <class V>
struct alignas(sizeof(V)) SinCosOf {
  V sin;
  V cos;
};

namespace detail {

/// The bits of a value type: std::uint64_t for a double, the unsigned vector for lanes.
template <class V>
struct BitsOf;
template <>
struct BitsOf<double> {
  using type = std::uint64_t;
};
template <>
struct BitsOf<f64x2> {
  using type = u64x2;
};
template <>
struct BitsOf<f64x4> {
  using type = u64x4;
};
template <>
struct BitsOf<f64x8> {
  using type = u64x8;
};
template <class V>
using Bits = typename BitsOf<V>::type;

template <class V>
inline Bits<V> bits_of(const V& v) {
  return std::bit_cast<Bits<V>>(v);
}
template <class V>
inline V value_of(const Bits<V>& b) {
  return std::bit_cast<V>(b);
}

inline constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
inline constexpr double kRoundingShift = 0x1.8p52;  ///< x + 1.5·2^52 − 1.5·2^52 rounds x
inline constexpr double kPiOver2Part1 = 0x1.921fb544p+0;
inline constexpr double kPiOver2Part2 = 0x1.0b4611a6p-34;
inline constexpr double kPiOver2Part3 = 0x1.3198a2ep-69;
inline constexpr double kPiOver2Part4 = 0x1.b839a252049c1p-104;
inline constexpr std::uint64_t kSignBit = 0x8000000000000000u;

}  // namespace detail

namespace detail {

/// x − k·π/2 as r_hi + r_lo (|r_hi| ≤ π/4, |r_lo| ≤ ½ ulp(r_hi)), z = r_hi², and the bits
/// whose lowest two hold k mod 4.
template <class V>
struct Reduced {
  V r_hi;
  V r_lo;
  V z;
  Bits<V> quadrant;
};

/// Below this |x| [rad] k is 0 for certain (x·2/π < 0.4974), and the reduction gives r_hi = x,
/// r_lo = +0 (−0 becomes +0, which no result shows: sign_of_zero restores sin(−0)).
inline constexpr double kNoReductionBelow_rad = 0x1.9p-1;

/// Whether every lane of x is below kNoReductionBelow_rad in magnitude.
template <class V>
inline __attribute__((always_inline)) bool all_unreduced(const V& x) {
  const Bits<V> magnitude = bits_of(x) & ~kSignBit;
  if constexpr (std::is_same_v<V, double>) {
    return magnitude < std::bit_cast<std::uint64_t>(kNoReductionBelow_rad);
  } else {
    for (std::size_t i = 0; i < sizeof(V) / sizeof(double); ++i) {
      if (!(magnitude[i] < std::bit_cast<std::uint64_t>(kNoReductionBelow_rad))) return false;
    }
    return true;
  }
}

template <class V>
inline __attribute__((always_inline)) Reduced<V> reduce(const V& x) {
  // Small arguments skip the reduction: the same values it would give (k = 0).
  if (all_unreduced(x)) return {x, V{}, x * x, Bits<V>{}};
  // k = round(x·2/π); the low bits of the shifted sum hold k in two's complement.
  const V shifted = x * kTwoOverPi + kRoundingShift;
  const V k = shifted - kRoundingShift;
  // r = x − k·π/2 as r_hi + r_lo: x − k·C1 is exact (Sterbenz), its difference with k·C2 is
  // split into the rounded value and its exact error (TwoSum), the parts C3, C4 join the error.
  const V r1 = x - k * kPiOver2Part1;
  const V minus_w = -(k * kPiOver2Part2);
  const V r_rounded = r1 + minus_w;
  const V w_rounded = r_rounded - r1;
  const V sum_error = (r1 - (r_rounded - w_rounded)) + (minus_w - w_rounded);
  const V tail = sum_error - (k * kPiOver2Part3 + k * kPiOver2Part4);
  // Renormalised (Fast2Sum) so that |r_lo| ≤ ½ ulp(r_hi): the kernels take r_lo to first order
  // only.
  const V r_hi = r_rounded + tail;
  const V r_lo = tail - (r_hi - r_rounded);
  return {r_hi, r_lo, r_hi * r_hi, bits_of(shifted)};
}

/// sin(r_hi + r_lo) ≈ sin r_hi + r_lo cos r_hi, with sin r = r + r z S(z): S of degree 6 in z,
/// Chebyshev-economised from the Taylor series on |r| ≤ 1.001·π/4 (its dropped terms below
/// 2e-20), evaluated by Estrin's scheme (a third of Horner's chain of dependent operations).
template <class V>
inline __attribute__((always_inline)) V sin_kernel(const Reduced<V>& r) {
  const V& z = r.z;
  const V z2 = z * z;
  const V z4 = z2 * z2;
  const V p01 = -0x1.5555555555555p-3 + z * 0x1.1111111111110p-7;
  const V p23 = -0x1.a01a01a019927p-13 + z * 0x1.71de3a545e7bep-19;
  const V p45 = -0x1.ae64540f1e2ecp-26 + z * 0x1.61217c25bbdebp-33;
  const V series = (p01 + z2 * p23) + z4 * (p45 + z2 * -0x1.ab161e8989a0dp-41);
  const V half_z = 0.5 * z;
  return r.r_hi + (r.r_hi * z * series + (r.r_lo - r.r_lo * half_z));
}

/// cos(r_hi + r_lo) ≈ cos r_hi − r_lo sin r_hi, with cos r = 1 − z/2 + z² C(z): C of degree 5,
/// economised likewise (dropped terms below 2e-18), and 1 − z/2's rounding error added back.
template <class V>
inline __attribute__((always_inline)) V cos_kernel(const Reduced<V>& r) {
  const V& z = r.z;
  const V z2 = z * z;
  const V z4 = z2 * z2;
  const V p01 = 0x1.5555555555555p-5 + z * -0x1.6c16c16c16960p-10;
  const V p23 = 0x1.a01a019f4d1b7p-16 + z * -0x1.27e4fa15cbc92p-22;
  const V p45 = 0x1.1eeb66c3b6c22p-29 + z * -0x1.907c16eed46b6p-37;
  const V series = (p01 + z2 * p23) + z4 * p45;
  const V half_z = 0.5 * z;
  const V w = 1.0 - half_z;
  return w + (((1.0 - w) - half_z) + (z2 * series - r.r_hi * r.r_lo));
}

/// x's sign bit where x is ±0, else 0: sin(−0) = −0, which the sums of sin_kernel give as +0
/// (m | −m has its top bit clear only for m = 0).
template <class V>
inline __attribute__((always_inline)) Bits<V> sign_of_zero(const V& x) {
  using B = Bits<V>;
  const B magnitude_bits = bits_of(x) << 1;
  const B x_is_zero = B{} - (((magnitude_bits | (B{} - magnitude_bits)) >> 63) ^ std::uint64_t{1});
  return bits_of(x) & kSignBit & x_is_zero;
}

}  // namespace detail

/// sin x and cos x for |x| ≤ kSinCosReductionLimit_rad (any x gives finite or NaN values, but
/// beyond the limit they are not the sine and cosine: sincos_of and sin_cos_lanes handle it).
/// One source for every value type V: double or f64x2/f64x4/f64x8.
template <class V>
inline __attribute__((always_inline)) SinCosOf<V> sincos_reduced(const V& x) {
  using namespace detail;
  using B = Bits<V>;
  const Reduced<V> r = reduce(x);
  const B quadrant = r.quadrant;
  // Odd quadrants swap sine and cosine; quadrants 2, 3 negate the sine, 1, 2 the cosine.
  const B swap = B{} - (quadrant & std::uint64_t{1});
  const B sin_negative = (B{} - ((quadrant >> 1) & std::uint64_t{1})) & kSignBit;
  const B cos_negative =
      (B{} - (((quadrant + std::uint64_t{1}) >> 1) & std::uint64_t{1})) & kSignBit;
  const B sin_bits = bits_of(sin_kernel(r)) | sign_of_zero(x);
  const B cos_bits = bits_of(cos_kernel(r));
  return {value_of<V>(((sin_bits & ~swap) | (cos_bits & swap)) ^ sin_negative),
          value_of<V>(((cos_bits & ~swap) | (sin_bits & swap)) ^ cos_negative)};
}

/// Whether |x| is beyond the reduction's limit (±∞ included, NaN not).
inline bool beyond_reduction_limit(double x) { return std::abs(x) > kSinCosReductionLimit_rad; }

/// sin x and cos x of one double: the reduced kernel, the C library beyond 2^20 rad.
inline SinCos sincos_of(double x) {
  if (beyond_reduction_limit(x)) return {std::sin(x), std::cos(x)};
  const SinCosOf<double> out = sincos_reduced(x);
  return {out.sin, out.cos};
}

/// sin x alone: sincos_of(x).sin bit for bit, with only the kernel its quadrant needs.
inline double sin(double x) {
  using namespace detail;
  if (beyond_reduction_limit(x)) return std::sin(x);
  const Reduced<double> r = reduce(x);
  const std::uint64_t bits =
      (r.quadrant & 1u) != 0 ? bits_of(cos_kernel(r)) : bits_of(sin_kernel(r)) | sign_of_zero(x);
  return value_of<double>(bits ^ (((r.quadrant >> 1) & 1u) != 0 ? kSignBit : 0));
}
/// cos x alone: sincos_of(x).cos bit for bit, with only the kernel its quadrant needs.
inline double cos(double x) {
  using namespace detail;
  if (beyond_reduction_limit(x)) return std::cos(x);
  const Reduced<double> r = reduce(x);
  const std::uint64_t bits =
      (r.quadrant & 1u) != 0 ? bits_of(sin_kernel(r)) | sign_of_zero(x) : bits_of(cos_kernel(r));
  return value_of<double>(bits ^ ((((r.quadrant + 1u) >> 1) & 1u) != 0 ? kSignBit : 0));
}

/// sin and cos over the value type: sincos_of for a double; for lanes the vector kernel, each
/// lane beyond the reduction's limit from sincos_of (so every lane equals it bit for bit).
template <class V>
inline __attribute__((always_inline)) SinCosOf<V> sincos_value(const V& x) {
  if constexpr (std::is_same_v<V, double>) {
    const SinCos s = sincos_of(x);
    return {s.sin, s.cos};
  } else {
    SinCosOf<V> out = sincos_reduced(x);
    for (std::size_t i = 0; i < sizeof(V) / sizeof(double); ++i) {
      if (beyond_reduction_limit(x[i])) {
        const SinCos s = sincos_of(x[i]);
        out.sin[i] = s.sin;
        out.cos[i] = s.cos;
      }
    }
    return out;
  }
}

/// sincos_value of N lanes (N = 2, 4 or 8) held in arrays.
template <class V, std::size_t N>
inline __attribute__((always_inline)) void sin_cos_lanes(const double* x, double* sin_out,
                                                         double* cos_out) {
  static_assert(sizeof(V) == N * sizeof(double));
  V v;
  __builtin_memcpy(&v, x, sizeof(V));
  const SinCosOf<V> out = sincos_value(v);
  __builtin_memcpy(sin_out, &out.sin, sizeof(V));
  __builtin_memcpy(cos_out, &out.cos, sizeof(V));
}

using auvsim::lane_body_available;
using auvsim::LaneBody;

/// sin and cos of every x[i] with the chosen body (the remainder past a multiple of its width
/// by sincos_of); every result equals sincos_of(x[i]) bit for bit. Throws std::invalid_argument
/// for a body the processor cannot run.
void sin_cos_batch(LaneBody body, const double* x, double* sin_out, double* cos_out,
                   std::size_t count);

}  // namespace auvsim::trig

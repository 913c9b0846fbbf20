// Which instruction set the vector lanes of a lockstep block run on (the lane bodies of the
// sine and cosine, the current and the plant's RK4 step). Every body gives the same bits as one
// run alone, by construction (core/value_type.hpp, core/sincos.hpp); the choice is speed only.
#pragma once

#include <string_view>

namespace auvsim {

/// The lane bodies this build has: scalar (one double at a time; the plant and current lanes
/// take the SSE2 body for it), SSE2 (2 lanes per register), AVX2 (4), AVX-512 (8). Each runs
/// only where the processor has its instructions.
enum class LaneBody { scalar, sse2, avx2, avx512 };

/// Whether this processor can run `body`.
bool lane_body_available(LaneBody body);

/// "scalar", "sse2", "avx2" or "avx512".
std::string_view lane_body_name(LaneBody body);

/// Throws std::invalid_argument, naming `what` (the caller) and the body, where the processor
/// cannot run `body`.
void require_lane_body(LaneBody body, std::string_view what);

/// Calls `sse2()`, `avx2()` or `avx512()` as `body` says (scalar takes the SSE2 body), after
/// require_lane_body(body, what).
template <class Sse2, class Avx2, class Avx512>
void run_lane_body(LaneBody body, std::string_view what, const Sse2& sse2, const Avx2& avx2,
                   const Avx512& avx512) {
  require_lane_body(body, what);
  switch (body) {
    case LaneBody::scalar:
    case LaneBody::sse2:
      return sse2();
    case LaneBody::avx2:
      return avx2();
    case LaneBody::avx512:
      return avx512();
  }
}

/// The body lockstep runs use by default, chosen once when first asked: the environment
/// variable AUVSIM_LANE_BODY ("sse2", "avx2" or "avx512") where it is set, else the widest the
/// processor has. AVX-512 is the default where it exists because whole lockstep runs were
/// faster with it on the processor measured (docs/performance.md); on a processor that lowers
/// its clock for AVX-512, AUVSIM_LANE_BODY=avx2 may be faster. Throws std::invalid_argument
/// for a value it does not know or a body the processor cannot run.
LaneBody preferred_lane_body();

}  // namespace auvsim

// The target attribute of one lane body's function (x86-64 with GCC or Clang; elsewhere the
// vector types are lowered to what the processor has and the attribute is empty).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define AUVSIM_LANE_TARGET(isa) __attribute__((target(isa)))
#else
#define AUVSIM_LANE_TARGET(isa)
#endif

// The lane bodies of auvsim's sine and cosine (core/sincos.hpp), each compiled for its
// instruction set by a target attribute and run only where the processor has it.
#include "auvsim/core/sincos.hpp"

namespace auvsim::trig {

namespace {

template <class V, std::size_t N>
inline __attribute__((always_inline)) void run_lanes(const double* x, double* sin_out,
                                                     double* cos_out, std::size_t count) {
  std::size_t i = 0;
  for (; i + N <= count; i += N) sin_cos_lanes<V, N>(x + i, sin_out + i, cos_out + i);
  for (; i < count; ++i) {
    const SinCos s = sincos_of(x[i]);
    sin_out[i] = s.sin;
    cos_out[i] = s.cos;
  }
}

// One body per width: one double at a time, then 2, 4 and 8 lanes, each compiled for its
// instruction set (core/lane_body.hpp; elsewhere the vector types are lowered to what the
// processor has).
void batch_scalar(const double* x, double* sin_out, double* cos_out, std::size_t count) {
  run_lanes<double, 1>(x, sin_out, cos_out, count);
}
AUVSIM_LANE_TARGET("sse2")
void batch_sse2(const double* x, double* sin_out, double* cos_out, std::size_t count) {
  run_lanes<f64x2, 2>(x, sin_out, cos_out, count);
}
AUVSIM_LANE_TARGET("avx2")
void batch_avx2(const double* x, double* sin_out, double* cos_out, std::size_t count) {
  run_lanes<f64x4, 4>(x, sin_out, cos_out, count);
}
AUVSIM_LANE_TARGET("avx512f")
void batch_avx512(const double* x, double* sin_out, double* cos_out, std::size_t count) {
  run_lanes<f64x8, 8>(x, sin_out, cos_out, count);
}

}  // namespace

void sin_cos_batch(LaneBody body, const double* x, double* sin_out, double* cos_out,
                   std::size_t count) {
  require_lane_body(body, "sin_cos_batch");
  switch (body) {
    case LaneBody::scalar:
      return batch_scalar(x, sin_out, cos_out, count);
    case LaneBody::sse2:
      return batch_sse2(x, sin_out, cos_out, count);
    case LaneBody::avx2:
      return batch_avx2(x, sin_out, cos_out, count);
    case LaneBody::avx512:
      return batch_avx512(x, sin_out, cos_out, count);
  }
}

}  // namespace auvsim::trig

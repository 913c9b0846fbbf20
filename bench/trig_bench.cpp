// The sine and cosine: the C library's std::sin + std::cos against auvsim's sincos_of, one at a
// time (independent calls, and chained calls that wait for each other) and by each lane body the
// processor can run, over angles uniform in ±4π (seeded). Time per argument (sine and cosine
// both).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "auvsim/core/sincos.hpp"

namespace {

constexpr std::size_t kArguments = 4096;

const std::vector<double>& angles() {
  static const std::vector<double> x = [] {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> draw(-12.566370614359172, 12.566370614359172);
    std::vector<double> v(kArguments);
    for (double& a : v) a = draw(random);
    return v;
  }();
  return x;
}

/// The C library's pair and auvsim's, as one callable each.
auvsim::SinCos libm_sincos(double a) { return {std::sin(a), std::cos(a)}; }
auvsim::SinCos own_sincos(double a) { return auvsim::trig::sincos_of(a); }

/// Throughput: independent calls, which the processor may overlap.
template <auvsim::SinCos (*SinCosOf)(double)>
void BM_SinCos_independent(benchmark::State& state) {
  const std::vector<double>& x = angles();
  std::vector<double> s(x.size()), c(x.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auvsim::SinCos v = SinCosOf(x[i]);
      s[i] = v.sin;
      c[i] = v.cos;
    }
    benchmark::DoNotOptimize(s.data());
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * x.size()));
}

// Latency, as a run meets it: each argument depends on the previous result (x_i + 10⁻³ sin),
// so the calls cannot overlap. Half the angles are below 0.78 rad (the pitch), half up to 4π.
template <auvsim::SinCos (*SinCosOf)(double)>
void BM_SinCos_chained(benchmark::State& state) {
  const std::vector<double>& x = angles();
  for (auto _ : state) {
    double carry = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double a = (i % 2 == 0 ? x[i] * 0.0625 : x[i]) + 1e-3 * carry;
      const auvsim::SinCos v = SinCosOf(a);
      carry = v.sin + v.cos;
    }
    benchmark::DoNotOptimize(carry);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * x.size()));
}

// The names docs/performance.md cites.
BENCHMARK(BM_SinCos_independent<libm_sincos>)->Name("BM_SinCos_libm");
BENCHMARK(BM_SinCos_independent<own_sincos>)->Name("BM_SinCos_auvsim");
BENCHMARK(BM_SinCos_chained<libm_sincos>)->Name("BM_SinCos_chained_libm");
BENCHMARK(BM_SinCos_chained<own_sincos>)->Name("BM_SinCos_chained_auvsim");

void BM_SinCos_lanes(benchmark::State& state) {
  const auto body = static_cast<auvsim::trig::LaneBody>(state.range(0));
  if (!auvsim::trig::lane_body_available(body)) {
    state.SkipWithError("this processor cannot run the body");
    return;
  }
  const std::vector<double>& x = angles();
  std::vector<double> s(x.size()), c(x.size());
  for (auto _ : state) {
    auvsim::trig::sin_cos_batch(body, x.data(), s.data(), c.data(), x.size());
    benchmark::DoNotOptimize(s.data());
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * x.size()));
}
// 0 scalar, 1 SSE2 (2 lanes), 2 AVX2 (4), 3 AVX-512 (8): auvsim::trig::LaneBody.
BENCHMARK(BM_SinCos_lanes)->DenseRange(0, 3);

}  // namespace

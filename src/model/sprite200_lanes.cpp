// Compiled with -fno-math-errno (std::sqrt becomes one instruction, its argument is a sum of
// squares) and -fopenmp-simd (the `omp simd` loops below), and, as the whole library, with
// -ffp-contract=off (no fused multiply-add, so the lanes give the scalar plant's bits); see
// CMakeLists.txt.
#include "auvsim/model/sprite200_lanes.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "auvsim/core/trig.hpp"

namespace auvsim {

namespace {

constexpr std::size_t W = kPlantLanes;

// Inlined into each instruction set's body of rk4_step_lanes, so that each is vectorised for it.
#if defined(__GNUC__)
#define AUVSIM_LANES_INLINE inline __attribute__((always_inline))
#else
#define AUVSIM_LANES_INLINE inline
#endif
using Rows = double[kStateSize][W];

/// Stage trigonometry of every lane (core/trig.hpp: sin_cos_near), the Taylor series for all
/// lanes at once and sin_cos (core/sincos.hpp) afterwards for a lane that turned more than 1/32
/// rad.
AUVSIM_LANES_INLINE void stage_trig(const PlantLanes& in, const Rows& x, double* sin_theta,
                                    double* cos_theta, double* sin_psi, double* cos_psi) {
  // `pick` where the mask is all ones, else `other`, by the bits: a select that GCC cannot turn
  // back into a branch (it sank the series into one where the select was a ?:, and then
  // vectorised this loop only for AVX-512, whose masks can guard the series' operations).
  const auto blend = [](std::uint64_t mask, double pick, double other) {
    return std::bit_cast<double>((std::bit_cast<std::uint64_t>(pick) & mask) |
                                 (std::bit_cast<std::uint64_t>(other) & ~mask));
  };
  const auto near = [&](double angle, double base_angle, double base_sin, double base_cos,
                        double& out_sin, double& out_cos) {
    // sin_cos_near without its branches: the series everywhere, the base where d is 0.
    const double d = angle - base_angle;
    const SinCos sum = sin_cos_of_sum({base_sin, base_cos}, sin_cos_of_small(d));
    const std::uint64_t unmoved = d == 0 ? ~std::uint64_t{0} : 0;
    out_sin = blend(unmoved, base_sin, sum.sin);
    out_cos = blend(unmoved, base_cos, sum.cos);
  };
  std::uint64_t far = 0;  // nonzero where a lane turned more than the series' range
#pragma omp simd reduction(| : far)
  for (std::size_t l = 0; l < W; ++l) {
    near(x[kTheta][l], in.theta_rad[l], in.sin_theta[l], in.cos_theta[l], sin_theta[l],
         cos_theta[l]);
    near(x[kPsi][l], in.psi_rad[l], in.sin_psi[l], in.cos_psi[l], sin_psi[l], cos_psi[l]);
    const bool theta_far =
        !(std::abs(x[kTheta][l] - in.theta_rad[l]) <= kSinCosNearMaxIncrement_rad);
    const bool psi_far = !(std::abs(x[kPsi][l] - in.psi_rad[l]) <= kSinCosNearMaxIncrement_rad);
    far |= (theta_far ? ~std::uint64_t{0} : 0) | (psi_far ? ~std::uint64_t{0} : 0);
  }
  if (far == 0) return;
  for (std::size_t l = 0; l < W; ++l) {
    if (!(std::abs(x[kTheta][l] - in.theta_rad[l]) <= kSinCosNearMaxIncrement_rad)) {
      const SinCos theta = sin_cos(x[kTheta][l]);
      sin_theta[l] = theta.sin;
      cos_theta[l] = theta.cos;
    }
    if (!(std::abs(x[kPsi][l] - in.psi_rad[l]) <= kSinCosNearMaxIncrement_rad)) {
      const SinCos psi = sin_cos(x[kPsi][l]);
      sin_psi[l] = psi.sin;
      cos_psi[l] = psi.cos;
    }
  }
}

/// k = f(x) for every lane with the current of `stage` (0 start, 1 middle, 2 end).
AUVSIM_LANES_INLINE void derivative_lanes(const Sprite200Constants& c, const PlantLanes& in,
                                          const Rows& x, std::size_t stage, Rows& k) {
  alignas(64) double st[W], ct[W], sp[W], cp[W];
  stage_trig(in, x, st, ct, sp, cp);
  const auto& current = in.current_I_mps[stage];
#pragma omp simd
  for (std::size_t l = 0; l < W; ++l) {
    sprite200_derivative<W>(c, &x[0][l], in.rudder_command_rad[l], in.elevator_command_rad[l],
                            in.thrust_N[l], current[0][l], current[1][l], current[2][l], st[l],
                            ct[l], sp[l], cp[l], &k[0][l]);
  }
}

AUVSIM_LANES_INLINE void add_scaled(const Rows& a, const Rows& b, double scale, Rows& out) {
  for (std::size_t i = 0; i < kStateSize; ++i) {
#pragma omp simd
    for (std::size_t l = 0; l < W; ++l) out[i][l] = a[i][l] + scale * b[i][l];
  }
}

AUVSIM_LANES_INLINE void rk4_lanes(const Sprite200Constants& c, PlantLanes& lanes, double h) {
  alignas(64) Rows k1, k2, k3, k4, x;
  const Rows& s = lanes.state;
  derivative_lanes(c, lanes, s, 0, k1);
  add_scaled(s, k1, 0.5 * h, x);
  derivative_lanes(c, lanes, x, 1, k2);
  add_scaled(s, k2, 0.5 * h, x);
  derivative_lanes(c, lanes, x, 1, k3);
  add_scaled(s, k3, h, x);
  derivative_lanes(c, lanes, x, 2, k4);
  for (std::size_t i = 0; i < kStateSize; ++i) {
#pragma omp simd
    for (std::size_t l = 0; l < W; ++l) {
      lanes.state[i][l] =
          s[i][l] + h / 6.0 * (k1[i][l] + 2.0 * k2[i][l] + 2.0 * k3[i][l] + k4[i][l]);
    }
  }
  const double rudder = c.rudder_limit_rad;
  const double elevator = c.elevator_limit_rad;
#pragma omp simd
  for (std::size_t l = 0; l < W; ++l) {
    lanes.state[kRudder][l] = std::clamp(lanes.state[kRudder][l], -rudder, rudder);
    lanes.state[kElevator][l] = std::clamp(lanes.state[kElevator][l], -elevator, elevator);
  }
}

}  // namespace

void set_plant_lane(PlantLanes& lanes, std::size_t lane, const PlantState& state,
                    const PlantInput& input, const Vector3& current_start,
                    const Vector3& current_middle, const Vector3& current_end,
                    const AttitudeTrig& trig) {
  for (std::size_t i = 0; i < kStateSize; ++i) lanes.state[i][lane] = state[i];
  lanes.rudder_command_rad[lane] = input.rudder_command_rad;
  lanes.elevator_command_rad[lane] = input.elevator_command_rad;
  lanes.thrust_N[lane] = input.thrust_N;
  const Vector3* currents[3] = {&current_start, &current_middle, &current_end};
  for (std::size_t stage = 0; stage < 3; ++stage) {
    lanes.current_I_mps[stage][0][lane] = currents[stage]->x;
    lanes.current_I_mps[stage][1][lane] = currents[stage]->y;
    lanes.current_I_mps[stage][2][lane] = currents[stage]->z;
  }
  lanes.theta_rad[lane] = trig.theta_rad;
  lanes.psi_rad[lane] = trig.psi_rad;
  lanes.sin_theta[lane] = trig.theta.sin;
  lanes.cos_theta[lane] = trig.theta.cos;
  lanes.sin_psi[lane] = trig.psi.sin;
  lanes.cos_psi[lane] = trig.psi.cos;
}

PlantState plant_lane_state(const PlantLanes& lanes, std::size_t lane) {
  PlantState s;
  for (std::size_t i = 0; i < kStateSize; ++i) s[i] = lanes.state[i][lane];
  return s;
}

// One body per instruction set (the shipped build assumes nothing beyond x86-64); the caller
// chooses (core/lane_body.hpp).
namespace {
void rk4_sse2(const Sprite200Constants& constants, PlantLanes& lanes, double h_s) {
  rk4_lanes(constants, lanes, h_s);
}
AUVSIM_LANE_TARGET("avx2")
void rk4_avx2(const Sprite200Constants& constants, PlantLanes& lanes, double h_s) {
  rk4_lanes(constants, lanes, h_s);
}
AUVSIM_LANE_TARGET("avx512f")
void rk4_avx512(const Sprite200Constants& constants, PlantLanes& lanes, double h_s) {
  rk4_lanes(constants, lanes, h_s);
}
}  // namespace

void rk4_step_lanes(const Sprite200Constants& constants, PlantLanes& lanes, double h_s,
                    LaneBody body) {
  run_lane_body(
      body, "rk4_step_lanes", [&] { rk4_sse2(constants, lanes, h_s); },
      [&] { rk4_avx2(constants, lanes, h_s); }, [&] { rk4_avx512(constants, lanes, h_s); });
}

}  // namespace auvsim

// Compiled, as the whole library, with -ffp-contract=off (no fused multiply-add), so that the
// lanes give CurrentField::velocity_I's bits; see CMakeLists.txt.
#include "auvsim/environment/current_lanes.hpp"

#include <cstring>

namespace auvsim {

namespace {
using Lanes = trig::f64x8;
static_assert(lane_count<Lanes> == kCurrentLanes);

inline __attribute__((always_inline)) Lanes load(const double* values) {
  Lanes v;
  std::memcpy(&v, values, sizeof v);
  return v;
}
inline __attribute__((always_inline)) void store(const Lanes& v, double* values) {
  std::memcpy(values, &v, sizeof v);
}
}  // namespace

void set_current_lane(CurrentLanes& lanes, std::size_t lane, const CurrentPartsOf<double>& parts) {
  lanes.t_s[lane] = parts.t_s;
  lanes.speed_mps[lane] = parts.speed_mps;
  lanes.heading_rad[lane] = parts.heading_rad;
  lanes.elevation_rad[lane] = parts.elevation_rad;
  lanes.heading_amplitude_rad[lane] = parts.heading_amplitude_rad;
  lanes.elevation_amplitude_rad[lane] = parts.elevation_amplitude_rad;
  lanes.angular_frequency_radps[lane] = parts.angular_frequency_radps;
  lanes.varying[lane] = parts.varying ? ~std::uint64_t{0} : 0;
}

void clear_current_lane(CurrentLanes& lanes, std::size_t lane) {
  set_current_lane(lanes, lane, CurrentPartsOf<double>{});
}

namespace {
inline __attribute__((always_inline)) void evaluate(CurrentLanes& lanes) {
  CurrentPartsOf<Lanes> p;
  p.t_s = load(lanes.t_s);
  p.speed_mps = load(lanes.speed_mps);
  p.heading_rad = load(lanes.heading_rad);
  p.elevation_rad = load(lanes.elevation_rad);
  p.heading_amplitude_rad = load(lanes.heading_amplitude_rad);
  p.elevation_amplitude_rad = load(lanes.elevation_amplitude_rad);
  p.angular_frequency_radps = load(lanes.angular_frequency_radps);
  std::memcpy(&p.varying, lanes.varying, sizeof p.varying);
  const VelocityOf<Lanes> v = current_velocity(p);
  store(v.x, lanes.x_mps);
  store(v.y, lanes.y_mps);
  store(v.z, lanes.z_mps);
}

// One body per instruction set (the shipped build assumes nothing beyond x86-64).
void evaluate_sse2(CurrentLanes& lanes) { evaluate(lanes); }
AUVSIM_LANE_TARGET("avx2") void evaluate_avx2(CurrentLanes& lanes) { evaluate(lanes); }
AUVSIM_LANE_TARGET("avx512f") void evaluate_avx512(CurrentLanes& lanes) { evaluate(lanes); }
}  // namespace

void evaluate_current_lanes(CurrentLanes& lanes, LaneBody body) {
  run_lane_body(
      body, "evaluate_current_lanes", [&] { evaluate_sse2(lanes); }, [&] { evaluate_avx2(lanes); },
      [&] { evaluate_avx512(lanes); });
}

}  // namespace auvsim

#include "auvsim/guidance/los_guidance.hpp"

#include <array>
#include <cmath>

#include "auvsim/guidance/path_following.hpp"

namespace auvsim {

namespace {

constexpr std::array kLos{
    lookahead_parameter<LosParameters>(),
};

/// No state: ψ_d from the geometry alone.
struct LosLaw {
  using Parameters = LosParameters;
  double steer(const LosParameters& p, const LegGeometry& g, const Measurement&, double,
               std::span<double>) const {
    return los_heading_rad(g, p.lookahead_m);
  }
};

}  // namespace

std::span<const Parameter<LosParameters>> LosParameters::parameters() { return kLos; }

GuidanceLaw los_guidance_law() {
  return path_following_law<LosLaw>("los",
                                    "line of sight, constant lookahead: ψ_d = π_k − atan(y_e/Δ)");
}

}  // namespace auvsim

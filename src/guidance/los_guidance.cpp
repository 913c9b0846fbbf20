#include "auvsim/guidance/los_guidance.hpp"

#include <array>
#include <cmath>

#include "auvsim/guidance/path_following.hpp"

namespace auvsim {

namespace {

constexpr std::array kLos{
    lookahead_parameter<LosParameters>(),
};

struct LosLaw {
  static constexpr bool kGivesPitch = false;
  using Parameters = LosParameters;
  explicit LosLaw(const LosParameters& p) : lookahead_m(p.lookahead_m) {}
  double steer(const LegGeometry& g, const Measurement&, double, std::span<double>) const {
    return los_heading_rad(g, lookahead_m);
  }
  void reset() {}

  double lookahead_m;
};

}  // namespace

std::span<const Parameter<LosParameters>> LosParameters::parameters() { return kLos; }

GuidanceLaw los_guidance_law() {
  return path_following_law<LosLaw>("los",
                                    "line of sight, constant lookahead: ψ_d = π_k − atan(y_e/Δ)");
}

}  // namespace auvsim

// Portable, seeded random numbers. std::normal_distribution differs between standard
// libraries, so the normal variates are made here (Box–Muller on std::mt19937_64, whose output
// sequence the standard fixes), and the same seed gives the same numbers everywhere.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "auvsim/core/sincos.hpp"

namespace auvsim {

class NormalGenerator {
 public:
  explicit NormalGenerator(std::uint64_t seed) : engine_(seed) {}

  /// A standard normal variate.
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // Uniforms in (0, 1]: 53 random bits, never 0 so the log is finite.
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    const SinCos a = trig::sincos_of(angle);
    spare_ = radius * a.sin;
    has_spare_ = true;
    return radius * a.cos;
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace auvsim

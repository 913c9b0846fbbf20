// Counter-based random numbers (campaign draws, sensor noise): the k-th number of a stream is a
// pure function of (seed, index, stream, k), so a campaign sample's draw does not depend on how
// many threads or processes run the campaign, in which order runs finish, or on resuming it,
// and a tick's sensor noise does not depend on what was drawn before it.
//
// Construction: SplitMix64's output function (Steele, Lea & Flood 2014, "Fast splittable
// pseudorandom number generators"; the mixer passes TestU01's BigCrush) used as a hash. The key
// is folded in by hashing, hash(seed ⊕ hash(sample ⊕ hash(stream))), and number k is
// hash(key + (k + 1)·γ) with SplitMix64's increment γ = 0x9e3779b97f4a7c15: the SplitMix64
// sequence started at the hashed key.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "auvsim/core/sincos.hpp"

namespace auvsim {

/// SplitMix64's output function (a bijection of 64-bit words).
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class CounterRandom {
 public:
  static constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ULL;

  CounterRandom(std::uint64_t seed, std::uint64_t sample, std::uint64_t stream)
      : key_(splitmix64_mix(seed ^ splitmix64_mix(sample ^ splitmix64_mix(stream + kGamma)))) {}

  /// The k-th 64-bit word of this stream.
  std::uint64_t word(std::uint64_t k) const { return splitmix64_mix(key_ + (k + 1) * kGamma); }
  /// The next word.
  std::uint64_t next() { return word(counter_++); }
  /// A uniform variate in [0, 1): 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// A uniform variate in (0, 1].
  double uniform_open_below() { return (static_cast<double>(next() >> 11) + 1.0) * 0x1.0p-53; }
  /// A standard normal variate (Box–Muller; the library's sin, cos, log and sqrt).
  double normal() {
    const double radius = std::sqrt(-2.0 * std::log(uniform_open_below()));
    return radius * trig::cos(2.0 * std::numbers::pi * uniform());
  }
  std::uint64_t counter() const { return counter_; }

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

}  // namespace auvsim

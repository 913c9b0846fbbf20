// Line-of-sight guidance with a constant lookahead distance Δ (Fossen, Handbook of Marine Craft
// Hydrodynamics and Motion Control, 2nd ed., 2021, ch. 12.4; MSS GNC/LOSchi.m), steering the
// heading toward a point Δ ahead on the active leg:
//
//   ψ_d = π_k − atan(y_e / Δ)
//
// It does not know the current. Under a constant current with the component c⊥ across the leg
// (positive to starboard) and the speed U through the water, the steady state (y_e constant,
// ψ = ψ_d, no sideslip through the water) has U sin(ψ − π_k) + c⊥ = 0, so
//
//   y_e* = Δ c⊥ / √(U² − c⊥²)        (docs/guidance.md; LosGuidanceTest checks it)
//
// registered as "los" with the parameter lookahead_m.
#pragma once

#include <optional>
#include <span>

#include "auvsim/core/parameters.hpp"
#include "auvsim/guidance/guidance_registry.hpp"

namespace auvsim {

struct LosParameters {
  double lookahead_m = 20;  ///< Δ [m]

  static std::span<const Parameter<LosParameters>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

/// The law's registration (guidance/guidance_registry.cpp registers it).
GuidanceLaw los_guidance_law();

}  // namespace auvsim

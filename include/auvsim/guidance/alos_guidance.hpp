// Adaptive line-of-sight guidance (Fossen, "An adaptive line-of-sight (ALOS) guidance law for
// path following of aircraft and marine craft", IEEE Trans. Control Systems Technology 31(6),
// 2023; MSS GNC/ALOSpsi.m): LOS plus an estimate β̂ of the crab angle the current forces,
//
//   ψ_d  = π_k − β̂ − atan(y_e / Δ)
//   β̂̇    = γ Δ y_e / √(Δ² + y_e²)                      (forward Euler over the control period)
//
// In a constant current the steady state has y_e* = 0 and β̂* = asin(c⊥ / U), which is the
// crab angle χ − ψ the vehicle then flies with (docs/guidance.md; AlosGuidanceTest checks the
// estimate against the crab angle the simulator measures). Near the line the loop is
// ÿ_e + (U/Δ) ẏ_e + U γ y_e = 0. The estimate is kept across switches, as in MSS. Registered
// as "alos" (lookahead_m, adaptation_gain).
#pragma once

#include <optional>
#include <span>

#include "auvsim/core/parameters.hpp"
#include "auvsim/guidance/guidance_registry.hpp"

namespace auvsim {

struct AlosParameters {
  double lookahead_m = 20;         ///< Δ [m]
  double adaptation_gain = 0.001;  ///< γ [rad/(m·s)], MSS's value for REMUS-100

  static std::span<const Parameter<AlosParameters>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

/// The law's registration (guidance/guidance_registry.cpp registers it).
GuidanceLaw alos_guidance_law();

}  // namespace auvsim

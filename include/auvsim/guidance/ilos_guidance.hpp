// Integral line-of-sight guidance (Børhaug, Pavlov & Pettersen, "Integral LOS control for path
// following of underactuated marine surface vessels in the presence of constant ocean
// currents", IEEE CDC 2008; MSS GNC/ILOSpsi.m): LOS on the cross-track error plus κ times its
// integral, the integral's rate bounded by the anti-windup denominator
//
//   ψ_d    = π_k − atan((y_e + κ y_int) / Δ)
//   ẏ_int  = Δ y_e / (Δ² + (y_e + κ y_int)²)          (forward Euler over the control period)
//
// In a constant current the steady state has y_e* = 0 and κ y_int* = Δ c⊥ / √(U² − c⊥²)
// (docs/guidance.md). Near the line the loop is ÿ_e + (U/Δ) ẏ_e + (U κ/Δ²) y_e = 0: damping
// ratio √U / (2√κ), critical at U = 1 m/s for the default κ = 0.25. The integral is kept
// across waypoint switches, as in MSS. Registered as "ilos" (lookahead_m, kappa).
#pragma once

#include <optional>
#include <span>

#include "auvsim/core/parameters.hpp"
#include "auvsim/guidance/guidance_registry.hpp"

namespace auvsim {

struct IlosParameters {
  double lookahead_m = 20;  ///< Δ [m]
  double kappa = 0.25;      ///< κ > 0, the integral's weight (dimensionless)

  static std::span<const Parameter<IlosParameters>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

/// The law's registration (guidance/guidance_registry.cpp registers it).
GuidanceLaw ilos_guidance_law();

}  // namespace auvsim

// 3-D adaptive line-of-sight guidance (Fossen & Aguiar, "A uniform semiglobal exponential stable
// adaptive line-of-sight (ALOS) guidance law for 3-D path following", Automatica 163, 2024; MSS
// GNC/ALOS3D.m): ALOS in the horizontal plane and in the vertical plane of the leg, each with
// an estimate of its crab angle, giving a heading and a pitch reference. In the frame of leg k
// (Rz(π_h) then Ry(π_v), π_v = atan2(−(z_{k+1} − z_k), L_k) positive climbing):
//
//   y_e = −(x − x_k) sin π_h + (y − y_k) cos π_h        (horizontal cross-track, + starboard)
//   z_e = s sin π_v + (z − z_k) cos π_v                  (vertical cross-track, + below the leg)
//   ψ_d = π_h − β̂ − atan(y_e / Δ_h)        β̂̇ = γ_h Δ_h y_e / √(Δ_h² + y_e²) · proj
//   θ_d = π_v + α̂ + atan(z_e / Δ_v)        α̂̇ = γ_v Δ_v z_e / √(Δ_v² + z_e²) · proj
//
// proj stops an estimate from growing beyond ±M_θ (it may still shrink), as MSS's projection.
// θ_d goes to the depth controller's pitch loop (DepthController::update_pitch: BC's steps 2–3,
// BISMC's inner loop); a depth law without one (SMC) is refused. In steady flight along a leg
// the estimates settle at the crab angles the current and the angle of attack force (docs/
// guidance.md). Registered as "alos3d" (lookahead_m, vertical_lookahead_m, adaptation_gain,
// vertical_adaptation_gain, estimate_limit_deg).
#pragma once

#include <optional>
#include <span>

#include "auvsim/core/parameters.hpp"
#include "auvsim/guidance/guidance_registry.hpp"

namespace auvsim {

struct Alos3dParameters {
  double lookahead_m = 20;                  ///< Δ_h [m]
  double vertical_lookahead_m = 20;         ///< Δ_v [m]
  double adaptation_gain = 0.001;           ///< γ_h [rad/(m·s)]
  double vertical_adaptation_gain = 0.001;  ///< γ_v [rad/(m·s)]
  double estimate_limit_rad = 0.349066;     ///< M_θ, 20° as MSS (written estimate_limit_deg)

  static std::span<const Parameter<Alos3dParameters>> parameters();
  std::optional<ParameterError> validate() const { return check_ranges(*this); }
};

/// The law's registration (guidance/guidance_registry.cpp registers it).
GuidanceLaw alos3d_guidance_law();

}  // namespace auvsim

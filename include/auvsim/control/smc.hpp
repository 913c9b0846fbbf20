// Sliding mode control (SMC), the paper's second baseline, with the true sign function in its
// reaching law (it is meant to chatter: Figs. 11, 12, 14, 15). The paper gives only the gains
// (Tables 2 and 3); the laws below are the project's definitions (docs/controllers.md,
// "Baselines").
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "auvsim/control/common.hpp"
#include "auvsim/control/controller.hpp"
#include "auvsim/model/vehicle.hpp"

namespace auvsim::control {

/// Gains of SmcHeadingController (Table 2, "SMC"). Keys: "c1", "E", "P", "heading_rate".
struct SmcHeadingGains {
  double c1 = 1;  ///< slope of the sliding surface
  double E = 6;   ///< switching gain of the reaching law
  double P = 2;   ///< proportional gain of the reaching law
  /// ψ̇ in the law: r as eqs. (8–9) (default) or the kinematic r / cos θ (key "heading_rate").
  HeadingRateRule heading_rate = HeadingRateRule::yaw_rate;
  static std::span<const Parameter<SmcHeadingGains>> parameters();
  std::optional<ParameterError> validate() const;
};

/// Heading SMC on the model (8), I_r ψ̈ ≈ I_r ṙ = f_N + τ_r:
///   ψ_e = wrap(ψ − ψ_d);  ψ̇_e = ψ̇ − ψ̇_d;  s = ψ̇_e + c1 ψ_e,  ψ̇ = r as (8) (or the
///   kinematic r / cos θ of (6) with heading_rate = "r_over_cos_theta")
///   τ_r = I_r (ψ̈_d − c1 ψ̇_e − E sign(s) − P s) − f_N(v, u, r)
/// so that ṡ = −E sign(s) − P s on the model (reaching law, true sign).
class SmcHeadingController final : public HeadingController, public WithGains<SmcHeadingGains> {
 public:
  SmcHeadingController(const Vehicle& vehicle, const SmcHeadingGains& gains = {});
  void reset() override { s_ = 0; }
  double update(const Measurement& m, const ReferenceSample& psi_ref, double dt_s) override;
  std::string_view name() const override { return "smc"; }
  double sliding_surface() const { return s_; }

 private:
  YawModel model_;
  double s_ = 0;
};

/// Gains of SmcDepthController (Table 3, "SMC"). Keys: "c1", "c2", "E", "P",
/// "theta_limit_deg".
struct SmcDepthGains {
  double c1 = 2;                ///< depth-error weight of the sliding surface
  double c2 = 4;                ///< depth-rate weight of the sliding surface
  double E = 10;                ///< switching gain of the reaching law
  double P = 3;                 ///< proportional gain of the reaching law
  double theta_limit_deg = 30;  ///< pitch limit shared by all depth controllers
  static std::span<const Parameter<SmcDepthGains>> parameters();
  std::optional<ParameterError> validate() const;
};

/// Depth SMC on the paper's depth model (21), ż ≈ −u θ, z̈ ≈ −u q, I_q q̇ = f_M + τ_q, with
/// u_f = max(u, 0.5 m/s):
///   z_e = z − z_d;  ẑ_e = clamp(z_e, ±z_lim),  z_lim = θ_lim c2 u_f / c1
///   ż_e = −u_f θ − ż_d;  z̈_e = −u_f q − z̈_d;  s = z̈_e + c2 ż_e + c1 ẑ_e
///   τ_q = (I_q / u_f) (c2 z̈_e + c1 ẑ̇_e + E sign(s) + P s) − f_M(u, w, q, θ)
/// (ẑ̇_e = ż_e inside the limit, 0 while limited), so that ṡ = −E sign(s) − P s on the model.
/// On s = 0 the pitch settles at θ = c1 ẑ_e / (c2 u_f): the bound z_lim makes that the pitch
/// limit θ_lim, the same one BISMC and BC respect.
class SmcDepthController final : public DepthController, public WithGains<SmcDepthGains> {
 public:
  SmcDepthController(const Vehicle& vehicle, const SmcDepthGains& gains = {});
  void reset() override { s_ = 0; }
  double update(const Measurement& m, const ReferenceSample& z_ref, double dt_s) override;
  std::string_view name() const override { return "smc"; }
  double sliding_surface() const { return s_; }

 private:
  PitchModel model_;
  double theta_limit_rad_;
  double s_ = 0;
};

}  // namespace auvsim::control

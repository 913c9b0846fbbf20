// Backstepping control (BC), the paper's first baseline. The paper gives only the gains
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

/// Gains of BcHeadingController (Table 2, "BC"). Keys: "k1", "k2", "heading_rate".
struct BcHeadingGains {
  double k1 = 2;   ///< heading-error gain of the virtual rate a1
  double k2 = 10;  ///< rate-error gain
  /// ψ̇ in the law: r as eqs. (8–9) (default) or the kinematic r / cos θ (key "heading_rate").
  HeadingRateRule heading_rate = HeadingRateRule::yaw_rate;
  static std::span<const Parameter<BcHeadingGains>> parameters();
  std::optional<ParameterError> validate() const;
};

/// Heading backstepping on the paper's model (8), ψ̇ = r, I_r ṙ = f_N + τ_r:
///   ψ_e = wrap(ψ − ψ_d);  a1 = −k1 ψ_e + ψ̇_d;  r_e = r − a1
///   ȧ1 = −k1 (ψ̇ − ψ̇_d) + ψ̈_d   with ψ̇ = r as (8) (analytic, no filter), or the kinematic
///   r / cos θ of (6) with heading_rate = "r_over_cos_theta"
///   τ_r = I_r (ȧ1 − ψ_e − k2 r_e) − f_N(v, u, r)
/// V = ½ψ_e² + ½r_e² gives V̇ = −k1 ψ_e² − k2 r_e² on the model. No integral: an unmodelled
/// constant moment d leaves ψ_e = d / (I_r (1 + k1 k2)).
class BcHeadingController final : public HeadingController, public WithGains<BcHeadingGains> {
 public:
  BcHeadingController(const Vehicle& vehicle, const BcHeadingGains& gains = {});
  void reset() override {}
  double update(const Measurement& m, const ReferenceSample& psi_ref, double dt_s) override;
  std::string_view name() const override { return "bc"; }

 private:
  YawModel model_;
};

/// Gains of BcDepthController (Table 3, "BC"). Keys: "k1", "k2", "k3", "theta_limit_deg".
struct BcDepthGains {
  double k1 = 1.5;              ///< depth-error gain (step 1, virtual pitch θ_d)
  double k2 = 6;                ///< pitch-error gain (step 2, virtual pitch rate q_d)
  double k3 = 2;                ///< pitch-rate-error gain (step 3, moment)
  double theta_limit_deg = 30;  ///< pitch limit shared by all depth controllers
  static std::span<const Parameter<BcDepthGains>> parameters();
  std::optional<ParameterError> validate() const;
};

/// Three-step depth backstepping z → θ → q on the paper's depth model (21), ż ≈ −u θ,
/// θ̇ = q, I_q q̇ = f_M + τ_q, with u_f = max(u, 0.5 m/s):
///   z_e = z − z_d;  ẑ_e = clamp(z_e, ±z_lim),  z_lim = θ_lim / (k1/u_f + k3 u_f/(1 + k2 k3))
///   step 1: θ_d = clamp((k1 ẑ_e − ż_d) / u_f, ±θ_lim)
///   step 2: θ_e = θ − θ_d;  q_d = θ̇_d − k2 θ_e + u_f ẑ_e
///   step 3: q_e = q − q_d;  τ_q = I_q (q̇_d − θ_e − k3 q_e) − f_M(u, w, q, θ)
/// with the derivatives of the virtual controls taken analytically:
///   θ̇_d = (k1 ẑ̇_e − z̈_d)/u_f,  θ̈_d = k1 ẑ̈_e / u_f,  q̇_d = θ̈_d − k2 (q − θ̇_d) + u_f ẑ̇_e
///   ẑ̇_e = ż_m − ż_d (ż_m = −u sin θ + w cos θ measured),  ẑ̈_e = −u_f q − z̈_d (model),
/// both zero while the depth error is limited, θ̇_d = θ̈_d = 0 while θ_d is clamped.
/// V = ½z_e² + ½θ_e² + ½q_e² gives V̇ = −k1 z_e² − k2 θ_e² − k3 q_e² on the model inside the
/// limits. The bound z_lim is chosen so that, while the error is limited, the pitch the law
/// settles at equals θ_lim: with ẑ_e constant the inner loops settle at q = 0, q̇_d = 0, so
/// step 3 gives q_e = −θ_e/k3, step 2 gives q_e = k2 θ_e − u_f ẑ_e, hence
/// θ_e = k3 u_f ẑ_e/(1 + k2 k3) and θ = θ_d + θ_e = ẑ_e (k1/u_f + k3 u_f/(1 + k2 k3)).
/// BC asks for no more pitch than BISMC.
/// Given θ_d from outside (update_pitch, 3-D guidance), steps 2 and 3 alone, the depth term
/// dropped: q_d = θ̇_d − k2 θ_e, q̇_d = θ̈_d − k2 (q − θ̇_d), τ_q as in step 3, so that
/// V = ½θ_e² + ½q_e² gives V̇ = −k2 θ_e² − k3 q_e²; θ_d clamped to ±θ_lim (rates 0 while clamped).
class BcDepthController final : public DepthController, public WithGains<BcDepthGains> {
 public:
  BcDepthController(const Vehicle& vehicle, const BcDepthGains& gains = {});
  void reset() override { theta_d_ = 0; }
  double update(const Measurement& m, const ReferenceSample& z_ref, double dt_s) override;
  double pitch_reference_rad() const override { return theta_d_; }
  bool takes_pitch_reference() const override { return true; }
  double update_pitch(const Measurement& m, const ReferenceSample& theta_ref, double dt_s) override;
  std::string_view name() const override { return "bc"; }

 private:
  PitchModel model_;
  double theta_limit_rad_;
  double theta_d_ = 0;
};

}  // namespace auvsim::control

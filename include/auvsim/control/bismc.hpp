// Backstepping integral sliding mode control (BISMC), the paper's proposal: heading (eqs 8–20)
// and the depth double loop (eqs 21–29): an integral sliding mode outer loop that turns the
// depth error into a pitch reference, and a BISMC inner loop on pitch.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <span>
#include <string_view>

#include "auvsim/actuators/fin_allocation.hpp"
#include "auvsim/control/common.hpp"
#include "auvsim/control/controller.hpp"
#include "auvsim/model/vehicle.hpp"

namespace auvsim::control {

/// Gains of BismcHeadingController (Table 2, "BISMC"). Keys: "k1", "tau", "c1", "E", "P",
/// "M", "form" ("paper" or "lyapunov"), "lambda".
struct BismcHeadingGains {
  double k1 = 2;       ///< heading-error gain of the virtual rate a1
  double tau = 0.025;  ///< dynamic-surface filter time constant τ [s]
  double c1 = 0.5;     ///< integral weight of the sliding surface
  double E = 6;        ///< switching gain (through sat(s/M))
  double P = 2;        ///< proportional gain of the reaching law
  double M = 5;        ///< boundary layer of sat(s/M)
  BismcForm form = BismcForm::paper;
  /// Gain of −λ∫r_e in the lyapunov form; must exceed c1/(4 k1). NaN (the default) means
  /// c1/(2 k1), twice the bound. Only meaningful with form = 1.
  double lambda = std::numeric_limits<double>::quiet_NaN();
  static std::span<const Parameter<BismcHeadingGains>> parameters();
  std::optional<ParameterError> validate() const;
};

/// Heading BISMC, eqs. (14)–(20) as reconstructed in docs/controllers.md:
///   ψ_e = wrap(ψ − ψ_d);  a1 = −k1 ψ_e + ψ̇_d                                  (14)
///   τ ṙ_d + r_d = a1,  r_d(0) = a1(0);  ṙ_d = (a1 − r_d)/τ                      (15)
///   r_e = r − r_d;  s_ψ = r_e + c1 ∫ r_e dt                                       (16)
///   T_ψ = sat(s_ψ / M)                                                            (20)
///   τ_r = I_r [−E T_ψ − P s_ψ − c1 r_e + ṙ_d − ψ_e (− λ ∫ r_e dt)] − f_N(v, u, r)   (19)
/// The bracketed −λ∫r_e term is present only in the lyapunov form (form = "lyapunov").
class BismcHeadingController final : public HeadingController, public WithGains<BismcHeadingGains> {
 public:
  BismcHeadingController(const Vehicle& vehicle, const BismcHeadingGains& gains = {});
  void reset() override { loop_.reset(); }
  double update(const Measurement& m, const ReferenceSample& psi_ref, double dt_s) override;
  std::string_view name() const override { return "bismc"; }
  // gains() gives the gains as used, lambda resolved.
  const BismcLoop& loop() const { return loop_; }

 private:
  YawModel model_;
  BismcLoop loop_;
};

/// How the double loop obtains θ̇_d for the inner loop's a2 = −k1 θ_e + θ̇_d (gain
/// "theta_d_rate"; the paper does not say).
enum class PitchRateMethod {
  zero = 0,      ///< θ̇_d = 0
  filtered = 1,  ///< derivative of θ_d passed through a first-order filter (theta_d_rate_tau)
  analytic = 2,  ///< eq. (25) differentiated with the measured vertical rate
};
/// The names of PitchRateMethod's values as files write them.
inline constexpr std::array<std::string_view, 3> kPitchRateMethodNames{"zero", "filtered",
                                                                       "analytic"};

/// Gains of BismcDepthController (Table 3, "ISMC" outer loop and "BISMC" inner loop).
struct BismcDepthGains {
  // Outer loop (ISMC on depth).
  double outer_c1 = 1;  ///< c1: integral weight of s_z = z_e + c1 ∫z_e
  double outer_E = 10;  ///< E1: switching gain (through sat(s_z/M1))
  double outer_P = 3;   ///< P1: proportional gain
  double outer_M = 5;   ///< M1: boundary layer [m]
  // Inner loop (BISMC on pitch).
  double inner_k1 = 1.5;     ///< k1 of a2 = −k1 θ_e + θ̇_d
  double inner_tau = 0.025;  ///< τ of the dynamic-surface filter [s]
  double inner_c2 = 0.5;     ///< c2: integral weight of s_θ = q_e + c2 ∫q_e
  double inner_E = 10;       ///< E2
  double inner_P = 3;        ///< P2
  double inner_M = 5;        ///< M2
  BismcForm inner_form = BismcForm::paper;
  double inner_lambda = std::numeric_limits<double>::quiet_NaN();  ///< > c2/(4 k1); NaN: c2/(2 k1)
  /// Anti-windup of the inner ∫q_e against elevator saturation ("none": the paper's law).
  AntiWindup inner_anti_windup = AntiWindup::none;
  // Coupling.
  double theta_limit_deg = 30;  ///< |θ_d| ≤ theta_limit (shared by all depth controllers)
  PitchRateMethod theta_d_rate = PitchRateMethod::analytic;
  double theta_d_rate_tau = 0.1;  ///< filter time constant of method 1 [s]
  static std::span<const Parameter<BismcDepthGains>> parameters();
  std::optional<ParameterError> validate() const;
};

/// Depth double loop, eqs. (21)–(29), with u_f = max(u, 0.5 m/s):
///   outer (ISMC):  z_e = z − z_d;  s_z = z_e + c1 ∫ z_e dt;  T1 = sat(s_z / M1)      (23, 26)
///                  θ_d = clamp((E1 T1 + P1 s_z + c1 z_e − ż_d) / u_f, ±θ_lim)         (25)
///                  (∫z_e frozen while θ_d is clamped and z_e pushes further: anti-windup)
///   inner (BISMC): θ_e = θ − θ_d;  a2 = −k1 θ_e + θ̇_d;  τ q̇_d + q_d = a2, q_d(0) = a2(0)
///                  q_e = q − q_d;  s_θ = q_e + c2 ∫ q_e dt;  T2 = sat(s_θ / M2)         (29)
///                  τ_q = I_q [−E2 T2 − P2 s_θ − c2 q_e + q̇_d − θ_e (− λ∫q_e)] − f_M     (28)
///                  (inner_anti_windup = "conditional": ∫q_e frozen while τ_q is beyond the
///                  moment ±τ_max = ½ρ A C_L x V_m² δ_max of the saturated elevator and q_e
///                  pushes it further out; BismcLoop)
/// Sign (NED, z down): ż ≈ −u θ, so a vehicle too deep (z_e > 0) needs nose-up θ_d > 0, which
/// the outer law gives: ṡ_z = ż_e + c1 z_e = −u θ − ż_d + c1 z_e = −E1 T1 − P1 s_z at θ = θ_d.
class BismcDepthController final : public DepthController, public WithGains<BismcDepthGains> {
 public:
  BismcDepthController(const Vehicle& vehicle, const BismcDepthGains& gains = {});
  void reset() override;
  double update(const Measurement& m, const ReferenceSample& z_ref, double dt_s) override;
  double pitch_reference_rad() const override { return theta_d_; }
  /// The inner loop alone on θ_d given from outside (3-D guidance), clamped to ±θ_lim, its rate
  /// θ̇_d the reference's (0 while clamped); the outer loop and its integral rest.
  bool takes_pitch_reference() const override { return true; }
  double update_pitch(const Measurement& m, const ReferenceSample& theta_ref, double dt_s) override;
  std::string_view name() const override { return "bismc"; }
  /// θ̇_d the last update fed to the inner loop [rad/s].
  double pitch_reference_rate() const { return theta_d_rate_; }
  double depth_integral() const { return depth_integral_.value(); }
  double outer_sliding_surface() const { return s_z_; }
  // gains() gives the gains as used, inner_lambda resolved.
  const BismcLoop& inner_loop() const { return inner_; }

 private:
  /// The inner loop's moment for theta_d_ and theta_d_rate_, eqs. (27)–(29).
  double inner_moment(const Measurement& m, double sin_theta, double dt_s);

  PitchModel model_;
  FinAllocation allocation_;  ///< for the elevator's achievable moment (anti-windup)
  BismcLoop inner_;
  double theta_limit_rad_;
  Integrator depth_integral_;
  FirstOrderFilter theta_d_filter_;
  double theta_d_ = 0;
  double theta_d_rate_ = 0;
  double s_z_ = 0;
};

}  // namespace auvsim::control

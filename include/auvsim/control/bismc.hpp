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

/// The heading law of BismcHeadingController over the value type (core/value_type.hpp): one
/// run's (BismcHeadingLaw) or a lane per run of a lockstep block, the same bits in each lane.
template <class V>
class alignas(sizeof(V)) BismcHeadingLawOf {
 public:
  /// Every lane zero, for set_lane (core/value_type.hpp) to fill.
  BismcHeadingLawOf() : loop_(BismcLoopGainsOf<V>{}) {}
  BismcHeadingLawOf(const YawModelOf<V>& model, const BismcLoopGainsOf<V>& gains)
      : model_(model), loop_(gains) {}
  void reset() { loop_.reset(); }
  /// τ_r [N·m] of eq. (19) for ψ_d = psi_ref_rad with rate psi_ref_rate_radps.
  AUVSIM_VALUE_INLINE V update(const MeasurementOf<V>& m, const V& psi_ref_rad,
                               const V& psi_ref_rate_radps, const V& dt_s) {
    const V psi_e = wrap_angle_value(m.psi_rad - psi_ref_rad);
    const V r_dot_cmd = loop_.update(psi_e, psi_ref_rate_radps, m.r_radps, dt_s);
    return model_.inertia * r_dot_cmd - model_.moment(m.u_mps, m.v_mps, m.r_radps);
  }
  const BismcLoopOf<V>& loop() const { return loop_; }
  /// Its fields, its state included, for set_lane (core/value_type.hpp).
  static auto lane_fields(auto& law) { return std::tie(law.model_, law.loop_); }

 private:
  YawModelOf<V> model_;
  BismcLoopOf<V> loop_;
};
using BismcHeadingLaw = BismcHeadingLawOf<double>;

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
  void reset() override { law_.reset(); }
  double update(const Measurement& m, const ReferenceSample& psi_ref, double dt_s) override {
    return law_.update(m, psi_ref.value, psi_ref.rate, dt_s);
  }
  std::string_view name() const override { return "bismc"; }
  // gains() gives the gains as used, lambda resolved.
  const BismcLoop& loop() const { return law_.loop(); }
  /// The law with its state, which a lockstep block's lanes take (control/autopilot_lanes.hpp).
  const BismcHeadingLaw& law() const { return law_; }

 private:
  BismcHeadingLaw law_;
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

/// The outer loop's gains of BismcDepthLawOf, each per lane.
template <class V>
struct alignas(sizeof(V)) BismcOuterGainsOf {
  V c1{}, E{}, P{}, M{};   ///< of BismcDepthGains (outer_c1, outer_E, outer_P, outer_M)
  V theta_limit_rad{};     ///< |θ_d| limit [rad]
  V theta_d_rate_tau_s{};  ///< filter time constant of PitchRateMethod::filtered [s]
  /// Its fields, for set_lane (core/value_type.hpp).
  static auto lane_fields(auto& g) {
    return std::tie(g.c1, g.E, g.P, g.M, g.theta_limit_rad, g.theta_d_rate_tau_s);
  }
};

/// The depth double loop of BismcDepthController over the value type (core/value_type.hpp):
/// one run's (BismcDepthLaw) or a lane per run of a lockstep block, the same bits in each lane
/// (the pitch-rate method and the inner loop's form and anti-windup shared by the block).
template <class V>
class alignas(sizeof(V)) BismcDepthLawOf {
 public:
  /// Every lane zero, for set_lane (core/value_type.hpp) to fill.
  BismcDepthLawOf() : inner_(BismcLoopGainsOf<V>{}) {}
  BismcDepthLawOf(const PitchModelOf<V>& model, const FinAllocationOf<V>& allocation,
                  const BismcLoopGainsOf<V>& inner, const BismcOuterGainsOf<V>& outer,
                  PitchRateMethod theta_d_rate)
      : model_(model),
        allocation_(allocation),
        inner_(inner),
        outer_(outer),
        theta_d_rate_method_(theta_d_rate),
        theta_d_filter_(outer.theta_d_rate_tau_s) {}

  void reset() {
    inner_.reset();
    depth_integral_.reset();
    theta_d_filter_.reset();
    theta_d_ = V{};
    theta_d_rate_ = V{};
    s_z_ = V{};
  }
  /// τ_q [N·m] of eqs. (23)–(29) for z_d = z_ref_m with its rate and acceleration.
  AUVSIM_VALUE_INLINE V update(const MeasurementOf<V>& m, const V& z_ref_m, const V& z_ref_rate_mps,
                               const V& z_ref_accel_mps2, const V& dt_s) {
    const V u = floored_speed(m.u_mps);
    const trig::SinCosOf<V> theta = trig::sincos_value(m.theta_rad);  // for ż and f_M

    // Outer loop: integral sliding mode on depth, eqs. (23)–(26).
    const V z_e = m.z_m - z_ref_m;
    s_z_ = z_e + outer_.c1 * depth_integral_.value();
    const V T1 = sat_value(s_z_ / outer_.M);
    const V theta_raw = (outer_.E * T1 + outer_.P * s_z_ + outer_.c1 * z_e - z_ref_rate_mps) / u;
    const Mask<V> at_upper = mask_of<V>(theta_raw > outer_.theta_limit_rad);
    const Mask<V> at_lower = mask_of<V>(theta_raw < -outer_.theta_limit_rad);
    theta_d_ = clamp_value(theta_raw, -outer_.theta_limit_rad, outer_.theta_limit_rad);

    // θ̇_d for the inner loop.
    switch (theta_d_rate_method_) {
      case PitchRateMethod::zero:
        theta_d_rate_ = V{};
        break;
      case PitchRateMethod::filtered:
        theta_d_filter_.sample(theta_d_);
        theta_d_rate_ = theta_d_filter_.rate();
        theta_d_filter_.advance(dt_s);
        break;
      case PitchRateMethod::analytic: {
        // d/dt of (25) with u̇ ≈ 0 and the reference jerk unknown (0); ż measured; 0 while
        // θ_d is clamped.
        const V z_e_dot = measured_depth_rate(m, theta) - z_ref_rate_mps;
        const V s_z_dot = z_e_dot + outer_.c1 * z_e;
        const V T1_dot = select(mask_of<V>(abs_value(s_z_) <= outer_.M), s_z_dot / outer_.M, V{});
        const V rate =
            (outer_.E * T1_dot + outer_.P * s_z_dot + outer_.c1 * z_e_dot - z_ref_accel_mps2) / u;
        theta_d_rate_ = select(mask_or(at_upper, at_lower), V{}, rate);
        break;
      }
    }

    // Anti-windup: ∫z_e enters θ_d with a positive sign; freeze it while θ_d is clamped and
    // z_e would push it further into the limit.
    depth_integral_.advance(z_e, dt_s, at_upper, at_lower);

    return inner_moment(m, theta.sin, dt_s);
  }
  /// The inner loop alone on θ_d = theta_ref_rad clamped to ±θ_lim, its rate θ̇_d the
  /// reference's (0 while clamped).
  AUVSIM_VALUE_INLINE V update_pitch(const MeasurementOf<V>& m, const V& theta_ref_rad,
                                     const V& theta_ref_rate_radps, const V& dt_s) {
    const Mask<V> limited = mask_of<V>(abs_value(theta_ref_rad) > outer_.theta_limit_rad);
    theta_d_ = clamp_value(theta_ref_rad, -outer_.theta_limit_rad, outer_.theta_limit_rad);
    theta_d_rate_ = select(limited, V{}, theta_ref_rate_radps);
    return inner_moment(m, sin_value(m.theta_rad), dt_s);
  }

  V pitch_reference_rad() const { return theta_d_; }
  V pitch_reference_rate() const { return theta_d_rate_; }
  V depth_integral() const { return depth_integral_.value(); }
  V outer_sliding_surface() const { return s_z_; }
  const BismcLoopOf<V>& inner_loop() const { return inner_; }
  PitchRateMethod pitch_rate_method() const { return theta_d_rate_method_; }
  /// Its fields, its state included, for set_lane (core/value_type.hpp; the pitch-rate method
  /// is the block's).
  static auto lane_fields(auto& law) {
    return std::tie(law.model_, law.allocation_, law.inner_, law.outer_, law.theta_d_rate_method_,
                    law.depth_integral_, law.theta_d_filter_, law.theta_d_, law.theta_d_rate_,
                    law.s_z_);
  }

 private:
  /// The inner loop's moment for theta_d_ and theta_d_rate_, eqs. (27)–(29).
  AUVSIM_VALUE_INLINE V inner_moment(const MeasurementOf<V>& m, const V& sin_theta, const V& dt_s) {
    const V theta_e = m.theta_rad - theta_d_;
    const V f_M = model_.moment_given_sin(m.u_mps, m.w_mps, m.q_radps, sin_theta);
    AchievableAccelerationOf<V> achievable;
    if (inner_.gains().anti_windup != AntiWindup::none) {
      const V max_moment = allocation_.max_elevator_moment(measured_speed_mps(m));
      achievable = {(-max_moment + f_M) / model_.inertia, (max_moment + f_M) / model_.inertia};
    }
    const V q_dot_cmd = inner_.update(theta_e, theta_d_rate_, m.q_radps, dt_s, achievable);
    return model_.inertia * q_dot_cmd - f_M;
  }

  PitchModelOf<V> model_;
  FinAllocationOf<V> allocation_;  ///< for the elevator's achievable moment (anti-windup)
  BismcLoopOf<V> inner_;
  BismcOuterGainsOf<V> outer_;
  PitchRateMethod theta_d_rate_method_ = PitchRateMethod::analytic;
  IntegratorOf<V> depth_integral_;
  FirstOrderFilterOf<V> theta_d_filter_;
  V theta_d_{};
  V theta_d_rate_{};
  V s_z_{};
};
using BismcDepthLaw = BismcDepthLawOf<double>;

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
  void reset() override { law_.reset(); }
  double update(const Measurement& m, const ReferenceSample& z_ref, double dt_s) override {
    return law_.update(m, z_ref.value, z_ref.rate, z_ref.accel, dt_s);
  }
  double pitch_reference_rad() const override { return law_.pitch_reference_rad(); }
  /// The inner loop alone on θ_d given from outside (3-D guidance), clamped to ±θ_lim, its rate
  /// θ̇_d the reference's (0 while clamped); the outer loop and its integral rest.
  bool takes_pitch_reference() const override { return true; }
  double update_pitch(const Measurement& m, const ReferenceSample& theta_ref,
                      double dt_s) override {
    return law_.update_pitch(m, theta_ref.value, theta_ref.rate, dt_s);
  }
  std::string_view name() const override { return "bismc"; }
  /// θ̇_d the last update fed to the inner loop [rad/s].
  double pitch_reference_rate() const { return law_.pitch_reference_rate(); }
  double depth_integral() const { return law_.depth_integral(); }
  double outer_sliding_surface() const { return law_.outer_sliding_surface(); }
  // gains() gives the gains as used, inner_lambda resolved.
  const BismcLoop& inner_loop() const { return law_.inner_loop(); }
  /// The law with its state, which a lockstep block's lanes take (control/autopilot_lanes.hpp).
  const BismcDepthLaw& law() const { return law_; }

 private:
  BismcDepthLaw law_;
};

}  // namespace auvsim::control

// Pieces shared by the heading and depth controllers: the model terms f_N and f_M of the
// paper's eqs. (8) and (21) read from the vehicle, the speed floor, ψ̇ and ż from a
// measurement, and the BISMC construction used by both the heading loop and the inner pitch
// loop. Filters and integrators are in core/filters.hpp.
//
// Sampling convention (all controllers): update(m, ref, dt) is called at time t_k and its output
// is held over [t_k, t_k + dt]. Every internal state (filters, integrals) is read at t_k and then
// advanced over that interval with the input sampled at t_k held constant (zero-order hold), so
// the discretisation is exact for piecewise-constant inputs.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "auvsim/control/controller.hpp"
#include "auvsim/core/filters.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/parameters.hpp"
#include "auvsim/core/sincos.hpp"
#include "auvsim/core/value_type.hpp"
#include "auvsim/model/vehicle.hpp"

namespace auvsim::control {

/// A controller's gains, checked once on construction (Gains::validate(), InvalidParameterError
/// when refused) and read back through gains(); the controller's law reads them as g_.
template <class Gains>
class WithGains {
 public:
  const Gains& gains() const { return g_; }

 protected:
  explicit WithGains(const Gains& gains) : g_(gains) { throw_if_invalid(g_.validate()); }
  Gains g_;
};

/// |cos θ| is floored at this value where ψ̇ = r / cos θ is formed, so the heading laws stay
/// finite if a run approaches the kinematic singularity at θ = ±90°.
inline constexpr double kMinCosPitch = 1e-3;

/// The forward speed the depth laws divide by: max(u, kSpeedFloor_mps).
template <class V>
inline AUVSIM_VALUE_INLINE V floored_speed(const V& u_mps) {
  return select(mask_of<V>(u_mps > kSpeedFloor_mps), u_mps, V{} + kSpeedFloor_mps);
}

/// sin x over the value type: trig::sin for a double, the sine of trig::sincos_value for lanes
/// (the same bits).
template <class V>
inline AUVSIM_VALUE_INLINE V sin_value(const V& x) {
  if constexpr (std::is_same_v<V, double>) {
    return trig::sin(x);
  } else {
    return trig::sincos_value(x).sin;
  }
}

/// ψ̇ = r / cos θ (paper eq. 6), with |cos θ| floored at kMinCosPitch.
inline double yaw_angle_rate(double r_radps, double theta_rad) {
  double c = trig::cos(theta_rad);
  if (std::abs(c) < kMinCosPitch) c = c < 0 ? -kMinCosPitch : kMinCosPitch;
  return r_radps / c;
}

/// Which yaw-angle rate ψ̇ the BC and SMC heading laws use (gain "heading_rate";
/// docs/controllers.md, C9). The paper's design model (8–9), like BISMC, takes ψ̇ = r; the
/// kinematics (6) give ψ̇ = r / cos θ, which differs by 1 − cos θ (13 % at 30° of pitch).
enum class HeadingRateRule {
  yaw_rate = 0,          ///< ψ̇ = r, as eqs. (8–9) (the default)
  r_over_cos_theta = 1,  ///< ψ̇ = r / cos θ, the kinematic rate of eq. (6)
};
/// The names of HeadingRateRule's values as files write them.
inline constexpr std::array<std::string_view, 2> kHeadingRateRuleNames{"r", "r_over_cos_theta"};

/// The gain-table rows several families share, each described once.
template <auto Member>
constexpr auto heading_rate_parameter() {
  return choice_parameter<Member>("heading_rate", kHeadingRateRuleNames,
                                  "yaw-angle rate: r (eqs. 8-9) or r / cos(theta)");
}
/// "theta_limit_deg": the |θ_d| limit every depth family takes, (0, 90) degrees.
template <auto Member>
constexpr auto theta_limit_parameter() {
  return real_parameter<Member>("theta_limit_deg", "deg", Range::open(0, 90),
                                "|θ_d| limit shared by all depth controllers");
}
/// Descriptions of the gains that recur across families and axes.
namespace gain_meaning {
inline constexpr std::string_view switching = "switching gain of the reaching law";
inline constexpr std::string_view proportional = "proportional gain of the reaching law";
inline constexpr std::string_view virtual_rate = "heading-error gain of the virtual rate a1";
inline constexpr std::string_view filter_tau = "dynamic-surface filter time constant";
}  // namespace gain_meaning

/// ψ̇ by the rule: r, or r / cos θ (yaw_angle_rate).
inline double heading_rate(HeadingRateRule rule, double r_radps, double theta_rad) {
  return rule == HeadingRateRule::yaw_rate ? r_radps : yaw_angle_rate(r_radps, theta_rad);
}

/// Measured over-ground speed |ν_m| [m/s], the speed the fin allocation divides by.
template <class V>
inline AUVSIM_VALUE_INLINE V measured_speed_mps(const MeasurementOf<V>& m) {
  return sqrt_value(m.u_mps * m.u_mps + m.v_mps * m.v_mps + m.w_mps * m.w_mps);
}

/// Measured over-ground vertical rate ż = −u sin θ + w cos θ (eq. 6 with the absolute body
/// velocity a DVL measures; the current needs no separate term then), with sin θ and cos θ of
/// the measured pitch given (trig::sincos_of(m.theta_rad)).
template <class V>
inline AUVSIM_VALUE_INLINE V measured_depth_rate(const MeasurementOf<V>& m,
                                                 const trig::SinCosOf<V>& theta) {
  return -m.u_mps * theta.sin + m.w_mps * theta.cos;
}
inline double measured_depth_rate(const Measurement& m, const SinCos& theta) {
  return measured_depth_rate(m, trig::SinCosOf<double>{theta.sin, theta.cos});
}
/// measured_depth_rate computing θ's sine and cosine.
inline double measured_depth_rate(const Measurement& m) {
  return measured_depth_rate(m, trig::sincos_of(m.theta_rad));
}

/// Yaw model of eq. (8): I_r ṙ = f_N(v, u, r) + τ_r with I_r = I_zz − N_ṙ and
///   f_N = N_vv v|v| + N_uv u v + N_ur u r + N_rr r|r|.
/// Over the value type: YawModel for one run, YawModelOf<V> with a vehicle per lane.
template <class V>
struct alignas(sizeof(V)) YawModelOf {
  V inertia{};  ///< I_r [kg·m²]
  V N_vv{}, N_uv{}, N_ur{}, N_rr{};

  /// The model of a vehicle (one run's: YawModel::from).
  static YawModelOf from(const Vehicle& vehicle);
  /// f_N [N·m] evaluated with the measured (absolute) velocities.
  AUVSIM_VALUE_INLINE V moment(const V& u, const V& v, const V& r) const {
    return N_vv * v * abs_value(v) + N_uv * u * v + N_ur * u * r + N_rr * r * abs_value(r);
  }
  /// Its fields, for set_lane (core/value_type.hpp).
  static auto lane_fields(auto& m) { return std::tie(m.inertia, m.N_vv, m.N_uv, m.N_ur, m.N_rr); }
};
using YawModel = YawModelOf<double>;
template <>
YawModel YawModel::from(const Vehicle& vehicle);

/// Pitch model of eq. (21): I_q q̇ = f_M(u, w, q, θ) + τ_q with I_q = I_yy − M_q̇ and
///   f_M = M_uw u w + M_qq q|q| + M_ww w|w| + M_uq u q + g_θ,
///   g_θ = −z_B·B·sin θ (physical, default) or +z_B·B·sin θ (paper_literal).
/// Over the value type: PitchModel for one run, PitchModelOf<V> with a vehicle per lane.
template <class V>
struct alignas(sizeof(V)) PitchModelOf {
  V inertia{};  ///< I_q [kg·m²]
  V M_uw{}, M_qq{}, M_ww{}, M_uq{};
  V restoring_Nm{};  ///< g_θ = restoring_Nm · sin θ, i.e. ∓z_B·B

  /// The model of a vehicle (one run's: PitchModel::from).
  static PitchModelOf from(const Vehicle& vehicle);
  /// f_M [N·m] evaluated with the measured (absolute) velocities and sin θ given (a law that
  /// needs θ's sine for ż too takes it once).
  AUVSIM_VALUE_INLINE V moment_given_sin(const V& u, const V& w, const V& q,
                                         const V& sin_theta) const {
    return M_uw * u * w + M_qq * q * abs_value(q) + M_ww * w * abs_value(w) + M_uq * u * q +
           restoring_Nm * sin_theta;
  }
  /// f_M [N·m] evaluated with the measured (absolute) velocities.
  double moment(double u, double w, double q,
                double theta) const requires std::is_same_v<V, double> {
    return moment_given_sin(u, w, q, trig::sin(theta));
  }
  /// Its fields, for set_lane (core/value_type.hpp).
  static auto lane_fields(auto& m) {
    return std::tie(m.inertia, m.M_uw, m.M_qq, m.M_ww, m.M_uq, m.restoring_Nm);
  }
};
using PitchModel = PitchModelOf<double>;
template <>
PitchModel PitchModel::from(const Vehicle& vehicle);

/// Form of the BISMC law (gain "form" / "inner_form"), see docs/controllers.md.
enum class BismcForm {
  paper = 0,     ///< the law reconstructed from eq. (19)
  lyapunov = 1,  ///< adds −λ∫r_e so that V2 + ½λ(∫r_e)² is a Lyapunov function
};
/// The names of BismcForm's values as files write them.
inline constexpr std::array<std::string_view, 2> kBismcFormNames{"paper", "lyapunov"};

/// Anti-windup of a BISMC loop's integral ∫ε against fin saturation (gain "inner_anti_windup"
/// of the BISMC depth loop; docs/controllers.md, "Inner-loop anti-windup").
enum class AntiWindup {
  none = 0,         ///< the paper's law: ∫ε integrates whatever the fin does
  conditional = 1,  ///< ∫ε is frozen while the demand exceeds what the saturated fin delivers
                    ///< and ε would push it further out
};
/// The names of AntiWindup's values as files write them.
inline constexpr std::array<std::string_view, 2> kAntiWindupNames{"none", "conditional"};

/// The angular accelerations [rad/s²] a loop's actuator can deliver at this tick: the saturated
/// fin's moment range mapped through τ = I ω̇_cmd − f. Unbounded by default.
template <class V>
struct alignas(sizeof(V)) AchievableAccelerationOf {
  V min = V{} - std::numeric_limits<double>::infinity();
  V max = V{} + std::numeric_limits<double>::infinity();
};
using AchievableAcceleration = AchievableAccelerationOf<double>;

/// Gains of one BISMC loop (heading, or the inner pitch loop of the depth double loop); for
/// lanes, each number per lane and the form and anti-windup shared by the block.
template <class V>
struct alignas(sizeof(V)) BismcLoopGainsOf {
  V k1{};   ///< angle-error gain of the virtual rate a = −k1 e + ẏ_d
  V tau{};  ///< dynamic-surface filter time constant [s]
  V c{};    ///< integral weight of the sliding surface s = ε + c∫ε
  V E{};    ///< reaching-law switching gain
  V P{};    ///< reaching-law proportional gain
  V M{};    ///< boundary-layer width of sat(s/M)
  BismcForm form = BismcForm::paper;
  V lambda{};  ///< integral gain of the lyapunov form (> c/(4 k1))
  AntiWindup anti_windup = AntiWindup::none;
  /// Its fields, for set_lane (core/value_type.hpp; the form and anti-windup are the block's).
  static auto lane_fields(auto& g) {
    return std::tie(g.k1, g.tau, g.c, g.E, g.P, g.M, g.form, g.lambda, g.anti_windup);
  }
};
using BismcLoopGains = BismcLoopGainsOf<double>;

/// sat(x) over the value type: 1 above 1, −1 below −1, x between (core/numeric.hpp's sat).
template <class V>
inline AUVSIM_VALUE_INLINE V sat_value(const V& x) {
  return select(mask_of<V>(x > 1.0), V{} + 1.0, select(mask_of<V>(x < -1.0), V{} - 1.0, x));
}

/// The BISMC construction of eqs. (14)–(20), written for a generic angle y with rate ω:
///   e = y − y_d;  a = −k1 e + ẏ_d;  τ ω̇_d + ω_d = a, ω_d(0) = a(0);  ε = ω − ω_d
///   s = ε + c ∫ε dt;  T = sat(s/M)
///   ω̇_cmd = −E T − P s − c ε + ω̇_d − e  [− λ ∫ε dt in the lyapunov form]
/// The caller turns the commanded angular acceleration into a moment, τ = I ω̇_cmd − f.
/// ∫ε enters ω̇_cmd with a negative sign (through s, and −λ∫ε). With conditional anti-windup,
/// ∫ε is not advanced on a tick where ω̇_cmd lies above the achievable range and ε < 0 (which
/// would raise it further), or below it and ε > 0.
/// Written once over the value type: BismcLoop for one run, BismcLoopOf<V> for lanes.
template <class V>
class alignas(sizeof(V)) BismcLoopOf {
 public:
  explicit BismcLoopOf(const BismcLoopGainsOf<V>& gains) : g_(gains), filter_(gains.tau) {}

  void reset() {
    filter_.reset();
    integral_.reset();
    s_ = V{};
    rate_ref_ = V{};
  }
  /// One tick: `error` = y − y_d (already wrapped for heading), `ref_rate` = ẏ_d, `rate` = ω
  /// measured. Returns the commanded angular acceleration ω̇_cmd [rad/s²].
  AUVSIM_VALUE_INLINE V update(const V& error, const V& ref_rate, const V& rate, const V& dt_s,
                               const AchievableAccelerationOf<V>& achievable = {}) {
    const V a = -g_.k1 * error + ref_rate;
    rate_ref_ = filter_.sample(a);
    const V rate_ref_dot = filter_.rate();
    const V eps = rate - rate_ref_;
    const V integral = integral_.value();
    s_ = eps + g_.c * integral;
    V cmd = -g_.E * sat_value(s_ / g_.M) - g_.P * s_ - g_.c * eps + rate_ref_dot - error;
    if (g_.form == BismcForm::lyapunov) cmd -= g_.lambda * integral;
    filter_.advance(dt_s);
    // ∫ε enters ω̇_cmd negatively: a command below the range holds ε > 0 (the integral's
    // "upper" side), one above it holds ε < 0.
    Mask<V> below{}, above{};
    if (g_.anti_windup == AntiWindup::conditional) {
      below = mask_of<V>(cmd < achievable.min);
      above = mask_and(mask_of<V>(cmd > achievable.max), mask_not(below));
    }
    integral_.advance(eps, dt_s, below, above);
    return cmd;
  }
  V sliding_surface() const { return s_; }
  V rate_reference() const { return rate_ref_; }
  V integral() const { return integral_.value(); }
  const BismcLoopGainsOf<V>& gains() const { return g_; }
  /// Its fields, its state included, for set_lane (core/value_type.hpp).
  static auto lane_fields(auto& l) {
    return std::tie(l.g_, l.filter_, l.integral_, l.s_, l.rate_ref_);
  }

 private:
  BismcLoopGainsOf<V> g_;
  FirstOrderFilterOf<V> filter_;
  IntegratorOf<V> integral_;
  V s_{};
  V rate_ref_{};
};
using BismcLoop = BismcLoopOf<double>;

/// The lyapunov form's λ must exceed c/(4 k1); `prefix` ("" or "inner_") and `c_key` ("c1" or
/// "c2") name the keys as the gain table spells them. λ must not be given in the paper form.
std::optional<ParameterError> check_bismc_lambda(BismcForm form, double k1, double c, double lambda,
                                                 std::string_view prefix, std::string_view c_key);

/// λ as used: c/(2 k1) (twice the bound) where the gain table leaves it NaN, 0 in the paper form.
double resolved_lambda(BismcForm form, double k1, double c, double lambda);

}  // namespace auvsim::control

// Pieces shared by the heading and depth autopilots: the dynamic-surface filter, an integrator
// with anti-windup, the model terms f_N and f_M of the paper's eq. (7)/(8)/(21), the BISMC
// construction used by both the heading loop and the inner pitch loop, and the gain-table
// plumbing (overrides, validation, error messages).
//
// Sampling convention (all controllers): update(m, ref, dt) is called at time t_k and its output
// is held over [t_k, t_k + dt]. Every internal state (filters, integrals) is read at t_k and then
// advanced over that interval with the input sampled at t_k held constant (zero-order hold), so
// the discretisation is exact for piecewise-constant inputs.
#pragma once

#include <cmath>
#include <initializer_list>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/control/controller.hpp"
#include "auvsim/util.hpp"
#include "auvsim/vehicle.hpp"

namespace auvsim::control {

/// Below this forward speed the laws that divide by u (depth kinematics ż ≈ −u θ) use this
/// value instead [m/s], so a slow vehicle is never asked for an unbounded pitch.
inline constexpr double kMinControlSpeed_mps = 0.5;

/// |cos θ| is floored at this value where ψ̇ = r / cos θ is formed, so the heading laws stay
/// finite if a run approaches the kinematic singularity at θ = ±90°.
inline constexpr double kMinCosPitch = 1e-3;

/// The forward speed the depth laws divide by: max(u, kMinControlSpeed_mps).
inline double floored_speed(double u_mps) {
  return u_mps > kMinControlSpeed_mps ? u_mps : kMinControlSpeed_mps;
}

/// ψ̇ = r / cos θ (paper eq. 6), with |cos θ| floored at kMinCosPitch.
inline double yaw_angle_rate(double r_radps, double theta_rad) {
  double c = std::cos(theta_rad);
  if (std::abs(c) < kMinCosPitch) c = c < 0 ? -kMinCosPitch : kMinCosPitch;
  return r_radps / c;
}

/// Measured over-ground vertical rate ż = −u sin θ + w cos θ (eq. 6 with the absolute body
/// velocity a DVL measures; the current needs no separate term then).
inline double measured_depth_rate(const Measurement& m) {
  return -m.u_mps * std::sin(m.theta_rad) + m.w_mps * std::cos(m.theta_rad);
}

/// First-order dynamic-surface filter τ ẋ + x = input (paper eq. 15), discretised exactly:
///   x_{k+1} = x_k + (1 − e^{−dt/τ}) (input_k − x_k),
/// initialised to the first input after construction or reset (x(0) = a(0)), with the
/// derivative ẋ_k = (input_k − x_k)/τ available at every tick.
class FirstOrderFilter {
 public:
  explicit FirstOrderFilter(double tau_s = 1.0) : tau_(tau_s) {}

  void reset() {
    initialised_ = false;
    x_ = 0;
    in_ = 0;
  }
  /// Samples the input at this tick and returns the filter state x_k. The first sample after
  /// construction or reset initialises the state to the input.
  double sample(double input) {
    if (!initialised_) {
      x_ = input;
      initialised_ = true;
    }
    in_ = input;
    return x_;
  }
  double value() const { return x_; }
  /// ẋ = (input − x)/τ with the input last sampled.
  double rate() const { return (in_ - x_) / tau_; }
  /// Advances the state over dt with the last sampled input held.
  void advance(double dt_s) {
    if (!initialised_ || !(dt_s > 0)) return;
    if (dt_s != cached_dt_) {
      cached_dt_ = dt_s;
      cached_alpha_ = -std::expm1(-dt_s / tau_);  // 1 − e^{−dt/τ}, accurate for dt ≪ τ
    }
    x_ += cached_alpha_ * (in_ - x_);
  }
  double tau() const { return tau_; }
  bool initialised() const { return initialised_; }

 private:
  double tau_;
  double x_ = 0;
  double in_ = 0;
  bool initialised_ = false;
  double cached_dt_ = -1;
  double cached_alpha_ = 0;
};

/// Rectangle-rule integrator ∫x dt with two anti-windup devices:
///  * conditional integration: advance() is told whether the output the integral feeds is
///    saturated (+1 at its upper, −1 at its lower limit, 0 free) and skips any increment that
///    would push the output further into that limit (the integral is assumed to enter the
///    output with a positive sign; pass the negated direction otherwise);
///  * clamping: the value is kept in ±limit (infinite by default).
class Integrator {
 public:
  explicit Integrator(double limit = std::numeric_limits<double>::infinity()) : limit_(limit) {}

  void reset() { value_ = 0; }
  double value() const { return value_; }
  /// Adds x·dt unless conditional integration forbids it, then clamps to ±limit.
  void advance(double x, double dt_s, int saturated_direction = 0) {
    if ((saturated_direction > 0 && x > 0) || (saturated_direction < 0 && x < 0)) return;
    value_ += x * dt_s;
    if (value_ > limit_) value_ = limit_;
    if (value_ < -limit_) value_ = -limit_;
  }
  double limit() const { return limit_; }

 private:
  double limit_;
  double value_ = 0;
};

/// Yaw model of eq. (8): I_r ṙ = f_N(v, u, r) + τ_r with I_r = I_zz − N_ṙ and
///   f_N = N_vv v|v| + N_uv u v + N_ur u r + N_rr r|r|.
struct YawModel {
  double inertia = 0;  ///< I_r [kg·m²]
  double N_vv = 0, N_uv = 0, N_ur = 0, N_rr = 0;

  static YawModel from(const Vehicle& vehicle);
  /// f_N [N·m] evaluated with the measured (absolute) velocities.
  double moment(double u, double v, double r) const {
    return N_vv * v * std::abs(v) + N_uv * u * v + N_ur * u * r + N_rr * r * std::abs(r);
  }
};

/// Pitch model of eq. (21): I_q q̇ = f_M(u, w, q, θ) + τ_q with I_q = I_yy − M_q̇ and
///   f_M = M_uw u w + M_qq q|q| + M_ww w|w| + M_uq u q + g_θ,
///   g_θ = −z_B·B·sin θ (physical, default) or +z_B·B·sin θ (paper_literal).
struct PitchModel {
  double inertia = 0;  ///< I_q [kg·m²]
  double M_uw = 0, M_qq = 0, M_ww = 0, M_uq = 0;
  double restoring_Nm = 0;  ///< g_θ = restoring_Nm · sin θ, i.e. ∓z_B·B

  static PitchModel from(const Vehicle& vehicle);
  /// f_M [N·m] evaluated with the measured (absolute) velocities.
  double moment(double u, double w, double q, double theta) const {
    return M_uw * u * w + M_qq * q * std::abs(q) + M_ww * w * std::abs(w) + M_uq * u * q +
           restoring_Nm * std::sin(theta);
  }
};

/// Where a controller's gains came from, so that a constructor can name the offending key:
/// errors carry the file, the line of the gain (or of the table when the gain was defaulted)
/// and the key "<table>.<gain>".
struct GainOrigin {
  std::string file;
  std::string table;
  int table_line = 0;
  std::vector<GainEntry> entries;

  static GainOrigin from(const ControllerSpec& spec);
  int line_of(std::string_view key) const;
  std::string qualified(std::string_view key) const;
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

  /// Throws unless value > 0 (and finite).
  void require_positive(std::string_view key, double value) const;
  /// Throws unless lo < value < hi.
  void require_open_range(std::string_view key, double value, double lo, double hi) const;
  /// Throws unless value is exactly one of the listed options; `meaning` explains them.
  void require_choice(std::string_view key, double value, std::initializer_list<int> options,
                      std::string_view meaning) const;
};

/// One named gain a controller accepts, bound to the field that receives an override.
struct GainSlot {
  std::string_view key;
  double* value;
  bool* given = nullptr;  ///< set to true when the spec overrides it (optional)
};

/// Applies the spec's gain overrides to the slots. Throws InputError (file, the gain's line,
/// key "<table>.<gain>") for an unknown key (with a "did you mean" suggestion), a key given
/// twice, or a non-finite value.
void apply_gain_overrides(const ControllerSpec& spec, std::span<const GainSlot> slots);

/// Form of the BISMC law (gain "form" / "inner_form"), see docs/controllers.md.
enum class BismcForm {
  paper = 0,     ///< the law reconstructed from eq. (19)
  lyapunov = 1,  ///< adds −λ∫r_e so that V2 + ½λ(∫r_e)² is a Lyapunov function
};

/// Gains of one BISMC loop (heading, or the inner pitch loop of the depth double loop).
struct BismcLoopGains {
  double k1 = 0;   ///< angle-error gain of the virtual rate a = −k1 e + ẏ_d
  double tau = 0;  ///< dynamic-surface filter time constant [s]
  double c = 0;    ///< integral weight of the sliding surface s = ε + c∫ε
  double E = 0;    ///< reaching-law switching gain
  double P = 0;    ///< reaching-law proportional gain
  double M = 0;    ///< boundary-layer width of sat(s/M)
  BismcForm form = BismcForm::paper;
  double lambda = 0;  ///< integral gain of the lyapunov form (> c/(4 k1))
};

/// The BISMC construction of eqs. (14)–(20), written for a generic angle y with rate ω:
///   e = y − y_d;  a = −k1 e + ẏ_d;  τ ω̇_d + ω_d = a, ω_d(0) = a(0);  ε = ω − ω_d
///   s = ε + c ∫ε dt;  T = sat(s/M)
///   ω̇_cmd = −E T − P s − c ε + ω̇_d − e  [− λ ∫ε dt in the lyapunov form]
/// The caller turns the commanded angular acceleration into a moment, τ = I ω̇_cmd − f.
class BismcLoop {
 public:
  explicit BismcLoop(const BismcLoopGains& gains) : g_(gains), filter_(gains.tau) {}

  void reset() {
    filter_.reset();
    integral_.reset();
    s_ = 0;
    rate_ref_ = 0;
  }
  /// One tick: `error` = y − y_d (already wrapped for heading), `ref_rate` = ẏ_d, `rate` = ω
  /// measured. Returns the commanded angular acceleration ω̇_cmd [rad/s²].
  double update(double error, double ref_rate, double rate, double dt_s) {
    const double a = -g_.k1 * error + ref_rate;
    rate_ref_ = filter_.sample(a);
    const double rate_ref_dot = filter_.rate();
    const double eps = rate - rate_ref_;
    const double integral = integral_.value();
    s_ = eps + g_.c * integral;
    double cmd = -g_.E * sat(s_ / g_.M) - g_.P * s_ - g_.c * eps + rate_ref_dot - error;
    if (g_.form == BismcForm::lyapunov) cmd -= g_.lambda * integral;
    filter_.advance(dt_s);
    integral_.advance(eps, dt_s);
    return cmd;
  }
  double sliding_surface() const { return s_; }
  double rate_reference() const { return rate_ref_; }
  double integral() const { return integral_.value(); }
  const BismcLoopGains& gains() const { return g_; }

 private:
  BismcLoopGains g_;
  FirstOrderFilter filter_;
  Integrator integral_;
  double s_ = 0;
  double rate_ref_ = 0;
};

/// Validates a BISMC loop's gains; `prefix` is prepended to each key ("" or "inner_") and
/// `c_key` names the integral weight ("c1" for heading, "c2" for the inner pitch loop).
void validate_bismc_loop(const GainOrigin& origin, const BismcLoopGains& gains,
                         std::string_view prefix, std::string_view c_key);

}  // namespace auvsim::control

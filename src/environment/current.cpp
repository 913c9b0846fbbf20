#include "auvsim/environment/current.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "auvsim/core/numeric.hpp"
#include "auvsim/core/random.hpp"
#include "auvsim/core/sincos.hpp"

namespace auvsim {

const char* to_string(CurrentModel model) {
  const auto& names = current_model_names();
  const auto index = static_cast<std::size_t>(model);
  return index < names.size() ? names[index].c_str() : "unknown";
}

CurrentField::CurrentField(const CurrentConfig& config, std::uint64_t seed, double duration_s)
    : config_(config) {
  throw_if_invalid(config.validate());
  if (config.model != CurrentModel::random_speed) return;
  // Exact discretisation of the OU process: U_{k+1} = μ + φ (U_k − μ) + σ √(1 − φ²) ξ_k,
  // φ = exp(−Δ/T_c). Its statistics do not depend on Δ; the path starts in the stationary law.
  const double span = std::max(0.0, duration_s - config.start_s);
  const auto count = static_cast<std::size_t>(std::ceil(span / config.sample_period_s)) + 2;
  speed_samples_.resize(count);
  NormalGenerator normal(seed);
  const double phi = std::exp(-config.sample_period_s / config.correlation_time_s);
  const double innovation = config.speed_std_mps * std::sqrt(1.0 - phi * phi);
  double value = config.speed_mps + config.speed_std_mps * normal();
  for (std::size_t k = 0; k < count; ++k) {
    speed_samples_[k] = value;
    value = config.speed_mps + phi * (value - config.speed_mps) + innovation * normal();
  }
}

namespace {
/// From `initial` to `final` by a first-order approach from `change_s` with time constant
/// `tau_s` (a step for τ = 0).
double approach(double initial, double final, double change_s, double tau_s, double t_s) {
  if (t_s < change_s) return initial;
  if (tau_s <= 0) return final;
  return final + (initial - final) * std::exp(-(t_s - change_s) / tau_s);
}
}  // namespace

double CurrentField::speed_mps(double t_s) const {
  if (config_.model == CurrentModel::none || t_s < config_.start_s) return 0.0;
  if (config_.model == CurrentModel::changing) {
    return approach(config_.speed_mps, config_.final_speed_mps, config_.speed_change_s,
                    config_.speed_time_constant_s, t_s);
  }
  if (config_.model != CurrentModel::random_speed) return config_.speed_mps;
  const double position = (t_s - config_.start_s) / config_.sample_period_s;
  auto index = static_cast<std::size_t>(position);
  if (index + 1 >= speed_samples_.size()) index = speed_samples_.size() - 2;
  const double fraction = std::min(1.0, position - static_cast<double>(index));
  const double value =
      speed_samples_[index] + fraction * (speed_samples_[index + 1] - speed_samples_[index]);
  return std::max(0.0, value);
}

namespace {
/// A direction angle at t: its mean, plus amplitude·sin(ω t) in the models whose direction
/// varies (cases 3 and 4).
double direction_angle(const CurrentConfig& c, double mean_rad, double amplitude_rad, double t_s) {
  if (c.model == CurrentModel::varying_direction || c.model == CurrentModel::random_speed) {
    return mean_rad + amplitude_rad * trig::sin(c.angular_frequency_radps * t_s);
  }
  return mean_rad;
}
}  // namespace

double CurrentField::heading_rad(double t_s) const {
  if (config_.model == CurrentModel::changing) {
    return approach(config_.heading_rad, config_.final_heading_rad, config_.heading_change_s,
                    config_.heading_time_constant_s, t_s);
  }
  return direction_angle(config_, config_.heading_rad, config_.heading_amplitude_rad, t_s);
}

double CurrentField::elevation_rad(double t_s) const {
  return direction_angle(config_, config_.elevation_rad, config_.elevation_amplitude_rad, t_s);
}

double CurrentField::switch_on_s() const {
  return config_.model == CurrentModel::none ? std::numeric_limits<double>::infinity()
                                             : config_.start_s;
}

CurrentPartsOf<double> CurrentField::parts(double t_s) const {
  CurrentPartsOf<double> p;
  p.t_s = t_s;
  p.speed_mps = speed_mps(t_s);
  p.heading_rad = config_.heading_rad;
  p.elevation_rad = config_.elevation_rad;
  if (p.speed_mps == 0.0) return p;  // no velocity: the direction is not needed
  const CurrentPartsOf<double> steady = steady_parts();
  p.heading_rad = config_.model == CurrentModel::changing ? heading_rad(t_s) : steady.heading_rad;
  p.varying = steady.varying;
  p.heading_amplitude_rad = steady.heading_amplitude_rad;
  p.elevation_amplitude_rad = steady.elevation_amplitude_rad;
  p.angular_frequency_radps = steady.angular_frequency_radps;
  return p;
}

CurrentPartsOf<double> CurrentField::steady_parts() const {
  CurrentPartsOf<double> p;
  p.heading_rad = config_.heading_rad;
  p.elevation_rad = config_.elevation_rad;
  p.varying = config_.model == CurrentModel::varying_direction ||
              config_.model == CurrentModel::random_speed;
  p.heading_amplitude_rad = config_.heading_amplitude_rad;
  p.elevation_amplitude_rad = config_.elevation_amplitude_rad;
  p.angular_frequency_radps = config_.angular_frequency_radps;
  return p;
}

Vector3 CurrentField::velocity_I(double t_s) const {
  // heading_rad and elevation_rad with their common sin(ωt) taken once, and each angle's sine
  // and cosine once: the same values, a third of the trigonometry.
  const VelocityOf<double> v = current_velocity(parts(t_s));
  return {v.x, v.y, v.z};
}

const std::vector<std::string>& current_model_names() {
  // In the order of CurrentModel's values.
  static const std::vector<std::string> names{"none", "constant", "varying_direction",
                                              "random_speed", "changing"};
  return names;
}

std::vector<std::string> CurrentConfig::keys_of(CurrentModel model) {
  std::vector<std::string> keys{"model", "start_s"};
  if (model == CurrentModel::none) return keys;
  keys.insert(keys.end(), {"speed_mps", "heading_deg", "elevation_deg"});
  if (model == CurrentModel::constant) return keys;
  if (model == CurrentModel::changing) {
    keys.insert(keys.end(), {"final_speed_mps", "speed_change_s", "speed_time_constant_s",
                             "final_heading_deg", "heading_change_s", "heading_time_constant_s"});
    return keys;
  }
  keys.insert(keys.end(),
              {"heading_amplitude_deg", "elevation_amplitude_deg", "angular_frequency_radps"});
  if (model == CurrentModel::varying_direction) return keys;
  keys.insert(keys.end(), {"speed_std_mps", "correlation_time_s", "sample_period_s"});
  return keys;
}

std::vector<std::string> CurrentConfig::all_keys() {
  std::vector<std::string> keys = keys_of(CurrentModel::random_speed);
  for (const std::string& k : keys_of(CurrentModel::changing)) {
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  }
  return keys;
}

std::optional<ParameterError> CurrentConfig::validate() const {
  const auto finite = [](double x) { return std::isfinite(x); };
  if (!finite(start_s) || start_s < 0) {
    return ParameterError{"start_s", "must be ≥ 0 s, got " + number_text(start_s)};
  }
  if (model == CurrentModel::none) return std::nullopt;
  if (!finite(speed_mps) || speed_mps < 0 || speed_mps > kMaxSpeed_mps) {
    return ParameterError{"speed_mps", "must be in [0, 5] m/s, got " + number_text(speed_mps)};
  }
  if (!finite(heading_rad)) {
    return ParameterError{"heading_deg",
                          "must be a finite number, got " + number_text(rad_to_deg(heading_rad))};
  }
  if (!finite(elevation_rad) || std::abs(elevation_rad) > kPi / 2) {
    return ParameterError{"elevation_deg",
                          "must be in [−90, 90], got " + number_text(rad_to_deg(elevation_rad))};
  }
  if (model == CurrentModel::constant) return std::nullopt;
  if (model == CurrentModel::changing) {
    if (!finite(final_speed_mps) || final_speed_mps < 0 || final_speed_mps > kMaxSpeed_mps) {
      return ParameterError{"final_speed_mps",
                            "must be in [0, 5] m/s, got " + number_text(final_speed_mps)};
    }
    if (!finite(final_heading_rad)) {
      return ParameterError{"final_heading_deg", "must be a finite number, got " +
                                                     number_text(rad_to_deg(final_heading_rad))};
    }
    for (auto [value, key] : {std::pair{speed_change_s, "speed_change_s"},
                              {heading_change_s, "heading_change_s"},
                              {speed_time_constant_s, "speed_time_constant_s"},
                              {heading_time_constant_s, "heading_time_constant_s"}}) {
      if (!finite(value) || value < 0) {
        return ParameterError{key, "must be ≥ 0 s, got " + number_text(value)};
      }
    }
    return std::nullopt;
  }
  for (auto [value, key] : {std::pair{rad_to_deg(heading_amplitude_rad), "heading_amplitude_deg"},
                            {rad_to_deg(elevation_amplitude_rad), "elevation_amplitude_deg"},
                            {angular_frequency_radps, "angular_frequency_radps"}}) {
    if (!finite(value))
      return ParameterError{key, "must be a finite number, got " + number_text(value)};
  }
  if (model == CurrentModel::varying_direction) return std::nullopt;
  if (!finite(speed_std_mps) || speed_std_mps < 0) {
    return ParameterError{"speed_std_mps", "must be ≥ 0 m/s, got " + number_text(speed_std_mps)};
  }
  if (!finite(correlation_time_s) || !(correlation_time_s > 0)) {
    return ParameterError{"correlation_time_s",
                          "must be > 0, got " + number_text(correlation_time_s)};
  }
  if (!finite(sample_period_s) || !(sample_period_s > 0)) {
    return ParameterError{"sample_period_s", "must be > 0, got " + number_text(sample_period_s)};
  }
  if (sample_period_s > correlation_time_s) {
    return ParameterError{"sample_period_s", "must not exceed correlation_time_s (" +
                                                 number_text(correlation_time_s) + " s), got " +
                                                 number_text(sample_period_s) + " s"};
  }
  return std::nullopt;
}

}  // namespace auvsim

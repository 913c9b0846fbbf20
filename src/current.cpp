#include "auvsim/current.hpp"

#include <cmath>

#include "auvsim/error.hpp"
#include "auvsim/random.hpp"

namespace auvsim {

const char* to_string(CurrentModel model) {
  switch (model) {
    case CurrentModel::none:
      return "none";
    case CurrentModel::constant:
      return "constant";
    case CurrentModel::varying_direction:
      return "varying_direction";
    case CurrentModel::random_speed:
      return "random_speed";
  }
  return "unknown";
}

CurrentField::CurrentField(const CurrentConfig& config, std::uint64_t seed, double duration_s)
    : config_(config) {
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

double CurrentField::speed_mps(double t_s) const {
  if (config_.model == CurrentModel::none || t_s < config_.start_s) return 0.0;
  if (config_.model != CurrentModel::random_speed) return config_.speed_mps;
  const double position = (t_s - config_.start_s) / config_.sample_period_s;
  auto index = static_cast<std::size_t>(position);
  if (index + 1 >= speed_samples_.size()) index = speed_samples_.size() - 2;
  const double fraction = std::min(1.0, position - static_cast<double>(index));
  const double value =
      speed_samples_[index] + fraction * (speed_samples_[index + 1] - speed_samples_[index]);
  return std::max(0.0, value);
}

double CurrentField::heading_rad(double t_s) const {
  if (config_.model == CurrentModel::varying_direction ||
      config_.model == CurrentModel::random_speed) {
    return config_.heading_rad +
           config_.heading_amplitude_rad * std::sin(config_.angular_frequency_radps * t_s);
  }
  return config_.heading_rad;
}

double CurrentField::elevation_rad(double t_s) const {
  if (config_.model == CurrentModel::varying_direction ||
      config_.model == CurrentModel::random_speed) {
    return config_.elevation_rad +
           config_.elevation_amplitude_rad * std::sin(config_.angular_frequency_radps * t_s);
  }
  return config_.elevation_rad;
}

Vector3 CurrentField::velocity_I(double t_s) const {
  const double speed = speed_mps(t_s);
  if (speed == 0.0) return {};
  const double heading = heading_rad(t_s), elevation = elevation_rad(t_s);
  return {speed * std::cos(elevation) * std::cos(heading),
          speed * std::cos(elevation) * std::sin(heading), speed * std::sin(elevation)};
}

void validate_current(const CurrentConfig& c, const std::string& file) {
  const auto fail = [&](const char* key, const std::string& message) {
    throw InputError(file, 0, std::string("current.") + key, message);
  };
  if (!std::isfinite(c.start_s) || c.start_s < 0) fail("start_s", "must be ≥ 0");
  if (c.model == CurrentModel::none) return;
  if (!std::isfinite(c.speed_mps) || c.speed_mps < 0 || c.speed_mps > 5)
    fail("speed_mps", "must be in [0, 5] m/s");
  if (c.model == CurrentModel::random_speed) {
    if (!(c.speed_std_mps >= 0) || !std::isfinite(c.speed_std_mps))
      fail("speed_std_mps", "must be ≥ 0");
    if (!(c.correlation_time_s > 0)) fail("correlation_time_s", "must be > 0");
    if (!(c.sample_period_s > 0) || c.sample_period_s > c.correlation_time_s)
      fail("sample_period_s", "must be > 0 and no longer than correlation_time_s");
  }
}

}  // namespace auvsim

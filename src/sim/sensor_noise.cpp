#include "auvsim/sim/sensor_noise.hpp"

#include <array>

#include "auvsim/core/text.hpp"

namespace auvsim {

namespace {
using S = SensorNoise;
using R = Range;
constexpr auto kDeg = Conversion::degrees;
constexpr std::array kSensorParameters{
    real_parameter<&S::heading_bias_rad>("heading_bias_deg", "deg", R::any(),
                                         "bias of the measured heading", kDeg),
    real_parameter<&S::heading_white_rad>("heading_white_deg", "deg", R::non_negative(),
                                          "white noise (std per tick) of the measured heading",
                                          kDeg),
    real_parameter<&S::pitch_bias_rad>("pitch_bias_deg", "deg", R::any(),
                                       "bias of the measured pitch", kDeg),
    real_parameter<&S::pitch_white_rad>("pitch_white_deg", "deg", R::non_negative(),
                                        "white noise of the measured pitch", kDeg),
    real_parameter<&S::depth_bias_m>("depth_bias_m", "m", R::any(), "bias of the measured depth"),
    real_parameter<&S::depth_white_m>("depth_white_m", "m", R::non_negative(),
                                      "white noise of the measured depth"),
    real_parameter<&S::velocity_white_mps>("velocity_white_mps", "m/s", R::non_negative(),
                                           "white noise of the measured u, v, w"),
    real_parameter<&S::rate_white_radps>("rate_white_degps", "deg/s", R::non_negative(),
                                         "white noise of the measured q, r", kDeg),
};
}  // namespace

std::span<const Parameter<SensorNoise>> SensorNoise::parameters() { return kSensorParameters; }

std::optional<ParameterError> SensorNoise::validate() const {
  for (const Parameter<SensorNoise>& p : parameters()) {
    const double value = p.get(*this);
    const std::string key(p.name);
    if (!std::isfinite(value)) return ParameterError{key, "must be a finite number"};
    if (!p.range.contains(value)) {
      return ParameterError{key, "must be ≥ 0 (a standard deviation), got " + number_text(value)};
    }
  }
  return std::nullopt;
}

}  // namespace auvsim

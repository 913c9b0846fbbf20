#include "auvsim/control/common.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "auvsim/error.hpp"
#include "auvsim/plant.hpp"
#include "auvsim/util.hpp"

namespace auvsim::control {

YawModel YawModel::from(const Vehicle& vehicle) {
  YawModel model;
  model.inertia = vehicle.yaw_inertia();
  model.N_vv = vehicle.hydro.N_vv;
  model.N_uv = vehicle.hydro.N_uv;
  model.N_ur = vehicle.hydro.N_ur;
  model.N_rr = vehicle.hydro.N_rr;
  return model;
}

PitchModel PitchModel::from(const Vehicle& vehicle) {
  PitchModel model;
  model.inertia = vehicle.pitch_inertia();
  model.M_uw = vehicle.hydro.M_uw;
  model.M_qq = vehicle.hydro.M_qq;
  model.M_ww = vehicle.hydro.M_ww;
  model.M_uq = vehicle.hydro.M_uq;
  model.restoring_Nm = pitch_restoring_coefficient(vehicle);
  return model;
}

GainOrigin GainOrigin::from(const ControllerSpec& spec) {
  GainOrigin origin;
  origin.file = spec.file;
  origin.table = spec.table;
  origin.table_line = spec.line;
  origin.entries = spec.gains;
  return origin;
}

int GainOrigin::line_of(std::string_view key) const {
  for (const auto& entry : entries) {
    if (entry.key == key) return entry.line > 0 ? entry.line : table_line;
  }
  return table_line;
}

std::string GainOrigin::qualified(std::string_view key) const {
  if (table.empty()) return std::string(key);
  return table + "." + std::string(key);
}

void GainOrigin::fail(std::string_view key, const std::string& message) const {
  throw InputError(file, line_of(key), qualified(key), message);
}

namespace {
std::string number(double value) {
  // Shortest round-trip-ish text for messages (to_string prints 6 fixed decimals).
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}
}  // namespace

void GainOrigin::require_positive(std::string_view key, double value) const {
  if (!(value > 0) || !std::isfinite(value)) {
    fail(key, "must be a positive number (got " + number(value) + ")");
  }
}

void GainOrigin::require_open_range(std::string_view key, double value, double lo,
                                    double hi) const {
  if (!(value > lo && value < hi)) {
    fail(key, "must lie strictly between " + number(lo) + " and " + number(hi) + " (got " +
                  number(value) + ")");
  }
}

void GainOrigin::require_choice(std::string_view key, double value,
                                std::initializer_list<int> options,
                                std::string_view meaning) const {
  for (int option : options) {
    if (value == static_cast<double>(option)) return;
  }
  std::string valid;
  for (int option : options) {
    if (!valid.empty()) valid += ", ";
    valid += std::to_string(option);
  }
  fail(key, "must be one of " + valid + " (" + std::string(meaning) + "); got " + number(value));
}

void apply_gain_overrides(const ControllerSpec& spec, std::span<const GainSlot> slots) {
  const GainOrigin origin = GainOrigin::from(spec);
  std::vector<std::string> names;
  names.reserve(slots.size());
  for (const auto& slot : slots) names.emplace_back(slot.key);

  for (std::size_t i = 0; i < spec.gains.size(); ++i) {
    const GainEntry& entry = spec.gains[i];
    const auto qualified = origin.qualified(entry.key);
    const int line = entry.line > 0 ? entry.line : spec.line;
    const GainSlot* target = nullptr;
    for (const auto& slot : slots) {
      if (slot.key == entry.key) target = &slot;
    }
    if (target == nullptr) {
      std::string message = "unknown gain for controller type '" + spec.type + "'; " +
                            suggestion_text(entry.key, names);
      throw InputError(spec.file, line, qualified, message);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (spec.gains[j].key == entry.key) {
        throw InputError(spec.file, line, qualified,
                         "given twice (first at line " + std::to_string(spec.gains[j].line) + ")");
      }
    }
    if (!std::isfinite(entry.value)) {
      throw InputError(spec.file, line, qualified, "must be a finite number");
    }
    *target->value = entry.value;
    if (target->given != nullptr) *target->given = true;
  }
}

void validate_bismc_loop(const GainOrigin& origin, const BismcLoopGains& gains,
                         std::string_view prefix, std::string_view c_key) {
  const std::string p(prefix);
  origin.require_positive(p + "k1", gains.k1);
  origin.require_positive(p + "tau", gains.tau);
  origin.require_positive(p + std::string(c_key), gains.c);
  origin.require_positive(p + "E", gains.E);
  origin.require_positive(p + "P", gains.P);
  origin.require_positive(p + "M", gains.M);
  if (gains.form == BismcForm::lyapunov) {
    const double bound = gains.c / (4 * gains.k1);
    if (!(gains.lambda > bound) || !std::isfinite(gains.lambda)) {
      origin.fail(p + "lambda", "must exceed " + p + std::string(c_key) + "/(4 " + p +
                                    "k1) = " + number(bound) + " for the lyapunov form (got " +
                                    number(gains.lambda) + ")");
    }
  }
}

}  // namespace auvsim::control

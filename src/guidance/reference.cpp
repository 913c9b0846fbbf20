#include "auvsim/guidance/reference.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "auvsim/core/text.hpp"

namespace auvsim {

std::optional<ParameterError> ReferenceSchedule::check(const std::vector<double>& times,
                                                       const std::vector<double>& values) {
  if (times.empty()) return ParameterError{"times_s", "must hold at least one time"};
  if (times.size() != values.size()) {
    return ParameterError{"values", "must have as many entries as times_s (" +
                                        std::to_string(times.size()) + "), has " +
                                        std::to_string(values.size())};
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i])) return ParameterError{"times_s", "must be finite numbers"};
    if (!std::isfinite(values[i])) return ParameterError{"values", "must be finite numbers"};
  }
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) {
      return ParameterError{"times_s", "must be strictly increasing: entry " + std::to_string(i) +
                                           " (" + number_text(times[i]) +
                                           " s) does not follow entry " + std::to_string(i - 1) +
                                           " (" + number_text(times[i - 1]) + " s)"};
    }
  }
  if (times.front() < 0) return ParameterError{"times_s", "must start at a time ≥ 0"};
  return std::nullopt;
}

ReferenceSchedule::ReferenceSchedule(Kind kind, std::vector<double> times_s,
                                     std::vector<double> values)
    : kind_(kind), times_(std::move(times_s)), values_(std::move(values)) {
  throw_if_invalid(check(times_, values_));
}

ReferenceSample ReferenceSchedule::sample(double t_s, std::size_t& segment) const {
  // Index of the last breakpoint at or before t: the hinted one where t lies in its segment
  // (what the search would find), else by the search.
  std::size_t i = segment;
  if (!(i < times_.size() && times_[i] <= t_s && (i + 1 == times_.size() || t_s < times_[i + 1]))) {
    const auto upper = std::upper_bound(times_.begin(), times_.end(), t_s);
    if (upper == times_.begin()) return {values_.front(), 0.0, 0.0};
    i = static_cast<std::size_t>(upper - times_.begin()) - 1;
    segment = i;
  }
  if (kind_ == Kind::steps || i + 1 == times_.size()) return {values_[i], 0.0, 0.0};
  const double slope = (values_[i + 1] - values_[i]) / (times_[i + 1] - times_[i]);
  return {values_[i] + slope * (t_s - times_[i]), slope, 0.0};
}

}  // namespace auvsim

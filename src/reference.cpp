#include "auvsim/reference.hpp"

#include <algorithm>
#include <stdexcept>

namespace auvsim {

ReferenceSchedule::ReferenceSchedule(Kind kind, std::vector<double> times_s,
                                     std::vector<double> values)
    : kind_(kind), times_(std::move(times_s)), values_(std::move(values)) {
  if (times_.empty() || times_.size() != values_.size()) {
    throw std::invalid_argument("reference: times and values must be non-empty and equally long");
  }
  for (std::size_t i = 1; i < times_.size(); ++i) {
    if (!(times_[i] > times_[i - 1])) {
      throw std::invalid_argument("reference: times must be strictly increasing");
    }
  }
}

ReferenceSample ReferenceSchedule::sample(double t_s) const {
  // Index of the last breakpoint at or before t.
  const auto upper = std::upper_bound(times_.begin(), times_.end(), t_s);
  if (upper == times_.begin()) return {values_.front(), 0.0, 0.0};
  const auto i = static_cast<std::size_t>(upper - times_.begin()) - 1;
  if (kind_ == Kind::steps || i + 1 == times_.size()) return {values_[i], 0.0, 0.0};
  const double slope = (values_[i + 1] - values_[i]) / (times_[i + 1] - times_[i]);
  return {values_[i] + slope * (t_s - times_[i]), slope, 0.0};
}

}  // namespace auvsim

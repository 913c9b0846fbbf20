// Reference schedules for heading and depth: steps at given times, or a piecewise-linear
// breakpoint list. Values are in internal units (rad for heading, m NED for depth).
#pragma once

#include <vector>

#include "auvsim/control/controller.hpp"

namespace auvsim {

class ReferenceSchedule {
 public:
  enum class Kind {
    steps,        ///< value[i] holds from times[i] until times[i+1]; rates are zero
    breakpoints,  ///< linear between (times[i], value[i]); held after the last
  };

  ReferenceSchedule() = default;
  /// times strictly increasing, same length as values, at least one entry. Checked by the
  /// scenario loader, which names the keys; here a violation throws std::invalid_argument.
  ReferenceSchedule(Kind kind, std::vector<double> times_s, std::vector<double> values);

  /// Value and derivatives at time t. Before the first time the first value holds.
  ReferenceSample sample(double t_s) const;
  Kind kind() const { return kind_; }
  const std::vector<double>& times_s() const { return times_; }
  const std::vector<double>& values() const { return values_; }

 private:
  Kind kind_ = Kind::steps;
  std::vector<double> times_{0.0};
  std::vector<double> values_{0.0};
};

}  // namespace auvsim

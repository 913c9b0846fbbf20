#include "auvsim/sim/trace_recorder.hpp"

#include <algorithm>

namespace auvsim {

TraceRecorder::TraceRecorder(std::size_t stride, std::size_t expected_ticks)
    : stride_(std::max<std::size_t>(stride, 1)) {
  if (expected_ticks > 0) records_.reserve(expected_ticks / stride_ + 2);
}

void TraceRecorder::on_tick(const LogRecord& record) {
  if (record.tick % stride_ == 0) {
    records_.push_back(record);
    last_.reset();
  } else {
    last_ = record;
  }
}

void TraceRecorder::on_finish() {
  if (last_) records_.push_back(*last_);
  last_.reset();
}

}  // namespace auvsim

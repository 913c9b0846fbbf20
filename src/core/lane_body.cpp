#include "auvsim/core/lane_body.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace auvsim {

bool lane_body_available(LaneBody body) {
  switch (body) {
    case LaneBody::scalar:
    case LaneBody::sse2:
      return true;
#if defined(__x86_64__)
    case LaneBody::avx2:
      return __builtin_cpu_supports("avx2");
    case LaneBody::avx512:
      return __builtin_cpu_supports("avx512f");
#else
    case LaneBody::avx2:
    case LaneBody::avx512:
      return true;
#endif
  }
  return false;
}

std::string_view lane_body_name(LaneBody body) {
  switch (body) {
    case LaneBody::scalar:
      return "scalar";
    case LaneBody::sse2:
      return "sse2";
    case LaneBody::avx2:
      return "avx2";
    case LaneBody::avx512:
      return "avx512";
  }
  return "unknown";
}

void require_lane_body(LaneBody body, std::string_view what) {
  if (lane_body_available(body)) return;
  throw std::invalid_argument(std::string(what) + ": this processor cannot run the lane body " +
                              std::string(lane_body_name(body)));
}

namespace {
LaneBody choose_lane_body() {
  const char* asked = std::getenv("AUVSIM_LANE_BODY");
  if (asked == nullptr || *asked == '\0') {
    for (LaneBody body : {LaneBody::avx512, LaneBody::avx2}) {
      if (lane_body_available(body)) return body;
    }
    return LaneBody::sse2;
  }
  for (LaneBody body : {LaneBody::sse2, LaneBody::avx2, LaneBody::avx512}) {
    if (lane_body_name(body) != asked) continue;
    if (!lane_body_available(body)) {
      throw std::invalid_argument("AUVSIM_LANE_BODY=" + std::string(asked) +
                                  ": this processor cannot run that lane body (it can run sse2" +
                                  (lane_body_available(LaneBody::avx2) ? ", avx2" : "") + ")");
    }
    return body;
  }
  throw std::invalid_argument("AUVSIM_LANE_BODY=" + std::string(asked) +
                              ": not a lane body; valid: sse2, avx2, avx512");
}
}  // namespace

LaneBody preferred_lane_body() {
  static const LaneBody body = choose_lane_body();
  return body;
}

}  // namespace auvsim

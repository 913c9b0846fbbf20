#include "auvsim/guidance/guidance.hpp"

#include <algorithm>

namespace auvsim {

std::string guidance_log_fields_problem(std::span<const GuidanceLogField> fields) {
  if (fields.size() > GuidanceLogValues::kMaxFields) {
    return std::to_string(fields.size()) + " log fields, at most " +
           std::to_string(GuidanceLogValues::kMaxFields) + " are allowed";
  }
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string& name = fields[i].name;
    const bool identifier = !name.empty() && name.front() >= 'a' && name.front() <= 'z' &&
                            std::all_of(name.begin(), name.end(), [](char c) {
                              return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
                            });
    if (!identifier) {
      return "log field '" + name +
             "' is not a lower-case identifier ([a-z][a-z0-9_]*, the unit in the name: "
             "cross_track_m)";
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (fields[j].name == name) return "log field '" + name + "' is named twice";
    }
  }
  return "";
}

}  // namespace auvsim

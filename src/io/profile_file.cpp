#include "auvsim/io/profile_file.hpp"

#include <filesystem>

#include "auvsim/core/error.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/io/vehicle_file.hpp"
#include "gain_tables.hpp"
#include "toml_reader.hpp"

namespace auvsim {

namespace {
std::vector<GainTable> read_profile_gains(detail::TableReader& top, ControlAxis axis) {
  const std::string name(to_string(axis));
  auto axis_table = top.optional_table(name);
  if (!axis_table) return {};
  std::vector<GainTable> tables = detail::read_gain_tables(*axis_table, axis, name);
  axis_table->finish();
  return tables;
}

Profile read_profile(const toml::table& root, const std::string& path) {
  namespace fs = std::filesystem;
  detail::TableReader top(root, path, "");
  Profile p;
  p.file = path;
  p.name = top.string("name");
  p.description = top.string_or("description", "");
  top.choice("kind", {"profile"}, "profile");
  const std::string vehicle = top.string_or("vehicle", "");
  if (!vehicle.empty()) {
    const fs::path vehicle_path = fs::path(path).parent_path() / vehicle;
    std::error_code ec;
    if (!fs::is_regular_file(vehicle_path, ec)) {
      top.fail("vehicle", "file '" + vehicle_path.string() + "' not found");
    }
    p.vehicle_file = vehicle_path.lexically_normal().string();
    (void)load_vehicle(p.vehicle_file);  // checked now, not at the first run
  }
  p.heading_prefilter_s = top.number_or("heading_prefilter_time_constant_s", 0.0);
  p.depth_prefilter_s = top.number_or("depth_prefilter_time_constant_s", 0.0);
  for (auto [value, key] : {std::pair{p.heading_prefilter_s, "heading_prefilter_time_constant_s"},
                            {p.depth_prefilter_s, "depth_prefilter_time_constant_s"}}) {
    if (value < 0) top.fail(key, "must be ≥ 0 s (0 = off), got " + number_text(value));
  }
  p.rudder_area_scale = top.positive_or("rudder_area_scale", 1.0);
  p.elevator_area_scale = top.positive_or("elevator_area_scale", 1.0);
  p.heading_gains = read_profile_gains(top, ControlAxis::heading);
  p.depth_gains = read_profile_gains(top, ControlAxis::depth);
  top.finish();
  // The overrides on their own, on the paper's defaults: a bad value names this file's line.
  HeadingGainSet heading;
  DepthGainSet depth;
  apply_gain_tables(p.heading_gains, heading);
  apply_gain_tables(p.depth_gains, depth);
  return p;
}

}  // namespace

Profile load_profile(const std::string& path) {
  return read_profile(detail::parse_toml_file(path), path);
}

Profile load_profile_from_text(std::string_view text, const std::string& path) {
  return read_profile(detail::parse_toml_text(text, path), path);
}

void apply_profile(Scenario& s, const Profile& p) {
  if (!p.vehicle_file.empty()) s.vehicle = load_vehicle(p.vehicle_file);
  s.vehicle.rudder.area_m2 *= p.rudder_area_scale;
  s.vehicle.elevator.area_m2 *= p.elevator_area_scale;
  if (p.heading_prefilter_s > 0)
    s.guidance.heading_prefilter.time_constant_s = p.heading_prefilter_s;
  if (p.depth_prefilter_s > 0) s.guidance.depth_prefilter.time_constant_s = p.depth_prefilter_s;
  apply_gain_tables(p.heading_gains, s.heading.gains);
  apply_gain_tables(p.depth_gains, s.depth.gains);
  validate_scenario(s);
}

}  // namespace auvsim

#include "auvsim/paper/study.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

#include "auvsim/core/error.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/sim/simulate.hpp"

namespace auvsim::paper {

namespace fs = std::filesystem;

const std::vector<std::string>& families() {
  // The paper's three, whatever else is registered.
  static const std::vector<std::string> names{"bc", "smc", "bismc"};
  return names;
}

std::string display_name(const std::string& family) {
  if (family == "bc") return "BC";
  if (family == "smc") return "SMC";
  if (family == "bismc") return "BISMC";
  return family;
}

std::string case_title(int number) {
  switch (number) {
    case 1:
      return "Case 1: no current";
    case 2:
      return "Case 2: constant current 0.3 m/s, 45°/45°";
    case 3:
      return "Case 3: 0.3 m/s, direction 45° + 10° sin(0.2 t)";
    default:
      return "Case 4: Case 3 directions, random speed";
  }
}

std::string table_name(int case_number) { return case_number == 4 ? "Table 5" : "Table 4"; }

std::string profile_file(const ReproduceOptions& o) {
  const fs::path dir = o.profile_dir.empty() ? fs::path(o.scenario_dir).parent_path() / "profiles"
                                             : fs::path(o.profile_dir);
  const fs::path path = dir / (o.profile + ".toml");
  if (!fs::exists(path)) {
    std::vector<std::string> valid;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".toml") valid.push_back(entry.path().stem().string());
    }
    throw InputError(path.string(), 0, "--profile",
                     "unknown profile '" + o.profile + "'; " + suggestion(o.profile, valid, true));
  }
  return path.string();
}

Scenario case_scenario(const ReproduceOptions& options, const Profile& profile, int case_number,
                       const std::string& family) {
  Scenario s = load_scenario(
      (fs::path(options.scenario_dir) / fmt::format("case{}.toml", case_number)).string());
  apply_profile(s, profile);
  const ControllerType type = *parse_controller_type(family);
  select_controller_family(s, type, type);
  return s;
}

RunMetrics run_case(const ReproduceOptions& options, const Profile& profile, int case_number,
                    const std::string& family) {
  SimulationOptions metrics_only;
  metrics_only.keep_trace = false;
  return simulate(case_scenario(options, profile, case_number, family), metrics_only).metrics;
}

const RunMetrics& find_result(const std::vector<CaseResult>& results, int c,
                              const std::string& family) {
  for (const CaseResult& r : results) {
    if (r.case_number == c && r.family == family) return r.metrics;
  }
  throw std::invalid_argument(fmt::format("no result for case{} {}", c, family));
}

}  // namespace auvsim::paper

#include "auvsim/reproduce.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "auvsim/claims.hpp"
#include "auvsim/error.hpp"
#include "auvsim/output.hpp"
#include "auvsim/simulation.hpp"
#include "gain_tables.hpp"
#include "parallel.hpp"
#include "toml_reader.hpp"

namespace auvsim {

namespace fs = std::filesystem;

const std::vector<std::string>& paper_families() {
  static const std::vector<std::string> families = {"bc", "smc", "bismc"};
  return families;
}

namespace {

std::string display_name(const std::string& family) {
  if (family == "bc") return "BC";
  if (family == "smc") return "SMC";
  if (family == "bismc") return "BISMC";
  return family;
}

const char* case_title(int number) {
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

std::vector<ControllerSpec> read_profile_gains(detail::TableReader& top, const char* axis) {
  auto axis_table = top.optional_table(axis);
  if (!axis_table) return {};
  std::vector<ControllerSpec> specs = detail::read_gain_tables(*axis_table, axis);
  axis_table->finish();
  return specs;
}

void merge_gains(std::vector<ControllerSpec>& into, const std::vector<ControllerSpec>& from) {
  for (const ControllerSpec& override_spec : from) {
    bool merged = false;
    for (ControllerSpec& spec : into) {
      if (spec.type != override_spec.type) continue;
      for (const GainEntry& gain : override_spec.gains) {
        bool replaced = false;
        for (GainEntry& existing : spec.gains) {
          if (existing.key == gain.key) {
            existing = gain;
            replaced = true;
          }
        }
        if (!replaced) spec.gains.push_back(gain);
      }
      merged = true;
    }
    if (!merged) into.push_back(override_spec);
  }
}

nlohmann::json tracking_json(const TrackingMetrics& m) {
  return {{"IAE", m.IAE}, {"AVE", m.AVE}, {"ITAE", m.ITAE}, {"ASSE", m.ASSE}};
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) return {};
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

Profile load_profile(const std::string& path) {
  const toml::table root = detail::parse_toml_file(path);
  detail::TableReader top(root, path, "");
  Profile p;
  p.name = top.string("name");
  p.description = top.string_or("description", "");
  const std::string vehicle = top.string_or("vehicle", "");
  if (!vehicle.empty()) {
    const fs::path vehicle_path = fs::path(path).parent_path() / vehicle;
    if (!fs::exists(vehicle_path))
      top.fail("vehicle", "file '" + vehicle_path.string() + "' not found");
    p.vehicle_file = vehicle_path.lexically_normal().string();
  }
  p.heading_prefilter_s = top.number_or("heading_prefilter_time_constant_s", 0.0);
  p.depth_prefilter_s = top.number_or("depth_prefilter_time_constant_s", 0.0);
  if (p.heading_prefilter_s < 0) top.fail("heading_prefilter_time_constant_s", "must be ≥ 0");
  if (p.depth_prefilter_s < 0) top.fail("depth_prefilter_time_constant_s", "must be ≥ 0");
  p.rudder_area_scale = top.positive_or("rudder_area_scale", 1.0);
  p.elevator_area_scale = top.positive_or("elevator_area_scale", 1.0);
  p.heading_gains = read_profile_gains(top, "heading");
  p.depth_gains = read_profile_gains(top, "depth");
  top.finish();
  return p;
}

void apply_profile(Scenario& s, const Profile& p) {
  if (!p.vehicle_file.empty()) s.vehicle = load_vehicle(p.vehicle_file);
  s.vehicle.rudder.area_m2 *= p.rudder_area_scale;
  s.vehicle.elevator.area_m2 *= p.elevator_area_scale;
  if (p.heading_prefilter_s > 0) s.heading_prefilter.time_constant_s = p.heading_prefilter_s;
  if (p.depth_prefilter_s > 0) s.depth_prefilter.time_constant_s = p.depth_prefilter_s;
  merge_gains(s.heading_gains, p.heading_gains);
  merge_gains(s.depth_gains, p.depth_gains);
  validate_vehicle(s.vehicle);
  validate_scenario(s);
}

std::string profile_file(const ReproduceOptions& o) {
  const fs::path dir = o.profile_dir.empty() ? fs::path(o.scenario_dir).parent_path() / "profiles"
                                             : fs::path(o.profile_dir);
  const fs::path path = dir / (o.profile + ".toml");
  if (!fs::exists(path)) {
    std::string valid;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".toml") {
        valid += (valid.empty() ? "" : ", ") + entry.path().stem().string();
      }
    }
    throw InputError(path.string(), 0, "--profile",
                     "unknown profile '" + o.profile + "'; valid: " + valid);
  }
  return path.string();
}

namespace {
Scenario case_scenario(const ReproduceOptions& options, const Profile& profile, int case_number,
                       const std::string& family) {
  Scenario s = load_scenario(
      (fs::path(options.scenario_dir) / fmt::format("case{}.toml", case_number)).string());
  apply_profile(s, profile);
  select_controller_family(s, family, family);
  return s;
}
}  // namespace

RunMetrics run_case(const ReproduceOptions& options, const Profile& profile, int case_number,
                    const std::string& family) {
  return simulate(case_scenario(options, profile, case_number, family)).metrics;
}

ReproduceReport run_reproduction(const ReproduceOptions& options) {
  const Profile profile = load_profile(profile_file(options));
  std::ifstream tables_in(options.paper_tables);
  if (!tables_in) throw InputError(options.paper_tables, 0, "", "paper tables file not found");
  nlohmann::json paper;
  try {
    tables_in >> paper;
  } catch (const nlohmann::json::exception& error) {
    throw InputError(options.paper_tables, 0, "", std::string("invalid JSON: ") + error.what());
  }

  // All scenarios are loaded (and so validated) before any run starts.
  struct Job {
    int case_number;
    std::string family;
    Scenario scenario;
  };
  std::vector<Job> jobs;
  for (int c = 1; c <= 4; ++c) {
    for (const std::string& family : paper_families()) {
      jobs.push_back({c, family, case_scenario(options, profile, c, family)});
    }
  }
  std::vector<CaseResult> results(jobs.size());
  std::mutex progress_mutex;
  detail::parallel_for(jobs.size(), options.threads, [&](std::size_t i) {
    const Job& job = jobs[i];
    const SimulationResult result = simulate(job.scenario);
    if (options.write_traces) {
      write_run_outputs(
          (fs::path(options.out_dir) / "runs" / fmt::format("case{}", job.case_number) / job.family)
              .string(),
          job.scenario, result);
    }
    results[i] = {job.case_number, job.family, result.metrics};
    if (options.progress) {
      std::lock_guard lock(progress_mutex);
      options.progress(
          fmt::format("  [{:2}/{}] case{} {:<5} heading IAE {:7.1f} deg·s, depth IAE {:7.1f} m·s",
                      i + 1, jobs.size(), job.case_number, job.family,
                      result.metrics.heading_deg.IAE, result.metrics.depth_m.IAE));
    }
  });

  ReproduceReport report;
  report.results = results;

  // Side-by-side tables.
  struct Row {
    const char* metric;
    const char* axis;
    const char* label;
    double scale;  // paper prints ITAE in units of 10^4 in the PDF; the JSON holds full values
  };
  const std::vector<Row> rows = {
      {"IAE", "heading", "IAE ψ [deg·s]", 1},    {"IAE", "depth", "IAE z [m·s]", 1},
      {"AVE", "heading", "AVE ψ [deg]", 1},      {"AVE", "depth", "AVE z [m]", 1},
      {"ITAE", "heading", "ITAE ψ [deg·s²]", 1}, {"ITAE", "depth", "ITAE z [m·s²]", 1},
      {"ASSE", "heading", "ASSE ψ [deg]", 1},    {"ASSE", "depth", "ASSE z [m]", 1}};
  const auto ours = [&](int c, const std::string& family, const Row& row) {
    for (const CaseResult& r : results) {
      if (r.case_number != c || r.family != family) continue;
      const TrackingMetrics& m =
          std::string(row.axis) == "heading" ? r.metrics.heading_deg : r.metrics.depth_m;
      const std::string metric = row.metric;
      return metric == "IAE" ? m.IAE : metric == "AVE" ? m.AVE : metric == "ITAE" ? m.ITAE : m.ASSE;
    }
    return std::nan("");
  };
  const auto theirs = [&](int c, const std::string& family, const Row& row) {
    const auto& cases = paper.at("cases");
    const std::string key = fmt::format("case{}", c);
    if (!cases.contains(key)) return std::nan("");
    const auto& entry = cases.at(key).at(display_name(family)).at(row.axis);
    return entry.contains(row.metric) ? entry.at(row.metric).get<double>() : std::nan("");
  };
  const auto format_value = [](double v) {
    if (!std::isfinite(v)) return std::string("-");
    if (std::abs(v) >= 1e4) return fmt::format("{:.4g}", v);
    if (std::abs(v) >= 100) return fmt::format("{:.1f}", v);
    return fmt::format("{:.3f}", v);
  };
  const auto format_diff = [](double ours_value, double paper_value) {
    if (!std::isfinite(ours_value) || !std::isfinite(paper_value) || paper_value == 0) {
      return std::string("-");
    }
    return fmt::format("{:+.0f}%", 100.0 * (ours_value - paper_value) / paper_value);
  };

  std::string text = fmt::format("\nProfile '{}': {}\n", profile.name, profile.description);
  std::string md;
  nlohmann::json metrics_json;
  metrics_json["profile"] = profile.name;
  for (int c = 1; c <= 4; ++c) {
    text += fmt::format("\n{} ({})\n", c == 4 ? "Table 5" : "Table 4", case_title(c));
    text += fmt::format("{:<18}", "metric");
    md += fmt::format("\n### {} ({})\n\n| metric |", case_title(c), c == 4 ? "Table 5" : "Table 4");
    for (const std::string& f : paper_families()) {
      text += fmt::format(" | {:>9} {:>9} {:>6}", display_name(f) + " ours", "paper", "diff");
      md += fmt::format(" {} ours | {} paper | diff |", display_name(f), display_name(f));
    }
    text += "\n";
    md += "\n|---|";
    for (std::size_t k = 0; k < paper_families().size(); ++k) md += "---:|---:|---:|";
    md += "\n";
    for (const Row& row : rows) {
      const bool asse = std::string(row.metric) == "ASSE";
      text += fmt::format("{:<18}", row.label);
      md += fmt::format("| {} |", row.label);
      for (const std::string& f : paper_families()) {
        const double a = ours(c, f, row), b = asse && c != 4 ? std::nan("") : theirs(c, f, row);
        text += fmt::format(" | {:>9} {:>9} {:>6}", format_value(a), format_value(b),
                            format_diff(a, b));
        md += fmt::format(" {} | {} | {} |", format_value(a), format_value(b), format_diff(a, b));
      }
      text += "\n";
      md += "\n";
    }
    // Fin activity: what the paper only shows in pictures.
    md +=
        "\nFin activity (ours only): total variation [deg/s] / share above 1 Hz / time "
        "saturated\n\n";
    md += "| fin |";
    for (const std::string& f : paper_families()) md += fmt::format(" {} |", display_name(f));
    md += "\n|---|---|---|---|\n";
    for (const char* fin : {"rudder", "elevator"}) {
      md += fmt::format("| {} |", fin);
      for (const std::string& f : paper_families()) {
        for (const CaseResult& r : results) {
          if (r.case_number != c || r.family != f) continue;
          const FinMetrics& m =
              std::string(fin) == "rudder" ? r.metrics.rudder : r.metrics.elevator;
          md += fmt::format(" {:.2f} / {:.0f}% / {:.1f}% |", m.total_variation_degps,
                            100 * m.high_frequency_share, 100 * m.saturated_fraction);
        }
      }
      md += "\n";
    }
  }
  for (const CaseResult& r : results) {
    nlohmann::json& entry =
        metrics_json["cases"][fmt::format("case{}", r.case_number)][display_name(r.family)];
    entry["ours"] = {{"heading", tracking_json(r.metrics.heading_deg)},
                     {"depth", tracking_json(r.metrics.depth_m)},
                     {"fins",
                      {{"rudder",
                        {{"total_variation_degps", r.metrics.rudder.total_variation_degps},
                         {"high_frequency_share", r.metrics.rudder.high_frequency_share},
                         {"saturated_fraction", r.metrics.rudder.saturated_fraction}}},
                       {"elevator",
                        {{"total_variation_degps", r.metrics.elevator.total_variation_degps},
                         {"high_frequency_share", r.metrics.elevator.high_frequency_share},
                         {"saturated_fraction", r.metrics.elevator.saturated_fraction}}}}}};
    const std::string key = fmt::format("case{}", r.case_number);
    if (paper.at("cases").contains(key)) {
      entry["paper"] = paper.at("cases").at(key).at(display_name(r.family));
    }
  }
  report.tables_text = text;
  report.metrics_json = metrics_json.dump(2) + "\n";
  write_file_atomically((fs::path(options.out_dir) / "metrics.json").string(), report.metrics_json);

  std::string claims_md =
      "\n### The paper's claims in our runs\n\n| claim | holds | evidence |\n|---|---|---|\n";
  for (const ClaimCheck& check : check_paper_claims(results)) {
    claims_md += fmt::format("| {} | {} | {} |\n", check.claim, check.holds ? "yes" : "**no**",
                             check.evidence);
  }
  report.profile_name = profile.name;
  report.markdown =
      fmt::format("\n## Profile `{}`\n\n{}. Command: `auvsim reproduce --profile {}`.\n",
                  profile.name, profile.description, profile.name) +
      md + claims_md;
  return report;
}

}  // namespace auvsim

namespace auvsim {

std::string reproduction_document(const std::vector<ReproduceReport>& reports,
                                  const std::string& notes_path) {
  std::string doc =
      "# Reproduction of the paper's Tables 4 and 5\n\n"
      "<!-- Generated by `auvsim reproduce`; do not edit. The analysis at the end comes from "
      "data/paper/reproduction_notes.md. -->\n\n"
      "Heading metrics over 0–120 s in degrees, depth metrics over 0–200 s in metres, ITAE with "
      "absolute time; ASSE is the mean |error| over the last half of each reference segment "
      "(docs/metrics.md); the paper gives ASSE for Case 4 only. diff = (ours − paper) / paper. "
      "Fin activity: total variation of the fin angle per second, the share of it above 1 Hz, "
      "and the share of time at the fin limit.\n";
  for (const ReproduceReport& report : reports) doc += report.markdown;
  doc.append("\n").append(read_text(notes_path));  // append: GCC 12 -Wrestrict false positive
  return doc;
}

}  // namespace auvsim

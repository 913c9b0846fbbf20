#include "auvsim/paper/report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "auvsim/io/json.hpp"

namespace auvsim::paper {

namespace {

struct Row {
  const char* metric;
  const char* axis;
  const char* label;
};
constexpr Row kRows[] = {{"IAE", "heading", "IAE ψ [deg·s]"},    {"IAE", "depth", "IAE z [m·s]"},
                         {"AVE", "heading", "AVE ψ [deg]"},      {"AVE", "depth", "AVE z [m]"},
                         {"ITAE", "heading", "ITAE ψ [deg·s²]"}, {"ITAE", "depth", "ITAE z [m·s²]"},
                         {"ASSE", "heading", "ASSE ψ [deg]"},    {"ASSE", "depth", "ASSE z [m]"}};

double ours(const std::vector<CaseResult>& results, int c, const std::string& family,
            const Row& row) {
  for (const CaseResult& r : results) {
    if (r.case_number != c || r.family != family) continue;
    const TrackingMetrics& m =
        std::string(row.axis) == "heading" ? r.metrics.heading_deg : r.metrics.depth_m;
    const std::string metric = row.metric;
    return metric == "IAE" ? m.IAE : metric == "AVE" ? m.AVE : metric == "ITAE" ? m.ITAE : m.ASSE;
  }
  return std::nan("");
}

/// The paper's value; it gives ASSE for Case 4 only.
double theirs(const PaperTables& paper, int c, const std::string& family, const Row& row) {
  if (std::string(row.metric) == "ASSE" && c != 4) return std::nan("");
  return paper.value(c, family, row.axis, row.metric);
}

std::string format_value(double v) {
  if (!std::isfinite(v)) return "-";
  if (std::abs(v) >= 1e4) return fmt::format("{:.4g}", v);
  if (std::abs(v) >= 100) return fmt::format("{:.1f}", v);
  return fmt::format("{:.3f}", v);
}

std::string format_diff(double ours_value, double paper_value) {
  if (!std::isfinite(ours_value) || !std::isfinite(paper_value) || paper_value == 0) return "-";
  return fmt::format("{:+.0f}%", 100.0 * (ours_value - paper_value) / paper_value);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) return {};
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

std::string tables_text(const Profile& profile, const std::vector<CaseResult>& results,
                        const PaperTables& paper) {
  std::string text = fmt::format("\nProfile '{}': {}\n", profile.name, profile.description);
  for (int c = 1; c <= kCaseCount; ++c) {
    text += fmt::format("\n{} ({})\n", table_name(c), case_title(c));
    text += fmt::format("{:<18}", "metric");
    for (const std::string& f : families()) {
      text += fmt::format(" | {:>9} {:>9} {:>6}", display_name(f) + " ours", "paper", "diff");
    }
    text += "\n";
    for (const Row& row : kRows) {
      text += fmt::format("{:<18}", row.label);
      for (const std::string& f : families()) {
        const double a = ours(results, c, f, row), b = theirs(paper, c, f, row);
        text += fmt::format(" | {:>9} {:>9} {:>6}", format_value(a), format_value(b),
                            format_diff(a, b));
      }
      text += "\n";
    }
  }
  return text;
}

std::string markdown_section(const Profile& profile, const std::vector<CaseResult>& results,
                             const PaperTables& paper, const std::vector<ClaimCheck>& claims) {
  std::string md =
      fmt::format("\n## Profile `{}`\n\n{}. Command: `auvsim reproduce --profile {}`.\n",
                  profile.name, profile.description, profile.name);
  for (int c = 1; c <= kCaseCount; ++c) {
    md += fmt::format("\n### {} ({})\n\n| metric |", case_title(c), table_name(c));
    for (const std::string& f : families()) {
      md += fmt::format(" {} ours | {} paper | diff |", display_name(f), display_name(f));
    }
    md += "\n|---|";
    for (std::size_t k = 0; k < families().size(); ++k) md += "---:|---:|---:|";
    md += "\n";
    for (const Row& row : kRows) {
      md += fmt::format("| {} |", row.label);
      for (const std::string& f : families()) {
        const double a = ours(results, c, f, row), b = theirs(paper, c, f, row);
        md += fmt::format(" {} | {} | {} |", format_value(a), format_value(b), format_diff(a, b));
      }
      md += "\n";
    }
    // Fin activity: what the paper only shows in pictures.
    md +=
        "\nFin activity (ours only): total variation [deg/s] / share above 1 Hz / time "
        "saturated\n\n";
    md += "| fin |";
    for (const std::string& f : families()) md += fmt::format(" {} |", display_name(f));
    md += "\n|---|---|---|---|\n";
    for (const char* fin : {"rudder", "elevator"}) {
      md += fmt::format("| {} |", fin);
      for (const std::string& f : families()) {
        const RunMetrics& r = find_result(results, c, f);
        const FinMetrics& m = std::string(fin) == "rudder" ? r.rudder : r.elevator;
        md += fmt::format(" {:.2f} / {:.0f}% / {:.1f}% |", m.total_variation_degps,
                          100 * m.high_frequency_share, 100 * m.saturated_fraction);
      }
      md += "\n";
    }
  }
  md += "\n### The paper's claims in our runs\n\n| claim | holds | evidence |\n|---|---|---|\n";
  for (const ClaimCheck& check : claims) {
    md += fmt::format("| {} | {} | {} |\n", check.claim, check.holds ? "yes" : "**no**",
                      check.evidence);
  }
  return md;
}

std::string metrics_json(const Profile& profile, const std::vector<CaseResult>& results,
                         const PaperTables& paper) {
  nlohmann::json out;
  out["profile"] = profile.name;
  for (const CaseResult& r : results) {
    nlohmann::json& entry =
        out["cases"][fmt::format("case{}", r.case_number)][display_name(r.family)];
    entry["ours"] = to_json(r.metrics);
    if (paper.has_case(r.case_number)) entry["paper"] = paper.entry(r.case_number, r.family);
  }
  return out.dump(2) + "\n";
}

std::string reproduction_document(const std::vector<std::string>& sections,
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
  for (const std::string& section : sections) doc += section;
  doc.append("\n").append(read_text(notes_path));  // append: GCC 12 -Wrestrict false positive
  return doc;
}

}  // namespace auvsim::paper

// auvsim reproduce: the paper's Cases 1-4 × {BC, SMC, BISMC} under one or more profiles, the
// turning test, the report and the figures.
#include "auvsim/paper/reproduce.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <sstream>

#include "auvsim/core/error.hpp"
#include "auvsim/io/outputs.hpp"
#include "auvsim/paper/report.hpp"
#include "command.hpp"

namespace auvsim::cli {

int reproduce_command(const ReproduceCommandOptions& o) {
  // The first profile is the main one (traces, turning test, figures in --out); the others are
  // reported beside it, their traces under --out/profiles/<name>.
  std::vector<std::string> profiles;
  std::stringstream list(o.profiles);
  for (std::string name; std::getline(list, name, ',');) {
    if (!name.empty()) profiles.push_back(name);
  }
  if (profiles.empty()) {
    throw InputError("command line", 0, "--profile", "give at least one profile name");
  }
  check_output_folder("--out", o.study.out_dir, {"metrics.json"});
  if (!o.report_path.empty()) check_output_file("--report", o.report_path);
  // Every profile is found and read before the first run, so a typo fails at once.
  for (const std::string& name : profiles) {
    paper::ReproduceOptions options = o.study;
    options.profile = name;
    (void)load_profile(paper::profile_file(options));
  }
  std::vector<std::string> sections;
  const std::string main_out = o.study.out_dir;
  for (std::size_t i = 0; i < profiles.size(); ++i) {
    paper::ReproduceOptions options = o.study;
    options.profile = profiles[i];
    if (i > 0)
      options.out_dir = (std::filesystem::path(main_out) / "profiles" / profiles[i]).string();
    options.progress = print_line;
    print_line(fmt::format("profile '{}' -> {}", profiles[i], options.out_dir));
    const paper::ReproduceReport report = paper::run_reproduction(options);
    fmt::print("{}", report.tables_text);
    sections.push_back(report.markdown);
  }
  if (!o.report_path.empty()) {
    const std::string notes = (std::filesystem::path(o.study.scenario_dir).parent_path() / "paper" /
                               "reproduction_notes.md")
                                  .string();
    write_file_atomically(o.report_path, paper::reproduction_document(sections, notes));
    fmt::print("wrote {}\n", o.report_path);
  }
  if (!o.no_turn) {
    TurnOptions turn;
    turn.out_dir = (std::filesystem::path(main_out) / "turn").string();
    const int status = turn_command(turn);
    if (status != 0) return status;
  }
  if (!o.no_plots && !o.no_turn) return plot_command({{main_out}, "", "", false});
  return 0;
}

}  // namespace auvsim::cli

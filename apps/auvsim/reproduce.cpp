// auvsim reproduce: the paper's Cases 1-4 × {BC, SMC, BISMC} under one or more profiles, the
// turning test, the report and the figures.
#include "auvsim/paper/reproduce.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <sstream>

#include "auvsim/core/error.hpp"
#include "auvsim/io/outputs.hpp"
#include "auvsim/paper/report.hpp"
#include "command.hpp"

namespace auvsim::cli {

namespace {
struct ReproduceCommandOptions {
  paper::ReproduceOptions study;
  std::string profiles = "paper-literal,calibrated";
  std::string report_path = "docs/reproduction.md";
  bool no_plots = false;
  bool no_turn = false;
};

int reproduce(const ReproduceCommandOptions& o) {
  // The first profile is the main one (traces, turning test, figures in --out); the others are
  // reported beside it, their traces under --out/profiles/<name>.
  std::vector<std::string> profiles;
  std::stringstream list(o.profiles);
  for (std::string name; std::getline(list, name, ',');) {
    if (!name.empty()) profiles.push_back(name);
  }
  if (profiles.empty()) throw InputError("", 0, "--profile", "give at least one profile name");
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
    if (i > 0) options.out_dir = main_out + "/profiles/" + profiles[i];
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
    const int status =
        run_turning("10,20,30", "", data_path("data/scenarios/turning.toml"), main_out + "/turn");
    if (status != 0) return status;
  }
  if (!o.no_plots && !o.no_turn) return run_plot(main_out, "");
  return 0;
}
}  // namespace

Command add_reproduce_command(CLI::App& app) {
  auto o = std::make_shared<ReproduceCommandOptions>();
  o->study.scenario_dir = data_path("data/scenarios");
  o->study.paper_tables = data_path("data/paper/paper_tables.json");
  o->study.out_dir = "results";
  CLI::App* sub = app.add_subcommand(
      "reproduce", "Run the paper's Cases 1-4 x {BC, SMC, BISMC}, the turning test and figures");
  sub->add_option("--out", o->study.out_dir, "Results folder")->capture_default_str();
  sub->add_option("--scenarios", o->study.scenario_dir, "Folder of case1..4.toml")
      ->capture_default_str();
  sub->add_option("--profile-dir", o->study.profile_dir,
                  "Folder of profile files (default: data/profiles beside the scenarios)");
  sub->add_option("--profile", o->profiles,
                  "Comma-separated parameter profiles (data/profiles/); the first is the main one")
      ->capture_default_str();
  sub->add_option("--report", o->report_path,
                  "Where to write the generated reproduction report ('' for none)")
      ->capture_default_str();
  sub->add_flag("--no-plots", o->no_plots, "Skip the figures");
  sub->add_flag("--no-turn", o->no_turn, "Skip the turning test (and so Fig. 8)");
  return {sub, [o] { return reproduce(*o); }};
}

}  // namespace auvsim::cli

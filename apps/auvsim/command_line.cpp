// The command line: every subcommand and its options, bound to the command's options struct
// (command.hpp). The only file that includes CLI11, so the commands compile quickly.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "auvsim/core/error.hpp"
#include "auvsim/core/text.hpp"
#include "command.hpp"

namespace auvsim::cli {

namespace {

/// The options of every command, filled by the parse; the selected command runs on its own.
struct AllOptions {
  RunOptions run;
  TurnOptions turn;
  ManoeuvreOptions manoeuvre;
  ValidateOptions validate;
  ReproduceCommandOptions reproduce;
  CalibrateOptions calibrate;
  PlotOptions plot;
  CampaignRunOptions campaign_run;
  CampaignExportOptions campaign_export;
  CampaignReportOptions campaign_report;
  CampaignRerunOptions campaign_rerun;
  TuneOptions tune;
  TuneReportOptions tune_report;
};

struct CampaignCommands {
  CLI::App* run;
  CLI::App* exporter;
  CLI::App* report;
  CLI::App* rerun;
};

/// `auvsim campaign run|export|report`.
CampaignCommands add_campaign(CLI::App& app, CampaignRunOptions& run, CampaignExportOptions& out,
                              CampaignReportOptions& report, CampaignRerunOptions& rerun) {
  CLI::App* campaign = app.add_subcommand(
      "campaign", "Robustness campaigns: many paired runs over currents and model errors");
  campaign->require_subcommand(1);
  CLI::App* sub = campaign->add_subcommand(
      "run", "Run (or resume) a campaign file into an SQLite store (docs/campaign-format.md)");
  sub->add_option("campaign_file", run.campaign_path, "Campaign TOML file (see data/campaigns/)")
      ->required();
  sub->add_option("--store", run.store_path, "SQLite store to write (resumed if it exists)")
      ->required();
  sub->add_option("--threads", run.threads, "Worker threads (default: every core)");
  sub->add_flag("--new", run.start_new, "Empty an existing store of another campaign first");
  sub->add_flag("--quiet", run.quiet, "No progress output");
  sub->add_flag("--one-at-a-time", run.one_at_a_time,
                "Run one run per thread at a time instead of 8 in lockstep (the same results; "
                "to compare speed)");
  CLI::App* exporter =
      campaign->add_subcommand("export", "Write a store's runs as CSV (sorted by sample, arm)");
  exporter->add_option("store", out.store_path, "SQLite store")->required();
  exporter->add_option("--out", out.out_path, "CSV file (default: standard output)");
  CLI::App* reporter = campaign->add_subcommand(
      "report", "Statistics of a store: per arm, paired between arms, failures, sensitivity");
  reporter->add_option("store", report.store_path, "SQLite store")->required();
  reporter->add_option("--out", report.out_dir,
                       "Folder for report.md, summary.csv, paired.csv (default: the markdown "
                       "to standard output)");
  CLI::App* rerunner = campaign->add_subcommand(
      "rerun", "Rerun one sample of a store's campaign with its full trace (trace.csv, summary)");
  rerunner->add_option("store", rerun.store_path, "SQLite store")->required();
  rerunner->add_option("sample", rerun.sample, "Sample index (0-based, as in the store)")
      ->required();
  rerunner->add_option("--arm", rerun.arm, "Arm name (as in the campaign file)")->required();
  rerunner->add_option("--out", rerun.out_dir, "Output folder")->capture_default_str();
  return {sub, exporter, reporter, rerunner};
}

/// `auvsim tune FILE --store STORE` and `auvsim tune report STORE`.
std::pair<CLI::App*, CLI::App*> add_tune(CLI::App& app, TuneOptions& o, TuneReportOptions& r) {
  CLI::App* tune = app.add_subcommand(
      "tune",
      "Tune gains with NLopt over a campaign's training samples, judged on held-out test "
      "samples (docs/tuning-format.md)");
  tune->add_option("tuning_file", o.tuning_path, "Tuning TOML file (see data/tuning/)");
  tune->add_option("--store", o.store_path, "SQLite store to write (resumed if it exists)");
  tune->add_option("--threads", o.threads, "Worker threads (default: every core)");
  tune->add_flag("--new", o.start_new, "Empty an existing store of another tuning first");
  tune->add_flag("--quiet", o.quiet, "No progress output");
  CLI::App* report = tune->add_subcommand(
      "report",
      "A tuning store's report: variables, training and test objective, paired test "
      "comparison, convergence, best gains");
  report->add_option("store", r.store_path, "SQLite tuning store")->required();
  report->add_option("--out", r.out_dir,
                     "Folder for report.md, evaluations.csv, best-gains.toml, test-comparison.md "
                     "(default: the markdown to standard output)");
  return {tune, report};
}

CLI::App* add_run(CLI::App& app, RunOptions& o) {
  CLI::App* sub =
      app.add_subcommand("run", "Run one scenario file; write trace.csv and summary.json");
  sub->add_option("scenario", o.scenario_path, "Scenario TOML file (see data/scenarios/)")
      ->required();
  sub->add_option("--vehicle", o.vehicle_path,
                  "Vehicle file replacing the scenario's; a 6-DOF one (remus100.toml) becomes the "
                  "plant");
  sub->add_option("--set", o.sets,
                  "Change a setting by name, KEY=VALUE in the files' units (e.g. "
                  "heading.controller=smc, depth.gains.bc.k1=0.25, current.speed_mps=0.3, "
                  "vehicle.hydro.Y_vv=-131 for a 6-DOF plant); repeatable, applied in order")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option("--out", o.out_dir, "Output folder")->capture_default_str();
  return sub;
}

CLI::App* add_turn(CLI::App& app, TurnOptions& o) {
  CLI::App* sub = app.add_subcommand("turn", "Turning test (paper Sec. 4.2, Fig. 8)");
  sub->add_option("--rudder", o.rudder, "Comma-separated rudder angles [deg]")
      ->capture_default_str();
  sub->add_option("--vehicle", o.vehicle_path, "Vehicle TOML file (default: the scenario's)");
  sub->add_option("--scenario", o.scenario_path, "Turning scenario file")->capture_default_str();
  sub->add_option("--out", o.out_dir, "Output folder")->capture_default_str();
  return sub;
}

CLI::App* add_manoeuvre(CLI::App& app, ManoeuvreOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "manoeuvre",
      "Standard manoeuvres of a 6-DOF vehicle: turning circles, zig-zags, spiral, depth change, "
      "straight-line stability (docs/remus100.md)");
  sub->add_option("vehicle", o.vehicle_path, "6-DOF vehicle TOML file")->capture_default_str();
  sub->add_option("--conditions", o.conditions, "reference, realistic or both")
      ->capture_default_str();
  sub->add_option("--rudder", o.rudder, "Turning-circle rudder angles [deg], comma-separated")
      ->capture_default_str();
  sub->add_option("--zigzag", o.zigzag, "Zig-zag angles δ = ψ [deg], comma-separated")
      ->capture_default_str();
  sub->add_option("--step", o.step_s, "RK4 step [s]")->capture_default_str();
  sub->add_option("--set", o.sets,
                  "Change a vehicle parameter, KEY=VALUE with the file's dotted key (e.g. "
                  "hydro.Y_vv=-131, fins.Y_uudr=0); repeatable")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option("--depth-gains", o.depth_gains_path,
                  "Scenario file whose depth gains the manoeuvres holding depth use (e.g. "
                  "data/scenarios/remus100/case1.toml; default: the paper's)");
  sub->add_option("--out", o.out_dir, "Output folder")->capture_default_str();
  return sub;
}

CLI::App* add_validate(CLI::App& app, ValidateOptions& o) {
  CLI::App* sub = app.add_subcommand("validate",
                                     "Check a vehicle, scenario, profile, campaign or tuning file "
                                     "(its kind is read from its tables)");
  sub->add_option("file", o.path, "TOML file")->required();
  return sub;
}

void add_study_options(CLI::App* sub, paper::ReproduceOptions& study) {
  sub->add_option("--out", study.out_dir, "Results folder")->capture_default_str();
  sub->add_option("--scenarios", study.scenario_dir, "Folder of case1..4.toml")
      ->capture_default_str();
  sub->add_option("--profile-dir", study.profile_dir,
                  "Folder of profile files (default: data/profiles beside the scenarios)");
}

CLI::App* add_reproduce(CLI::App& app, ReproduceCommandOptions& o) {
  o.study.scenario_dir = data_path("data/scenarios");
  o.study.paper_tables = data_path("data/paper/paper_tables.json");
  o.study.out_dir = "results";
  CLI::App* sub = app.add_subcommand(
      "reproduce", "Run the paper's Cases 1-4 x {BC, SMC, BISMC}, the turning test and figures");
  add_study_options(sub, o.study);
  sub->add_option("--profile", o.profiles,
                  "Comma-separated parameter profiles (data/profiles/); the first is the main one")
      ->capture_default_str();
  sub->add_option("--report", o.report_path,
                  "Where to write the generated reproduction report ('' for none)")
      ->capture_default_str();
  sub->add_flag("--no-plots", o.no_plots, "Skip the figures");
  sub->add_flag("--no-turn", o.no_turn, "Skip the turning test (and so Fig. 8)");
  return sub;
}

CLI::App* add_calibrate(CLI::App& app, CalibrateOptions& o) {
  o.study.scenario_dir = data_path("data/scenarios");
  o.study.paper_tables = data_path("data/paper/paper_tables.json");
  o.study.out_dir = "results/calibration";
  o.study.profile = "paper-literal";
  CLI::App* sub = app.add_subcommand(
      "calibrate", "Grid search over what the paper leaves out, scored against Tables 4-5");
  sub->add_option("--out", o.study.out_dir, "Folder for calibration.csv")->capture_default_str();
  sub->add_option("--base-profile", o.study.profile, "Profile the grid starts from")
      ->capture_default_str();
  sub->add_option("--prefilter", o.grid.heading_prefilter_s,
                  "Heading reference prefilter time constants [s]")
      ->delimiter(',');
  sub->add_option("--rudder-scale", o.grid.rudder_area_scale, "Rudder area scales [-]")
      ->delimiter(',');
  sub->add_option("--elevator-scale", o.grid.elevator_area_scale, "Elevator area scales [-]")
      ->delimiter(',');
  sub->add_option("--theta-limit", o.grid.theta_limit_deg,
                  "Pitch reference limits of the depth controllers [deg]")
      ->delimiter(',');
  return sub;
}

CLI::App* add_plot(CLI::App& app, PlotOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "plot", "Figures of a reproduce folder, or of run folders (one, or several overlaid)");
  sub->add_option("folders", o.folders,
                  "A folder written by reproduce, or folders written by run --out")
      ->required();
  sub->add_option("--only", o.only, "Comma-separated figure names");
  sub->add_option("--out", o.out,
                  "Figure folder (default: FOLDER/figures; several run folders need it)");
  sub->add_flag("--animate", o.animate, "Run folders: also plan.gif, the plan view as it goes");
  return sub;
}

/// The long option names of a command, for "did you mean" ("--out", "--help", ...).
std::vector<std::string> option_names(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
  }
  return names;
}

/// What was wrong with the command line, in the format of the file errors: "command line:
/// [key 'OPTION': ]what was wrong; what would be valid". `error` is CLI11's verdict; the
/// words it could not place (an unknown command or option) are read back from the parse.
std::string command_line_problem(const CLI::App& app, const CLI::ParseError& error) {
  std::vector<std::string> commands;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    commands.push_back(sub->get_name());
  }
  const std::vector<CLI::App*> parsed = app.get_subcommands();
  const CLI::App* command = parsed.empty() ? nullptr : parsed.back();
  const std::vector<std::string> left_over = app.remaining(true);
  const auto problem = [](const std::string& key, const std::string& what) -> std::string {
    return InputError("command line", 0, key, what).what();  // copied before the error goes
  };
  if (command == nullptr) {
    // No command was recognised: the first word that is not an option is the misspelt one.
    for (const std::string& word : left_over) {
      if (word.empty() || word[0] == '-') continue;
      return problem("", "unknown command '" + word + "'; " + suggestion(word, commands, true));
    }
    if (!left_over.empty()) {
      return problem(
          left_over.front(),
          "unknown option before the command; give a command first (" + join(commands) + ")");
    }
    return problem("",
                   "give a command: " + join(commands) + " ('auvsim --help' says what each does)");
  }
  // A command with commands of its own (campaign run|export): descend to the one given.
  std::string command_name = command->get_name();
  while (!command->get_subcommands().empty()) {
    command = command->get_subcommands().back();
    command_name += " " + command->get_name();
  }
  const std::vector<const CLI::App*> children =
      command->get_subcommands([](const CLI::App*) { return true; });
  if (!children.empty()) {
    std::vector<std::string> names;
    for (const CLI::App* child : children) names.push_back(child->get_name());
    // A command with options of its own as well as commands (tune FILE --store S | tune
    // report): an unknown option is that, not an unknown command.
    const std::vector<std::string> own = option_names(*command);
    for (const std::string& word : left_over) {
      if (own.size() <= 1 || word.size() < 2 || word[0] != '-') continue;
      const std::string name = word.substr(0, word.find('='));
      return problem(
          name, "unknown option of 'auvsim " + command_name + "'; " + suggestion(name, own, true));
    }
    for (const std::string& word : left_over) {
      if (word.empty() || word[0] == '-') continue;
      return problem("", "unknown command '" + word + "' of 'auvsim " + command_name + "'; " +
                             suggestion(word, names, true));
    }
    return problem("", "give a command of 'auvsim " + command_name + "': " + join(names) +
                           " ('auvsim " + command_name + " --help' says what each does)");
  }
  const std::string usage = "'auvsim " + command_name + " --help' lists its arguments";
  for (const std::string& word : left_over) {
    if (word.size() < 2 || word[0] != '-') continue;
    const std::string name = word.substr(0, word.find('='));
    return problem(name, "unknown option of 'auvsim " + command_name + "'; " +
                             suggestion(name, option_names(*command), true));
  }
  if (!left_over.empty()) {
    return problem("", "unexpected argument '" + left_over.front() + "' for 'auvsim " +
                           command_name + "'; " + usage);
  }
  return problem("", std::string(error.what()) + "; " + usage);
}

}  // namespace

CommandLine parse_command_line(int argc, char** argv) {
  auto options = std::make_shared<AllOptions>();
  CLI::App app{
      "auvsim: simulate and control underactuated AUVs in ocean currents.\n"
      "Units: SI; angles in files and on the command line in degrees; NED frame (z down)."};
  app.set_version_flag("--version", std::string("auvsim ") + AUVSIM_VERSION);
  app.require_subcommand(1);
  AllOptions& o = *options;
  std::vector<std::pair<CLI::App*, std::function<int()>>> commands = {
      {add_run(app, o.run), [options] { return run_command(options->run); }},
      {add_turn(app, o.turn), [options] { return turn_command(options->turn); }},
      {add_manoeuvre(app, o.manoeuvre),
       [options] { return manoeuvre_command(options->manoeuvre); }},
      {add_validate(app, o.validate), [options] { return validate_command(options->validate); }},
      {add_reproduce(app, o.reproduce),
       [options] { return reproduce_command(options->reproduce); }},
      {add_calibrate(app, o.calibrate),
       [options] { return calibrate_command(options->calibrate); }},
      {add_plot(app, o.plot), [options] { return plot_command(options->plot); }},
  };
  const CampaignCommands campaign =
      add_campaign(app, o.campaign_run, o.campaign_export, o.campaign_report, o.campaign_rerun);
  commands.emplace_back(campaign.run,
                        [options] { return campaign_run_command(options->campaign_run); });
  commands.emplace_back(campaign.exporter,
                        [options] { return campaign_export_command(options->campaign_export); });
  commands.emplace_back(campaign.report,
                        [options] { return campaign_report_command(options->campaign_report); });
  commands.emplace_back(campaign.rerun,
                        [options] { return campaign_rerun_command(options->campaign_rerun); });
  // `tune report` before `tune`: both are parsed when the report is asked for.
  const auto [tune, tune_report] = add_tune(app, o.tune, o.tune_report);
  commands.emplace_back(tune_report,
                        [options] { return tune_report_command(options->tune_report); });
  commands.emplace_back(tune, [options] {
    if (options->tune.tuning_path.empty()) {
      throw InputError("command line", 0, "tuning_file",
                       "missing: give a tuning file (auvsim tune FILE --store STORE) or a "
                       "command of 'auvsim tune': report");
    }
    return tune_command(options->tune);
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help and --version are "errors" that CLI11 answers itself, with status 0.
    if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
      return {nullptr, app.exit(error), ""};
    }
    return {nullptr, kExitInput, command_line_problem(app, error)};
  }
  for (const auto& [sub, run] : commands) {
    if (*sub) return {run, 0, ""};
  }
  return {nullptr, kExitInput, "command line: give a command"};
}

}  // namespace auvsim::cli

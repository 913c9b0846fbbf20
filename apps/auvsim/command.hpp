// What the commands of the auvsim program share: each command's options and entry point (one
// file per command), the command line that fills them (command_line.cpp, the only file that
// sees CLI11), exit codes, where the shipped data lives, checks of output destinations, and
// ending cleanly on a signal.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "auvsim/paper/calibration.hpp"
#include "auvsim/paper/study.hpp"

namespace auvsim::cli {

/// Exit status: 0 success, 1 anything else, 2 bad input, 3 a run that diverged.
inline constexpr int kExitInput = 2;
inline constexpr int kExitSimulation = 3;

/// The exit status and the message of an error that ends a command: bad input (InputError,
/// InvalidParameterError) 2, a run that left its physical bounds (SimulationError) 3, any other
/// 1. main and every MPI rank report errors through it, so both exit alike.
struct ErrorReport {
  int status = 1;
  std::string message;
};
ErrorReport report_of(const std::exception& error);

/// A shipped file: from the working directory (a checkout) if there, else from the source
/// tree the binary was built from.
std::string data_path(const std::string& relative);

struct RunOptions {
  std::string scenario_path;
  std::string vehicle_path;       ///< "": the scenario's; a 6-DOF file runs the 6-DOF plant
  std::vector<std::string> sets;  ///< KEY=VALUE changes ("heading.controller=smc")
  std::string out_dir = "results/run";
};
int run_command(const RunOptions& options);  // run.cpp

struct TurnOptions {
  std::string rudder = "10,20,30";  ///< comma-separated angles [deg]
  std::string vehicle_path;         ///< "" = the scenario's vehicle
  std::string scenario_path = data_path("data/scenarios/turning.toml");
  std::string out_dir = "results/turn";
};
int turn_command(const TurnOptions& options);  // turn.cpp

/// A comma-separated list of distinct non-zero angles within ±90° [deg] given to `option`;
/// throws InputError naming the option (turn.cpp), also for an angle listed twice.
std::vector<double> parse_angle_list(const std::string& text, const std::string& option);

/// One --set argument, KEY=VALUE, split: `value` is the number VALUE is, or empty where VALUE is
/// not a finite number (a choice's name). Throws InputError naming `option` where the argument
/// has no '=', an empty key or an empty value; `example` goes into that message.
struct KeyValueArgument {
  std::string key;
  std::string text;
  std::optional<double> value;
};
KeyValueArgument parse_key_value(const std::string& argument, const std::string& option,
                                 const std::string& example);

struct ManoeuvreOptions {
  std::string vehicle_path = data_path("data/vehicles/remus100.toml");
  std::string conditions = "both";  ///< reference, realistic or both
  std::string rudder = "10,20";     ///< turning circles [deg]
  std::string zigzag = "10,20";     ///< horizontal zig-zags δ/ψ [deg]
  double step_s = 0.01;
  std::vector<std::string> sets;  ///< KEY=VALUE changes to the vehicle ("hydro.Y_vv=-131")
  /// A scenario file whose [depth.gains.*] the depth-holding manoeuvres use ("": the paper's)
  std::string depth_gains_path;
  std::string out_dir = "results/manoeuvres";
};
int manoeuvre_command(const ManoeuvreOptions& options);  // manoeuvre.cpp

struct ValidateOptions {
  std::string path;
};
int validate_command(const ValidateOptions& options);  // validate.cpp

struct ReproduceCommandOptions {
  paper::ReproduceOptions study;
  std::string profiles = "paper-literal,calibrated";
  std::string report_path = "docs/reproduction.md";
  bool no_plots = false;
  bool no_turn = false;
};
int reproduce_command(const ReproduceCommandOptions& options);  // reproduce.cpp

struct CalibrateOptions {
  paper::ReproduceOptions study;
  paper::CalibrationGrid grid;
};
int calibrate_command(CalibrateOptions options);  // calibrate.cpp

struct CampaignRunOptions {
  std::string campaign_path;
  std::string store_path;
  unsigned threads = 0;  ///< 0: every core
  bool start_new = false;
  bool quiet = false;
  bool one_at_a_time = false;  ///< --one-at-a-time: no lockstep blocks (for comparison)
};
int campaign_run_command(const CampaignRunOptions& options);  // campaign.cpp

/// How an MPI command (campaign run, tune under mpirun) ends after `error` on rank `rank`: the
/// message printed once (by rank 0, or by the rank that failed after every rank had read its
/// file; a rank that failed to read it waits quietly for rank 0's report), then every rank
/// ends with the error's exit status (MPI_Abort). campaign.cpp.
[[noreturn]] void end_mpi_command(const std::exception& error, int rank, bool loaded);

struct CampaignExportOptions {
  std::string store_path;
  std::string out_path;  ///< CSV file; "" or "-": standard output
};
int campaign_export_command(const CampaignExportOptions& options);  // campaign.cpp

struct CampaignReportOptions {
  std::string store_path;
  std::string out_dir;  ///< "": the markdown to standard output
};
int campaign_report_command(const CampaignReportOptions& options);  // campaign.cpp

struct CampaignRerunOptions {
  std::string store_path;
  std::uint64_t sample = 0;
  std::string arm;
  std::string out_dir = "results/rerun";
};
int campaign_rerun_command(const CampaignRerunOptions& options);  // campaign.cpp

struct TuneOptions {
  std::string tuning_path;
  std::string store_path;
  unsigned threads = 0;  ///< 0: every core
  bool start_new = false;
  bool quiet = false;
};
int tune_command(const TuneOptions& options);  // tune.cpp

struct TuneReportOptions {
  std::string store_path;
  std::string out_dir;  ///< "": the markdown to standard output
};
int tune_report_command(const TuneReportOptions& options);  // tune.cpp

struct PlotOptions {
  /// A reproduce folder (its figures by tools/auvsim_plot.py), or run folders (auvsim run
  /// --out; one or several overlaid by tools/auvsim_run_plot.py).
  std::vector<std::string> folders;
  std::string only;  ///< comma-separated figure names, "" = all
  std::string out;   ///< figure folder; "" = the tool's default
  bool animate = false;
};
int plot_command(const PlotOptions& options);  // plot.cpp

/// The command line, parsed: the command to run, or the exit status to stop with (help or
/// version, already printed; or a bad command line, with `error` to print).
struct CommandLine {
  std::function<int()> run;
  int exit_status = 0;
  std::string error;  ///< "command line: ...; did you mean ...", as file errors are written
};
CommandLine parse_command_line(int argc, char** argv);  // command_line.cpp

/// Prints a progress line and flushes, so long commands show their progress as it happens.
void print_line(const std::string& line);

/// Makes SIGINT, SIGTERM, SIGHUP and SIGQUIT end the program cleanly: they are blocked here,
/// and so in every thread started after (call it first in main), and one thread waits for
/// them. On a signal it waits for the files being written to be in place, removes every
/// temporary file (stop_output_writes), stops the child process if one runs (with SIGINT), prints
/// "interrupted by SIGTERM" and exits with 128 + the signal number (130 for SIGINT, 143 for
/// SIGTERM). A signal the program was started with ignored (nohup) stays ignored.
void handle_interruptions();

/// For a command that can stop cleanly on its own (a campaign: the runs in flight finish and
/// are stored): the first SIGINT/SIGTERM/SIGHUP/SIGQUIT only sets graceful_stop_requested(),
/// which the command polls; a second signal ends the program as handle_interruptions says.
void enable_graceful_stop();
/// From now on a signal ends the program at once and without a message (an MPI rank waiting
/// for rank 0, which reports the error, to end every rank).
void end_quietly_on_signal();
/// The signal number of a graceful stop request, 0 if none came.
int graceful_stop_requested();
/// "SIGINT", "SIGTERM", ... for messages.
std::string signal_text(int signal);

/// The child process an interruption is passed on to (the figure tool); 0 for none.
void set_child_process(pid_t child);

/// Returns at once unless an interruption is being handled, and then never: main calls it
/// before it prints an error or exits, so a command cut short by a signal (its child killed,
/// its writes refused) ends with the interruption's message and status, not its own.
void wait_if_interrupted();

/// Refuses, before anything runs, an output folder given by `option` that cannot receive the
/// files `names` (output_folder_problem): throws InputError("command line", option, ...).
void check_output_folder(const std::string& option, const std::string& directory,
                         const std::vector<std::string>& names = {});
/// The same for an output file.
void check_output_file(const std::string& option, const std::string& path);

}  // namespace auvsim::cli

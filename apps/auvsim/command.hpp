// What the commands of the auvsim program share: each command's options and entry point (one
// file per command), the command line that fills them (command_line.cpp, the only file that
// sees CLI11), exit codes, where the shipped data lives, checks of output destinations, and
// holding off signals while outputs are written.
#pragma once

#include <signal.h>

#include <functional>
#include <string>
#include <vector>

#include "auvsim/paper/calibration.hpp"
#include "auvsim/paper/study.hpp"

namespace auvsim::cli {

/// Exit status: 0 success, 1 anything else, 2 bad input, 3 a run that diverged.
inline constexpr int kExitInput = 2;
inline constexpr int kExitSimulation = 3;

/// A shipped file: from the working directory (a checkout) if there, else from the source
/// tree the binary was built from.
std::string data_path(const std::string& relative);

struct RunOptions {
  std::string scenario_path;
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

struct PlotOptions {
  std::string results_dir;
  std::string only;  ///< comma-separated figure names, "" = all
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

/// Refuses, before anything runs, an output folder given by `option` that cannot receive the
/// files `names` (output_folder_problem): throws InputError("command line", option, ...).
void check_output_folder(const std::string& option, const std::string& directory,
                         const std::vector<std::string>& names = {});
/// The same for an output file.
void check_output_file(const std::string& option, const std::string& path);

/// Holds off SIGINT, SIGTERM, SIGHUP and SIGQUIT while outputs are written, so an interrupted
/// command leaves neither a `.partial` file nor a trace without its summary; a signal that
/// arrives meanwhile takes effect as soon as the files are in place.
class DeferSignals {
 public:
  DeferSignals();
  ~DeferSignals();
  DeferSignals(const DeferSignals&) = delete;
  DeferSignals& operator=(const DeferSignals&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace auvsim::cli

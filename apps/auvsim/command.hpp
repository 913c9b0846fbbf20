// What the commands of the auvsim program share: how each registers itself, exit codes,
// where the shipped data lives, and holding off signals while outputs are written.
#pragma once

#include <signal.h>

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace auvsim::cli {

/// Exit status: 0 success, 1 anything else, 2 bad input, 3 a run that diverged.
inline constexpr int kExitInput = 2;
inline constexpr int kExitSimulation = 3;

/// A registered subcommand and what runs when the command line selects it.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_run_command(CLI::App& app);
Command add_turn_command(CLI::App& app);
Command add_validate_command(CLI::App& app);
Command add_reproduce_command(CLI::App& app);
Command add_calibrate_command(CLI::App& app);
Command add_plot_command(CLI::App& app);

/// The turning test at the given angles (also run by reproduce). Returns the exit status.
int run_turning(const std::string& rudder_list, const std::string& vehicle_path,
                const std::string& scenario_path, const std::string& out_dir);
/// The figure tool on a results folder. Returns its exit status.
int run_plot(const std::string& results_dir, const std::string& only);

/// A shipped file: from the working directory (a checkout) if there, else from the source
/// tree the binary was built from.
std::string data_path(const std::string& relative);

/// Prints a progress line and flushes, so long commands show their progress as it happens.
void print_line(const std::string& line);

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

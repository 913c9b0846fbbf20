// auvsim: the command line. main only wires the commands (one file each) and maps errors to
// exit codes: 0 success, 1 other failure, 2 bad input (file, key, value), 3 a run that
// diverged or left the physical bounds.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <vector>

#include "auvsim/core/error.hpp"
#include "auvsim/core/parameters.hpp"
#include "command.hpp"

int main(int argc, char** argv) {
  using namespace auvsim;
  CLI::App app{
      "auvsim: simulate and control underactuated AUVs in ocean currents.\n"
      "Units: SI; angles in files and on the command line in degrees; NED frame (z down)."};
  app.set_version_flag("--version", std::string("auvsim ") + AUVSIM_VERSION);
  app.require_subcommand(1);
  const std::vector<cli::Command> commands{
      cli::add_run_command(app),       cli::add_turn_command(app),
      cli::add_validate_command(app),  cli::add_reproduce_command(app),
      cli::add_calibrate_command(app), cli::add_plot_command(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : cli::kExitInput;
  }

  try {
    for (const cli::Command& command : commands) {
      if (*command.app) return command.run();
    }
  } catch (const InputError& error) {
    fmt::print(stderr, "error: {}\n", error.what());
    return cli::kExitInput;
  } catch (const InvalidParameterError& error) {
    fmt::print(stderr, "error: {}\n", error.what());
    return cli::kExitInput;
  } catch (const SimulationError& error) {
    fmt::print(stderr, "error: simulation stopped {}\n", error.what());
    return cli::kExitSimulation;
  } catch (const std::exception& error) {
    fmt::print(stderr, "error: {}\n", error.what());
    return 1;
  }
  return 0;
}

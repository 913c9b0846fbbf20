// auvsim: the command line. main only parses (command_line.cpp), runs the selected command
// (one file each) and maps errors to exit codes: 0 success, 1 other failure, 2 bad input
// (file, key, value), 3 a run that diverged or left the physical bounds.
#include <fmt/format.h>

#include "auvsim/core/error.hpp"
#include "auvsim/core/parameters.hpp"
#include "command.hpp"

int main(int argc, char** argv) {
  using namespace auvsim;
  cli::handle_interruptions();  // before any other thread starts
  const cli::CommandLine command_line = cli::parse_command_line(argc, argv);
  if (!command_line.run) {
    if (!command_line.error.empty()) fmt::print(stderr, "error: {}\n", command_line.error);
    return command_line.exit_status;
  }
  try {
    return command_line.run();
  } catch (const InputError& error) {
    fmt::print(stderr, "error: {}\n", error.what());
    return cli::kExitInput;
  } catch (const InvalidParameterError& error) {
    fmt::print(stderr, "error: {}\n", error.what());
    return cli::kExitInput;
  } catch (const SimulationError& error) {
    fmt::print(stderr, "error: {}simulation stopped {}\n",
               error.file().empty() ? "" : error.file() + ": ", error.situation());
    return cli::kExitSimulation;
  } catch (const std::exception& error) {
    fmt::print(stderr, "error: {}\n", error.what());
    return 1;
  }
}

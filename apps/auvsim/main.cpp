// auvsim: the command line. main only parses (command_line.cpp), runs the selected command
// (one file each) and maps errors to exit codes: 0 success, 1 other failure, 2 bad input
// (file, key, value), 3 a run that diverged or left the physical bounds; 128 + N when signal N
// interrupted it (command.cpp).
#include <fmt/format.h>

#include <string>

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
  int status = 0;
  std::string message;
  try {
    status = command_line.run();
  } catch (const std::exception& error) {
    const cli::ErrorReport report = cli::report_of(error);
    status = report.status;
    message = report.message;
  }
  cli::wait_if_interrupted();
  if (!message.empty()) fmt::print(stderr, "error: {}\n", message);
  return status;
}

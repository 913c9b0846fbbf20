#include "command.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "auvsim/core/error.hpp"
#include "auvsim/io/outputs.hpp"

namespace auvsim::cli {

std::string data_path(const std::string& relative) {
  namespace fs = std::filesystem;
  if (fs::exists(relative)) return relative;
  return (fs::path(AUVSIM_SOURCE_DIR) / relative).string();
}

void print_line(const std::string& line) {
  fmt::print("{}\n", line);
  std::fflush(stdout);
}

DeferSignals::DeferSignals() {
  sigset_t set;
  sigemptyset(&set);
  for (int signal : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&set, signal);
  pthread_sigmask(SIG_BLOCK, &set, &previous_);
}

DeferSignals::~DeferSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

void check_output_folder(const std::string& option, const std::string& directory,
                         const std::vector<std::string>& names) {
  const std::string problem = output_folder_problem(directory, names);
  if (!problem.empty()) throw InputError("command line", 0, option, problem);
}

void check_output_file(const std::string& option, const std::string& path) {
  const std::string problem = output_file_problem(path);
  if (!problem.empty()) throw InputError("command line", 0, option, problem);
}

}  // namespace auvsim::cli

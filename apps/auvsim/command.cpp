#include "command.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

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

}  // namespace auvsim::cli

#include "command.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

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

namespace {

std::atomic<pid_t> child_process{0};

const char* signal_name(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "SIGQUIT";
  }
}

[[noreturn]] void end_on(int signal) {
  stop_output_writes();
  if (const pid_t child = child_process.load(); child > 0) {
    kill(child, signal);
    waitpid(child, nullptr, 0);
  }
  std::fflush(stdout);
  std::fprintf(stderr,
               "error: interrupted by %s; every output file written is complete, the rest were "
               "not written\n",
               signal_name(signal));
  std::fflush(stderr);
  std::_Exit(128 + signal);
}

}  // namespace

void handle_interruptions() {
  sigset_t set;
  sigemptyset(&set);
  for (int signal : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
    struct sigaction current {};
    if (sigaction(signal, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
    sigaddset(&set, signal);
  }
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    int signal = 0;
    while (sigwait(&set, &signal) != 0) {
    }
    end_on(signal);
  }).detach();
}

void set_child_process(pid_t child) { child_process.store(child); }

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

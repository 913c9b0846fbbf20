#include "command.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "auvsim/core/error.hpp"
#include "auvsim/core/parameters.hpp"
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
std::atomic<bool> interruption_started{false};
std::atomic<bool> graceful_stop_enabled{false};
std::atomic<int> graceful_stop_signal{0};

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

/// Set by end_quietly_on_signal: the interruption's message is another process's to give.
std::atomic<bool> quiet_interruption{false};

[[noreturn]] void end_on(int signal) {
  interruption_started = true;  // from now on main leaves the ending to this thread
  stop_output_writes();
  if (const pid_t child = child_process.load(); child > 0) {
    // SIGINT whatever the signal: the figure tool (Python) turns it into KeyboardInterrupt
    // and removes its temporary files; killed outright it would leave them. It gets 10 s.
    kill(child, SIGINT);
    for (int k = 0; k < 1000 && waitpid(child, nullptr, WNOHANG) == 0; ++k) usleep(10'000);
    if (waitpid(child, nullptr, WNOHANG) == 0) kill(child, SIGKILL);
  }
  std::fflush(stdout);
  if (!quiet_interruption) {
    std::fprintf(stderr,
                 "error: interrupted by %s; every output file written is complete, the rest were "
                 "not written\n",
                 signal_name(signal));
    std::fflush(stderr);
  }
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
    for (;;) {
      int signal = 0;
      while (sigwait(&set, &signal) != 0) {
      }
      // A command that stops gracefully gets the first signal as a request; a second one ends
      // the program at once.
      if (graceful_stop_enabled && graceful_stop_signal == 0) {
        graceful_stop_signal = signal;
        continue;
      }
      end_on(signal);
    }
  }).detach();
}

void set_child_process(pid_t child) { child_process.store(child); }

void enable_graceful_stop() { graceful_stop_enabled = true; }

void end_quietly_on_signal() {
  quiet_interruption = true;
  graceful_stop_enabled = false;
}

int graceful_stop_requested() { return graceful_stop_signal.load(); }

std::string signal_text(int signal) { return signal_name(signal); }

void wait_if_interrupted() {
  // The signal thread exits the process; this thread must neither exit first (with the
  // status of a command cut short) nor print what the interruption caused.
  while (interruption_started) std::this_thread::sleep_for(std::chrono::hours(1));
}

void check_output_folder(const std::string& option, const std::string& directory,
                         const std::vector<std::string>& names) {
  const std::string problem = output_folder_problem(directory, names);
  if (!problem.empty()) throw InputError("command line", 0, option, problem);
}

ErrorReport report_of(const std::exception& error) {
  if (dynamic_cast<const InputError*>(&error) ||
      dynamic_cast<const InvalidParameterError*>(&error)) {
    return {kExitInput, error.what()};
  }
  if (const auto* simulation = dynamic_cast<const SimulationError*>(&error)) {
    return {kExitSimulation, (simulation->file().empty() ? "" : simulation->file() + ": ") +
                                 "simulation stopped " + simulation->situation()};
  }
  return {1, error.what()};
}

void check_output_file(const std::string& option, const std::string& path) {
  const std::string problem = output_file_problem(path);
  if (!problem.empty()) throw InputError("command line", 0, option, problem);
}

KeyValueArgument parse_key_value(const std::string& argument, const std::string& option,
                                 const std::string& example) {
  const std::size_t equals = argument.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == argument.size()) {
    throw InputError("command line", 0, option,
                     "'" + argument + "' is not KEY=VALUE, e.g. " + example);
  }
  KeyValueArgument result{argument.substr(0, equals), argument.substr(equals + 1), std::nullopt};
  try {
    std::size_t used = 0;
    const double value = std::stod(result.text, &used);
    if (used == result.text.size() && std::isfinite(value)) result.value = value;
  } catch (const std::exception&) {
    // Not a number: a choice's name, or a mistake the caller names.
  }
  return result;
}

}  // namespace auvsim::cli

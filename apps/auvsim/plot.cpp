// auvsim plot RESULTS: the figures, drawn by tools/auvsim_plot.py with Debian's Python.
#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <vector>

#include "command.hpp"

extern char** environ;

namespace auvsim::cli {

namespace {
/// Debian's interpreter, where python3-numpy and python3-matplotlib are installed (another
/// python3 may come first on PATH).
constexpr const char* kPython = "/usr/bin/python3";

}  // namespace

int plot_command(const PlotOptions& o) {
  const std::string& results_dir = o.results_dir;
  const std::string& only = o.only;
  const std::string script = data_path("tools/auvsim_plot.py");
  std::vector<std::string> args{kPython, script, results_dir};
  if (!only.empty()) {
    args.emplace_back("--only");
    args.push_back(only);
  }
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  std::fflush(stdout);  // keep our lines ahead of the child's
  pid_t child = 0;
  if (posix_spawn(&child, kPython, nullptr, nullptr, argv.data(), environ) != 0) {
    std::fprintf(stderr, "error: cannot start %s (install python3-matplotlib)\n", kPython);
    return 1;
  }
  int status = 0;
  if (waitpid(child, &status, 0) < 0) return 1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace auvsim::cli

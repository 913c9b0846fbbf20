// auvsim plot RESULTS: the figures, drawn by tools/auvsim_plot.py with Debian's Python.
#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "command.hpp"

extern char** environ;

namespace auvsim::cli {

namespace {
/// Debian's interpreter, where python3-numpy and python3-matplotlib are installed (another
/// python3 may come first on PATH).
constexpr const char* kPython = "/usr/bin/python3";

struct PlotOptions {
  std::string results_dir;
  std::string only;
};
}  // namespace

int run_plot(const std::string& results_dir, const std::string& only) {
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

Command add_plot_command(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* sub = app.add_subcommand("plot", "Regenerate the figures from a results folder");
  sub->add_option("results", o->results_dir, "Results folder written by reproduce")->required();
  sub->add_option("--only", o->only, "Comma-separated figure names");
  return {sub, [o] { return run_plot(o->results_dir, o->only); }};
}

}  // namespace auvsim::cli

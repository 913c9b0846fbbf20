// auvsim plot RESULTS: the figures, drawn by tools/auvsim_plot.py with Debian's Python.
#include <spawn.h>
#include <sys/wait.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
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
  // A reproduce folder has runs/caseN/…; anything else is drawn as run folders.
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool reproduction =
      o.folders.size() == 1 && fs::is_directory(fs::path(o.folders[0]) / "runs", ec);
  std::vector<std::string> args{kPython};
  if (reproduction) {
    args.push_back(data_path("tools/auvsim_plot.py"));
    args.push_back(o.folders[0]);
    if (o.animate) {
      std::fprintf(
          stderr,
          "error: --animate draws run folders (auvsim run --out), not a reproduce folder\n");
      return 2;
    }
  } else {
    args.push_back(data_path("tools/auvsim_run_plot.py"));
    args.insert(args.end(), o.folders.begin(), o.folders.end());
    if (o.animate) args.emplace_back("--animate");
  }
  if (!o.only.empty()) {
    args.emplace_back("--only");
    args.push_back(o.only);
  }
  if (!o.out.empty()) {
    args.emplace_back("--out");
    args.push_back(o.out);
  }
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  std::fflush(stdout);  // keep our lines ahead of the child's
  // The child starts with no signal blocked (ours are, for handle_interruptions) and with
  // SIGINT at its default even where we were started with it ignored (a background job), so
  // that Python turns the SIGINT an interruption of this program passes on into
  // KeyboardInterrupt and removes its temporary files.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  sigset_t interrupt;
  sigemptyset(&interrupt);
  sigaddset(&interrupt, SIGINT);
  posix_spawnattr_setsigdefault(&attributes, &interrupt);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t child = 0;
  const int spawned = posix_spawn(&child, kPython, nullptr, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) {
    std::fprintf(stderr, "error: cannot start %s: %s (install python3-matplotlib)\n", kPython,
                 std::strerror(spawned));
    return 1;
  }
  set_child_process(child);
  int status = 0;
  const pid_t waited = waitpid(child, &status, 0);
  set_child_process(0);
  if (waited < 0) return 1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace auvsim::cli

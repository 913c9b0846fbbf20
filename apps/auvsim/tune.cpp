// auvsim tune FILE --store STORE | tune report STORE: gains tuned by NLopt over a campaign's
// training samples, judged on its test samples (campaign/include/auvsim/campaign/tuning.hpp).
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <thread>

#include "auvsim/campaign/tuning.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/io/outputs.hpp"
#include "command.hpp"
#include "mpi_runner.hpp"

namespace auvsim::cli {

namespace {

/// Progress: evaluations of the budget, the best J so far, the ETA; one line in place on a
/// terminal, a line every few seconds otherwise, nothing with --quiet.
class TuningProgressLine {
 public:
  explicit TuningProgressLine(bool quiet) : quiet_(quiet), terminal_(isatty(STDERR_FILENO) == 1) {}

  void show(const campaign::TuningProgress& p) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!p.replayed) {
      run_s_ += p.wall_s;
      ++run_;
    } else {
      ++replayed_;
    }
    const bool last = p.evaluation + 1 >= p.budget;
    const double since = std::chrono::duration<double>(now - last_shown_).count();
    if (!last && since < (terminal_ ? 0.2 : 5.0)) return;
    last_shown_ = now;
    const double per = run_ > 0 ? run_s_ / static_cast<double>(run_) : 0;
    const std::uint64_t left = p.budget > p.evaluation + 1 ? p.budget - p.evaluation - 1 : 0;
    const std::string line = fmt::format(
        "evaluation {} of at most {} ({}{}): J {:.6g}, best {:.6g}, {:.2f} s each, ETA at most "
        "{:.0f} s",
        p.evaluation + 1, p.budget, to_string(p.phase), p.replayed ? ", from the store" : "",
        p.objective, p.best_objective, per, per * static_cast<double>(left));
    if (terminal_) {
      fmt::print(stderr, "\r{}   ", line);
    } else {
      fmt::print(stderr, "{}\n", line);
    }
    std::fflush(stderr);
    shown_ = true;
  }
  void end() {
    if (terminal_ && shown_ && !quiet_) fmt::print(stderr, "\n");
  }
  std::uint64_t replayed() const { return replayed_; }

 private:
  bool quiet_;
  bool terminal_;
  bool shown_ = false;
  double run_s_ = 0;
  std::uint64_t run_ = 0, replayed_ = 0;
  std::chrono::steady_clock::time_point last_shown_{};
};

/// A line on standard error: standard output carries only the best gains, for `> best.toml`.
void note(const std::string& line) {
  fmt::print(stderr, "{}\n", line);
  std::fflush(stderr);
}

std::string values_text(const campaign::TuningSpec& spec, const std::vector<double>& x) {
  std::string out;
  for (std::size_t k = 0; k < x.size(); ++k) {
    out += fmt::format("{}{} = {:.6g}", k ? ", " : "", spec.variables[k].key, x[k]);
  }
  return out;
}

}  // namespace

/// What the threaded and the MPI tuning share: the header line, the progress, the tuning with
/// `run_samples` (empty: the threads'), the summary and the best gains. Returns the status.
int run_tuning(const TuneOptions& o, const campaign::TuningSpec& spec, unsigned threads,
               const std::string& workers,
               std::function<std::vector<campaign::RunRecord>(const campaign::TuningSpec&,
                                                              const campaign::CampaignSpec&,
                                                              const std::vector<double>&, unsigned)>
                   run_samples,
               std::function<bool()> stop_requested) {
  if (!o.quiet) {
    note(fmt::format(
        "tuning '{}': {} variables, {} on {} training samples (budget {} evaluations{}), then "
        "{} test samples; {}",
        spec.name, spec.variables.size(), spec.optimiser.algorithm, spec.training.samples,
        spec.optimiser.evaluations,
        spec.optimiser.polish.empty()
            ? std::string()
            : fmt::format(" + {} of {}", spec.optimiser.polish_evaluations, spec.optimiser.polish),
        spec.test.samples, workers));
  }
  TuningProgressLine progress(o.quiet);
  campaign::TuneOptions options;
  options.threads = threads;
  options.start_new = o.start_new;
  options.version = AUVSIM_VERSION;
  options.progress = [&](const campaign::TuningProgress& p) { progress.show(p); };
  options.stop_requested = std::move(stop_requested);
  options.run_samples = std::move(run_samples);
  const auto began = std::chrono::steady_clock::now();
  const campaign::TuningResult result = campaign::tune(spec, o.store_path, options);
  progress.end();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  if (!result.finished) {
    const int signal = graceful_stop_requested();
    if (signal == 0) {
      fmt::print(stderr,
                 "error: stopped because mpirun ended: {} evaluations stored; the same command "
                 "resumes the tuning\n",
                 result.evaluations.size());
      return 1;
    }
    fmt::print(stderr,
               "error: interrupted by {}: {} evaluations stored; the same command resumes the "
               "tuning where it stopped\n",
               signal_text(signal), result.evaluations.size());
    return 128 + signal;
  }
  const auto& evaluations = result.evaluations;
  const campaign::TuningEvaluation& best = evaluations.at(result.best);
  const campaign::TuningEvaluation& start = evaluations.at(result.start_train);
  if (!o.quiet) {
    note(fmt::format("{} evaluations ({} from the store) in {:.1f} s; NLopt: {}{}",
                     evaluations.size(), result.replayed, wall, result.stop_reason,
                     result.polish_stop_reason.empty() ? std::string()
                                                       : ", polish: " + result.polish_stop_reason));
    note(fmt::format("start: {}", values_text(spec, start.x)));
    note(fmt::format("best:  {}", values_text(spec, best.x)));
    note(
        fmt::format("J on training: start {:.6g}, best {:.6g}; on test: start {:.6g}, "
                    "best {:.6g}",
                    start.objective, best.objective, evaluations.at(*result.start_test).objective,
                    evaluations.at(*result.best_test).objective));
    note("the best gains, on standard output (auvsim tune report " + o.store_path +
         " --out DIR writes them with the report):");
  }
  const std::string fragment = campaign::best_gains_toml(spec, best.x);
  std::fwrite(fragment.data(), 1, fragment.size(), stdout);
  return 0;
}

/// `auvsim-mpi tune` under mpirun -n K (K ≥ 2): rank 0 tunes and writes the store, every
/// evaluation's runs spread over the other ranks; an error on any rank ends all (MPI_Abort).
int tune_mpi(const TuneOptions& o) {
  campaign::MpiSession mpi;
  bool loaded = false;
  try {
    const campaign::TuningSpec spec = campaign::load_tuning(o.tuning_path);
    loaded = true;
    enable_graceful_stop();
    if (mpi.rank() != 0) {
      campaign::serve_tuning_mpi(spec);
      return 0;
    }
    // After `kill -9` of mpirun the ranks are orphaned (their parent changes): rank 0 then
    // stops after the evaluation in flight, as on a signal, and releases the others.
    const pid_t parent = getppid();
    const auto stop = [parent] { return graceful_stop_requested() != 0 || getppid() != parent; };
    const int status = run_tuning(
        o, spec, 1, fmt::format("{} MPI ranks ({} computing)", mpi.size(), mpi.size() - 1),
        campaign::tuning_runs_mpi(), stop);
    campaign::end_tuning_mpi();
    return status;
  } catch (const std::exception& error) {
    end_mpi_command(error, mpi.rank(), loaded);
  }
}

int tune_command(const TuneOptions& o) {
  if (o.store_path.empty()) {
    throw InputError("command line", 0, "--store",
                     "missing: name the tuning's store, e.g. --store results/tuning.sqlite (its "
                     "folder is made if missing; the same command resumes it)");
  }
  if (o.threads > campaign::kMaxCampaignThreads) {
    throw InputError("command line", 0, "--threads",
                     "must be at most " + std::to_string(campaign::kMaxCampaignThreads) + ", got " +
                         std::to_string(o.threads));
  }
  if (campaign::mpi_launched()) {
    if (!campaign::mpi_built()) {
      throw InputError("command line", 0, "",
                       "started by an MPI launcher, but this is the auvsim without MPI, so every "
                       "rank would run the whole tuning: under mpirun run auvsim-mpi, the same "
                       "command built with MPI (built where libopenmpi-dev is installed)");
    }
    return tune_mpi(o);
  }
  const campaign::TuningSpec spec = campaign::load_tuning(o.tuning_path);
  const unsigned threads =
      o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  enable_graceful_stop();
  return run_tuning(o, spec, threads, counted(threads, "thread"), {},
                    [] { return graceful_stop_requested() != 0; });
}

int tune_report_command(const TuneReportOptions& o) {
  const std::vector<std::string> files{"report.md", "evaluations.csv", "best-gains.toml",
                                       "test-comparison.md"};
  if (!o.out_dir.empty()) check_output_folder("--out", o.out_dir, files);
  const campaign::TuningStoreContents store = campaign::read_tuning_store(o.store_path);
  const std::string command =
      "auvsim tune report " + o.store_path + (o.out_dir.empty() ? "" : " --out " + o.out_dir);
  const std::string markdown = campaign::tuning_report_markdown(store, o.store_path, command);
  if (o.out_dir.empty()) {
    std::fwrite(markdown.data(), 1, markdown.size(), stdout);
    return 0;
  }
  const std::filesystem::path dir(o.out_dir);
  std::vector<OutputFile> out{
      {(dir / "report.md").string(), markdown},
      {(dir / "evaluations.csv").string(), campaign::tuning_evaluations_csv(store)}};
  const campaign::TuningOutcome outcome = campaign::outcome_of(store);
  if (outcome.best_train) {
    campaign::TuningSpec names;  // the fragment needs the keys and the tuning's name only
    names.name = store.name;
    names.file = store.file;
    for (const std::string& key : store.variables) names.variables.push_back({key});
    out.push_back({(dir / "best-gains.toml").string(),
                   campaign::best_gains_toml(names, store.evaluations[*outcome.best_train].x)});
  }
  if (const auto test = campaign::test_comparison(store)) {
    const campaign::CampaignReport report = campaign::analyse(*test);
    out.push_back({(dir / "test-comparison.md").string(),
                   campaign::report_markdown(report, o.store_path, command)});
  }
  write_files_together(out);
  print_line("wrote " + (dir / "report.md").string() +
             ", evaluations.csv, best-gains.toml, test-comparison.md (figures: /usr/bin/python3 "
             "tools/auvsim_tune_plot.py " +
             o.out_dir + ")");
  return 0;
}

}  // namespace auvsim::cli

// auvsim campaign run | export: robustness campaigns into an SQLite store (campaign/).
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <thread>

#include "auvsim/campaign/campaign_file.hpp"
#include "auvsim/campaign/report.hpp"
#include "auvsim/campaign/store.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/io/outputs.hpp"
#include "auvsim/sim/simulate.hpp"
#include "command.hpp"
#include "mpi_runner.hpp"

namespace auvsim::cli {

namespace {

using Clock = std::chrono::steady_clock;

/// Forwards results to the store and shows progress: a bar redrawn in place on a terminal,
/// one line every few seconds otherwise, nothing with --quiet.
class ProgressSink final : public campaign::CampaignSink {
 public:
  ProgressSink(campaign::CampaignStore& store, std::size_t total, bool quiet)
      : store_(store), total_(total), quiet_(quiet), terminal_(isatty(STDERR_FILENO) == 1) {}

  void on_result(const campaign::SampleDraw& draw, const campaign::RunRecord& record) override {
    store_.on_result(draw, record);
    ++done_;
    if (record.status != campaign::RunStatus::ok) ++not_ok_;
    show(false);
  }
  void show(bool last) {
    if (quiet_) return;
    const auto now = Clock::now();
    const double since = std::chrono::duration<double>(now - last_shown_).count();
    if (!last && since < (terminal_ ? 0.2 : 5.0)) return;
    last_shown_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0;
    const double share = total_ ? static_cast<double>(done_) / static_cast<double>(total_) : 1;
    if (terminal_) {
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(share * kWidth);
      fmt::print(stderr, "\r[{}{}] {}/{} runs, {:.0f} runs/s, ETA {:.0f} s, {} not ok   ",
                 std::string(static_cast<std::size_t>(filled), '#'),
                 std::string(static_cast<std::size_t>(kWidth - filled), '.'), done_, total_, rate,
                 eta, not_ok_);
      if (last) fmt::print(stderr, "\n");
    } else {
      fmt::print(stderr, "{}/{} runs ({:.0f} %), {:.0f} runs/s, ETA {:.0f} s, {} not ok\n", done_,
                 total_, 100 * share, rate, eta, not_ok_);
    }
    std::fflush(stderr);
  }
  std::size_t done() const { return done_; }
  std::size_t not_ok() const { return not_ok_; }

 private:
  campaign::CampaignStore& store_;
  std::size_t total_;
  bool quiet_;
  bool terminal_;
  std::size_t done_ = 0;
  std::size_t not_ok_ = 0;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_shown_ = Clock::now();
};

}  // namespace

namespace {

/// `--store` must name a file: an empty name would make SQLite use a temporary database that
/// vanishes with the process.
void check_store_path(const std::string& path) {
  if (path.empty()) {
    throw InputError("command line", 0, "--store",
                     "the file name is empty; name the store's file, e.g. --store "
                     "results/campaign.sqlite (its folder is made if missing)");
  }
}

/// An output of a command that reads `store` must not be the store itself or its campaign
/// file (another store is refused for every output: io/outputs.cpp).
void check_not_the_store(const std::string& option, const std::string& out_path,
                         const std::string& store) {
  std::error_code ec;
  if (std::filesystem::equivalent(out_path, store, ec)) {
    throw InputError("command line", 0, option,
                     "'" + out_path + "' is the store being read; name another file");
  }
  const std::string campaign_file = campaign::CampaignStore::campaign_identity(store).first;
  if (!campaign_file.empty() && std::filesystem::equivalent(out_path, campaign_file, ec)) {
    throw InputError("command line", 0, option,
                     "'" + out_path + "' is the campaign file of the store; name another file");
  }
}

}  // namespace

namespace {

/// The part of `campaign run` the threaded and the MPI runner share: the header line, the
/// progress, `execute(progress)` (which runs `todo` into it), the store's end, and the summary
/// or the interrupted message. Returns the exit status.
template <class Execute>
int run_into_store(const CampaignRunOptions& o, const campaign::CampaignSpec& spec,
                   campaign::CampaignStore& store, const std::vector<campaign::RunKey>& todo,
                   const std::string& workers, Execute execute) {
  const std::size_t total = spec.samples * spec.arms.size();
  if (!o.quiet) {
    print_line(
        fmt::format("campaign '{}': {} samples x {} arms = {} runs; {} stored, {} to run "
                    "on {}",
                    spec.name, spec.samples, spec.arms.size(), total, total - todo.size(),
                    todo.size(), workers));
  }
  ProgressSink progress(store, todo.size(), o.quiet);
  const auto start = Clock::now();
  execute(progress);
  store.finish();
  progress.show(true);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  if (const int signal = graceful_stop_requested(); signal != 0) {
    fmt::print(stderr,
               "error: interrupted by {}: {} runs stored in this call, {} left; the same command "
               "resumes the campaign\n",
               signal_text(signal), progress.done(), todo.size() - progress.done());
    return 128 + signal;
  }
  if (!o.quiet) {
    print_line(fmt::format("{} runs in {:.1f} s ({:.0f} runs/s), {} diverged or failed; store {}",
                           progress.done(), wall,
                           wall > 0 ? static_cast<double>(progress.done()) / wall : 0.0,
                           progress.not_ok(), o.store_path));
  }
  return 0;
}

/// `auvsim campaign run` under mpirun -n K (K ≥ 2): rank 0 opens the store, hands out the runs
/// it lacks and writes every result; the other ranks compute (one run at a time each). An error
/// on any rank ends all of them (MPI_Abort) after its message.
int campaign_run_mpi(const CampaignRunOptions& o) {
  campaign::MpiSession mpi;
  bool loaded = false;
  try {
    const campaign::CampaignSpec spec = campaign::load_campaign(o.campaign_path);
    loaded = true;
    enable_graceful_stop();
    if (mpi.rank() != 0) {
      campaign::run_campaign_mpi(spec, {}, nullptr, {});
      return 0;
    }
    campaign::CampaignStore store(o.store_path, spec, o.start_new, AUVSIM_VERSION);
    const std::vector<campaign::RunKey> todo = store.missing_runs();
    // After `kill -9` of mpirun the ranks are orphaned (their parent changes): the writer then
    // stops handing out runs, stores those in flight and ends, so that no rank goes on writing.
    const pid_t parent = getppid();
    return run_into_store(
        o, spec, store, todo,
        fmt::format("{} MPI ranks ({} computing)", mpi.size(), mpi.size() - 1),
        [&](ProgressSink& progress) {
          campaign::run_campaign_mpi(
              spec, todo, &progress,
              [parent] { return graceful_stop_requested() != 0 || getppid() != parent; },
              !o.one_at_a_time);
        });
  } catch (const std::exception& error) {
    end_mpi_command(error, mpi.rank(), loaded);
  }
}

}  // namespace

void end_mpi_command(const std::exception& error, int rank, bool loaded) {
  const ErrorReport report = report_of(error);
  if (rank != 0 && !loaded) {
    // Every rank reads the same file and fails alike: rank 0 reports it once and ends them
    // all; this rank waits for that, quietly.
    end_quietly_on_signal();
    std::this_thread::sleep_for(std::chrono::seconds(10));
  } else {
    fmt::print(stderr, "error: {}{}\n", rank == 0 ? std::string() : fmt::format("rank {}: ", rank),
               report.message);
    std::fflush(stderr);
  }
  campaign::MpiSession::abort(report.status);
}

int campaign_run_command(const CampaignRunOptions& o) {
  check_store_path(o.store_path);
  if (o.threads > campaign::kMaxCampaignThreads) {
    throw InputError("command line", 0, "--threads",
                     "must be at most " + std::to_string(campaign::kMaxCampaignThreads) +
                         " (this machine has " +
                         std::to_string(std::thread::hardware_concurrency()) + " cores), got " +
                         std::to_string(o.threads));
  }
  if (campaign::mpi_launched()) {
    if (!campaign::mpi_built()) {
      throw InputError("command line", 0, "",
                       "started by an MPI launcher, but this is the auvsim without MPI, so every "
                       "rank would run the whole campaign: under mpirun run auvsim-mpi, the same "
                       "command built with MPI (built where libopenmpi-dev is installed)");
    }
    return campaign_run_mpi(o);
  }
  const campaign::CampaignSpec spec = campaign::load_campaign(o.campaign_path);
  campaign::CampaignStore store(o.store_path, spec, o.start_new, AUVSIM_VERSION);
  const std::vector<campaign::RunKey> todo = store.missing_runs();
  const unsigned threads =
      o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  enable_graceful_stop();
  return run_into_store(o, spec, store, todo, counted(threads, "thread"),
                        [&](ProgressSink& progress) {
                          campaign::CampaignRunOptions run;
                          run.threads = threads;
                          run.lockstep = !o.one_at_a_time;
                          run.stop_requested = [] { return graceful_stop_requested() != 0; };
                          campaign::run_campaign(spec, todo, run, progress);
                        });
}

int campaign_export_command(const CampaignExportOptions& o) {
  const bool to_file = !o.out_path.empty() && o.out_path != "-";
  if (to_file) {
    check_not_the_store("--out", o.out_path, o.store_path);
    check_output_file("--out", o.out_path);
  }
  std::vector<std::string> metrics;
  const std::vector<campaign::StoredRun> runs =
      campaign::CampaignStore::read_runs(o.store_path, &metrics);
  std::string csv = "sample,arm,status,error_variable,error_time_s";
  for (const std::string& m : metrics) {
    csv += ',';
    csv += m;
  }
  csv += '\n';
  const auto number = [](double x) { return std::isnan(x) ? std::string() : fmt::format("{}", x); };
  for (const campaign::StoredRun& r : runs) {
    csv += fmt::format("{},{},{},{},{}", r.sample, r.arm, r.status, r.error_variable,
                       number(r.error_time_s));
    for (double x : r.metrics) {
      csv += ',';
      csv += number(x);
    }
    csv += '\n';
  }
  if (to_file) {
    write_file_atomically(o.out_path, csv);
  } else {
    std::fwrite(csv.data(), 1, csv.size(), stdout);
  }
  return 0;
}

int campaign_report_command(const CampaignReportOptions& o) {
  if (!o.out_dir.empty()) {
    check_output_folder("--out", o.out_dir,
                        {"report.md", "report.json", "summary.csv", "paired.csv", "runs.csv"});
  }
  const campaign::CampaignReport report = campaign::analyse(campaign::read_store(o.store_path));
  const std::string command =
      "auvsim campaign report " + o.store_path + (o.out_dir.empty() ? "" : " --out " + o.out_dir);
  const std::string markdown = campaign::report_markdown(report, o.store_path, command);
  if (o.out_dir.empty()) {
    std::fwrite(markdown.data(), 1, markdown.size(), stdout);
    return 0;
  }
  const std::filesystem::path dir(o.out_dir);
  write_files_together(
      {{(dir / "report.md").string(), markdown},
       {(dir / "report.json").string(), campaign::report_json(report, o.store_path)},
       {(dir / "summary.csv").string(), campaign::summaries_csv(report)},
       {(dir / "paired.csv").string(), campaign::comparisons_csv(report)},
       {(dir / "runs.csv").string(), campaign::runs_csv(report.store)}});
  print_line("wrote " + (dir / "report.md").string() +
             ", report.json, summary.csv, paired.csv, runs.csv (figures: /usr/bin/python3 "
             "tools/auvsim_campaign_plot.py " +
             o.out_dir + ")");
  return 0;
}

int campaign_rerun_command(const CampaignRerunOptions& o) {
  check_output_folder("--out", o.out_dir, {"trace.csv", "summary.json"});
  const auto [file, hash] = campaign::CampaignStore::campaign_identity(o.store_path);
  const campaign::CampaignSpec spec = campaign::load_campaign(file);
  if (campaign::text_hash(spec.fingerprint_text) != hash) {
    throw campaign::StoreError(o.store_path + ": its campaign file " + file +
                               " (or the base scenario or vehicle) changed since the store was "
                               "made; the sample cannot be rerun as it was");
  }
  std::vector<std::string> arms;
  for (const campaign::Arm& a : spec.arms) arms.push_back(a.name);
  const auto arm = std::find(arms.begin(), arms.end(), o.arm);
  if (arm == arms.end()) {
    throw InputError(
        "command line", 0, "--arm",
        "no arm '" + o.arm + "' in campaign '" + spec.name + "'; " + suggestion(o.arm, arms, true));
  }
  if (o.sample >= spec.samples) {
    throw InputError("command line", 0, "sample",
                     "must be < " + std::to_string(spec.samples) +
                         " (the campaign's samples), got " + std::to_string(o.sample));
  }
  const campaign::SampleDraw draw = campaign::draw_sample(spec, o.sample);
  const Scenario scenario =
      campaign::sample_scenario(spec, draw, static_cast<std::size_t>(arm - arms.begin()));
  const SimulationResult result = simulate(scenario);
  write_run_outputs(o.out_dir, scenario, result);
  std::string drawn;
  for (std::size_t k = 0; k < draw.values.size(); ++k) {
    drawn += fmt::format("{}{} = {}", k ? ", " : "", spec.variations[k].parameter, draw.values[k]);
  }
  print_line(fmt::format("sample {} of '{}', arm {}: {}", o.sample, spec.name, o.arm,
                         drawn.empty() ? "nothing varied" : drawn));
  // The rerun must give the stored metrics to the bit (the same draw, the same arithmetic).
  const std::vector<double> now = campaign::metric_values(result.metrics);
  std::vector<std::string> columns;
  for (const campaign::StoredRun& r : campaign::CampaignStore::read_runs(o.store_path, &columns)) {
    if (r.sample != o.sample || r.arm != o.arm || r.status != "ok") continue;
    bool same = true;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const std::optional<std::size_t> i = campaign::metric_index(columns[k]);
      if (!i) continue;
      const bool both_nan = std::isnan(now[*i]) && std::isnan(r.metrics[k]);
      if (now[*i] != r.metrics[k] && !both_nan) same = false;
    }
    print_line(same ? "metrics equal the stored run's, bit for bit"
                    : "warning: metrics differ from the stored run's");
  }
  print_line("wrote " + (std::filesystem::path(o.out_dir) / "trace.csv").string() +
             " and summary.json");
  return 0;
}

}  // namespace auvsim::cli

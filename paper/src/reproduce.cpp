#include "auvsim/paper/reproduce.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <mutex>

#include "auvsim/core/job_pool.hpp"
#include "auvsim/io/outputs.hpp"
#include "auvsim/paper/claims.hpp"
#include "auvsim/paper/paper_tables.hpp"
#include "auvsim/paper/report.hpp"
#include "auvsim/sim/simulate.hpp"

namespace auvsim::paper {

namespace fs = std::filesystem;

namespace {

struct Job {
  int case_number;
  std::string family;
  Scenario scenario;
};

/// Every scenario of the study, loaded (and so validated) before any run starts.
std::vector<Job> study_jobs(const ReproduceOptions& options, const Profile& profile) {
  std::vector<Job> jobs;
  for (int c = 1; c <= kCaseCount; ++c) {
    for (const std::string& family : families()) {
      jobs.push_back({c, family, case_scenario(options, profile, c, family)});
    }
  }
  return jobs;
}

std::vector<CaseResult> run_jobs(const std::vector<Job>& jobs, const ReproduceOptions& options) {
  std::vector<CaseResult> results(jobs.size());
  std::mutex progress_mutex;
  parallel_for(jobs.size(), options.threads, [&](std::size_t i) {
    const Job& job = jobs[i];
    SimulationOptions simulation;
    simulation.keep_trace = options.write_traces;
    const SimulationResult result = simulate(job.scenario, simulation);
    if (options.write_traces) {
      write_run_outputs(
          (fs::path(options.out_dir) / "runs" / fmt::format("case{}", job.case_number) / job.family)
              .string(),
          job.scenario, result);
    }
    results[i] = {job.case_number, job.family, result.metrics};
    if (options.progress) {
      std::lock_guard lock(progress_mutex);
      options.progress(
          fmt::format("  [{:2}/{}] case{} {:<5} heading IAE {:7.1f} deg·s, depth IAE {:7.1f} m·s",
                      i + 1, jobs.size(), job.case_number, job.family,
                      result.metrics.heading_deg.IAE, result.metrics.depth_m.IAE));
    }
  });
  return results;
}

}  // namespace

ReproduceReport run_reproduction(const ReproduceOptions& options) {
  const Profile profile = load_profile(profile_file(options));
  const PaperTables paper = PaperTables::load(options.paper_tables);
  const std::vector<Job> jobs = study_jobs(options, profile);

  ReproduceReport report;
  report.profile_name = profile.name;
  report.results = run_jobs(jobs, options);
  report.tables_text = tables_text(profile, report.results, paper);
  report.metrics_json = metrics_json(profile, report.results, paper);
  write_file_atomically((fs::path(options.out_dir) / "metrics.json").string(), report.metrics_json);
  report.markdown =
      markdown_section(profile, report.results, paper, check_paper_claims(report.results));
  return report;
}

}  // namespace auvsim::paper

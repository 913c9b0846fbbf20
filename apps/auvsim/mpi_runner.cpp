#include "mpi_runner.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef AUVSIM_HAVE_MPI
#include <mpi.h>

#include "auvsim/core/lane_body.hpp"
#include "auvsim/model/sprite200_lanes.hpp"
#endif

namespace auvsim::campaign {

bool mpi_built() {
#ifdef AUVSIM_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool mpi_launched() {
  // OpenMPI's mpirun, then the generic PMI variables of Slurm's srun and MPICH's launchers.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    if (const char* value = std::getenv(name)) return std::atoi(value) > 1;
  }
  return false;
}

#ifdef AUVSIM_HAVE_MPI

namespace {

enum Tag : int {
  kRequest = 1,
  kResult = 2,
  kWork = 3,
  kStop = 4,
  kEvaluate = 5,  ///< tuning: the point of the next evaluation (a flag and the variables)
  kTuningDone = 6,
};

void put(std::string& out, const void* data, std::size_t size) {
  out.append(static_cast<const char*>(data), size);
}
template <class T>
void put(std::string& out, T value) {
  put(out, &value, sizeof value);
}
void put_text(std::string& out, const std::string& text) {
  put(out, static_cast<std::uint64_t>(text.size()));
  out += text;
}

struct Reader {
  const std::string& in;
  std::size_t at = 0;
  template <class T>
  T get() {
    if (at + sizeof(T) > in.size()) throw std::runtime_error("campaign MPI: truncated result");
    T value;
    std::memcpy(&value, in.data() + at, sizeof value);
    at += sizeof value;
    return value;
  }
  std::string text() {
    const auto size = get<std::uint64_t>();
    if (at + size > in.size()) throw std::runtime_error("campaign MPI: truncated result");
    std::string out = in.substr(at, size);
    at += size;
    return out;
  }
};

std::string pack(const RunRecord& r) {
  std::string out;
  put(out, static_cast<std::uint64_t>(r.sample));
  put(out, static_cast<std::uint64_t>(r.arm));
  put(out, static_cast<std::int32_t>(r.status));
  const std::vector<double> metrics = metric_values(r.metrics);
  put(out, static_cast<std::uint64_t>(metrics.size()));
  for (double x : metrics) put(out, x);
  put(out, r.wall_s);
  put(out, r.error_time_s);
  put_text(out, r.error_variable);
  put_text(out, r.message);
  return out;
}

RunRecord unpack(const std::string& in) {
  Reader reader{in};
  RunRecord r;
  r.sample = reader.get<std::uint64_t>();
  r.arm = static_cast<std::size_t>(reader.get<std::uint64_t>());
  r.status = static_cast<RunStatus>(reader.get<std::int32_t>());
  std::vector<double> metrics(reader.get<std::uint64_t>());
  for (double& x : metrics) x = reader.get<double>();
  r.metrics = metrics_from_values(metrics);
  r.wall_s = reader.get<double>();
  r.error_time_s = reader.get<double>();
  r.error_variable = reader.text();
  r.message = reader.text();
  return r;
}

/// A block's records in one message: their count, then each packed record with its length.
std::string pack_block(const std::vector<RunRecord>& records) {
  std::string out;
  put(out, static_cast<std::uint64_t>(records.size()));
  for (const RunRecord& record : records) put_text(out, pack(record));
  return out;
}

std::vector<RunRecord> unpack_block(const std::string& in) {
  Reader reader{in};
  std::vector<RunRecord> records(reader.get<std::uint64_t>());
  for (RunRecord& record : records) record = unpack(reader.text());
  return records;
}

std::size_t coordinate(const CampaignSpec& spec, const std::vector<RunKey>& todo,
                       CampaignSink& sink, const std::function<bool()>& stop_requested, int size,
                       std::size_t runs_per_request) {
  std::size_t next = 0, completed = 0;
  int stopped = 0;
  bool stop = false;
  std::string buffer;
  std::vector<std::uint64_t> work;
  while (stopped < size - 1) {
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    buffer.resize(static_cast<std::size_t>(count));
    MPI_Recv(buffer.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kResult) {
      for (const RunRecord& record : unpack_block(buffer)) {
        sink.on_result(draw_sample(spec, record.sample), record);
        ++completed;
      }
    }
    if (!stop && stop_requested && stop_requested()) stop = true;
    if (!stop && next < todo.size()) {
      // A block of (sample, arm) pairs, run in lockstep on the rank (run_block).
      work.clear();
      for (; next < todo.size() && work.size() < 2 * runs_per_request; ++next) {
        work.push_back(todo[next].sample);
        work.push_back(todo[next].arm);
      }
      MPI_Send(work.data(), static_cast<int>(work.size()), MPI_UINT64_T, status.MPI_SOURCE, kWork,
               MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_BYTE, status.MPI_SOURCE, kStop, MPI_COMM_WORLD);
      ++stopped;
    }
  }
  return completed;
}

/// Receives the next message from rank 0 into `into` (resized to it); returns its tag.
template <class T>
int receive_from_rank0(std::vector<T>& into, MPI_Datatype type) {
  MPI_Status status;
  MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, type, &count);
  into.resize(static_cast<std::size_t>(count));
  MPI_Recv(into.data(), count, type, 0, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return status.MPI_TAG;
}

std::size_t compute(const CampaignSpec& spec) {
  std::size_t computed = 0;
  MPI_Send(nullptr, 0, MPI_BYTE, 0, kRequest, MPI_COMM_WORLD);
  std::vector<std::uint64_t> work;
  std::vector<SampleDraw> draws;
  std::vector<std::size_t> arms;
  for (;;) {
    if (receive_from_rank0(work, MPI_UINT64_T) == kStop) break;
    draws.clear();
    arms.clear();
    for (std::size_t i = 0; i + 1 < work.size(); i += 2) {
      draws.push_back(draw_sample(spec, work[i]));
      arms.push_back(static_cast<std::size_t>(work[i + 1]));
    }
    const std::vector<RunRecord> records =
        draws.size() == 1 ? std::vector<RunRecord>{run_one(spec, draws[0], arms[0])}
                          : run_block(spec, draws, arms);
    const std::string result = pack_block(records);
    MPI_Send(result.data(), static_cast<int>(result.size()), MPI_BYTE, 0, kResult, MPI_COMM_WORLD);
    computed += records.size();
  }
  return computed;
}

}  // namespace

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  parent_ = getppid();
}

MpiSession::~MpiSession() {
  // Orphaned (mpirun was killed): the runtime MPI_Finalize talks to is gone, and would wait
  // for it for ever.
  if (getppid() != parent_) std::_Exit(0);
  MPI_Finalize();
}

void MpiSession::abort(int status) {
  MPI_Abort(MPI_COMM_WORLD, status);
  std::_Exit(status);
}

std::size_t run_campaign_mpi(const CampaignSpec& spec, const std::vector<RunKey>& todo,
                             CampaignSink* sink, const std::function<bool()>& stop_requested,
                             bool lockstep) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size < 2) throw std::logic_error("run_campaign_mpi needs at least two ranks");
  if (rank == 0) {
    if (sink == nullptr) throw std::logic_error("run_campaign_mpi: rank 0 needs a sink");
    if (lockstep) (void)preferred_lane_body();  // a bad AUVSIM_LANE_BODY, before any run
    return coordinate(spec, todo, *sink, stop_requested, size, lockstep ? kPlantLanes : 1);
  }
  return compute(spec);
}

std::function<std::vector<RunRecord>(const TuningSpec&, const CampaignSpec&,
                                     const std::vector<double>&, unsigned)>
tuning_runs_mpi(bool lockstep) {
  return [lockstep](const TuningSpec& spec, const CampaignSpec& conditions,
                    const std::vector<double>& x, unsigned) {
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    // First word: 1 on the training conditions, 0 on the test's; then x, bit for bit.
    if (&conditions != &spec.training && &conditions != &spec.test) {
      throw std::logic_error(
          "tuning MPI: conditions that are neither the spec's training nor "
          "its test");
    }
    std::vector<double> message{&conditions == &spec.training ? 1.0 : 0.0};
    message.insert(message.end(), x.begin(), x.end());
    for (int rank = 1; rank < size; ++rank) {
      MPI_Send(message.data(), static_cast<int>(message.size()), MPI_DOUBLE, rank, kEvaluate,
               MPI_COMM_WORLD);
    }
    const CampaignSpec at = conditions_at(spec, conditions, x);
    RunsBySample sink(at.samples);
    // Stopping is the tuning's, between evaluations: an evaluation always runs whole.
    if (lockstep) (void)preferred_lane_body();
    coordinate(at, all_runs(at), sink, {}, size, lockstep ? kPlantLanes : 1);
    return sink.take();
  };
}

void serve_tuning_mpi(const TuningSpec& spec) {
  std::vector<double> message;
  for (;;) {
    const int tag = receive_from_rank0(message, MPI_DOUBLE);
    if (tag == kTuningDone) return;
    if (tag != kEvaluate || message.size() != spec.variables.size() + 1) {
      throw std::runtime_error("tuning MPI: an unexpected message from rank 0");
    }
    const std::vector<double> x(message.begin() + 1, message.end());
    compute(conditions_at(spec, message[0] == 1.0 ? spec.training : spec.test, x));
  }
}

void end_tuning_mpi() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  for (int rank = 1; rank < size; ++rank) {
    MPI_Send(nullptr, 0, MPI_DOUBLE, rank, kTuningDone, MPI_COMM_WORLD);
  }
}

#else

MpiSession::MpiSession() {
  throw std::runtime_error(
      "this auvsim was built without MPI (install libopenmpi-dev and "
      "rebuild to run a campaign under mpirun)");
}
MpiSession::~MpiSession() = default;
void MpiSession::abort(int status) { std::_Exit(status); }
std::size_t run_campaign_mpi(const CampaignSpec&, const std::vector<RunKey>&, CampaignSink*,
                             const std::function<bool()>&, bool) {
  throw std::runtime_error("this is the auvsim without MPI: run auvsim-mpi under mpirun");
}
std::function<std::vector<RunRecord>(const TuningSpec&, const CampaignSpec&,
                                     const std::vector<double>&, unsigned)>
tuning_runs_mpi(bool) {
  throw std::runtime_error("this is the auvsim without MPI: run auvsim-mpi under mpirun");
}
void serve_tuning_mpi(const TuningSpec&) {
  throw std::runtime_error("this is the auvsim without MPI: run auvsim-mpi under mpirun");
}
void end_tuning_mpi() {}

#endif

}  // namespace auvsim::campaign

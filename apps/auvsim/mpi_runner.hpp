// Campaigns over MPI processes (OpenMPI from Debian), for the `auvsim-mpi` build of the command
// (compiled with AUVSIM_HAVE_MPI; in `auvsim` the functions refuse): rank 0 is the one
// writer and hands out blocks of runs (8, run in lockstep there, or one at a time) to the
// other ranks as they finish (dynamic load balancing: a rank that draws slow runs simply asks
// less often); every other rank computes.
// A run's result does not depend on which rank computed it, so a campaign stores the same bits
// on 1 thread, 2 threads or K ranks.
#pragma once

#include <functional>
#include <vector>

#include "auvsim/campaign/campaign.hpp"
#include "auvsim/campaign/tuning.hpp"

namespace auvsim::campaign {

/// Whether this binary is the MPI build (auvsim-mpi).
bool mpi_built();
/// Whether this process was started by an MPI launcher with more than one rank (mpirun -n K,
/// srun): read from the launcher's environment, before MPI is initialised.
bool mpi_launched();

/// MPI for one command: initialised on construction, finalised on destruction.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ends every rank at once (after an error on one of them).
  [[noreturn]] static void abort(int status);

 private:
  int rank_ = 0;
  int size_ = 1;
  [[maybe_unused]] int parent_ =
      0;  ///< the launcher's process id at start (a change: killed); MPI build only
};

/// Runs `todo` over the ranks of an MpiSession of at least two ranks; call it on every rank.
/// On rank 0, results go to `sink` (the store) in completion order and `stop_requested` is
/// polled between results; other ranks ignore these. `lockstep` (rank 0): hand out blocks of
/// kPlantLanes runs, which a rank runs in lockstep (run_block), or single runs (run_one); the
/// results are the same bits. Returns the number of runs completed (rank 0) or computed
/// (others).
std::size_t run_campaign_mpi(const CampaignSpec& spec, const std::vector<RunKey>& todo,
                             CampaignSink* sink, const std::function<bool()>& stop_requested,
                             bool lockstep = true);

/// Tuning under mpirun (at least two ranks): rank 0 runs `tune` with these run_samples, which
/// hand each evaluation's point to the other ranks and its runs out over them as
/// run_campaign_mpi does (an evaluation always runs whole: the tuning stops between them); the
/// other ranks call serve_tuning_mpi with the same spec until rank 0 calls end_tuning_mpi. An
/// evaluation's runs are the same bits as on threads.
std::function<std::vector<RunRecord>(const TuningSpec&, const CampaignSpec&,
                                     const std::vector<double>&, unsigned)>
tuning_runs_mpi(bool lockstep = true);
void serve_tuning_mpi(const TuningSpec& spec);
void end_tuning_mpi();

}  // namespace auvsim::campaign

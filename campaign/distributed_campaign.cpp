#include "campaign/distributed_campaign.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef HANDOVER_WITH_MPI
#include <mpi.h>

#include "campaign/mpi_trial_executor.hpp"
#endif

namespace handover {
namespace {

// mpirun (Open MPI) and PMIx or PMI launchers (srun --mpi=pmix, MPICH's Hydra) set these.
bool started_by_an_mpi_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

}  // namespace

#ifdef HANDOVER_WITH_MPI

CampaignProcesses::CampaignProcesses() {
  // Without a launcher, MPI_Init would start a singleton runtime (over a second here) for nothing.
  if (!started_by_an_mpi_launcher()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error(
        "the MPI library does not support MPI_THREAD_FUNNELED, which a "
        "campaign's threads need");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

CampaignProcesses::~CampaignProcesses() {
  if (initialised_) MPI_Finalize();
}

std::optional<CampaignSummary> CampaignProcesses::run(const CampaignOptions& options,
                                                      const TrialFunction& run_trial) const {
  ThreadTrialExecutor local(options.threads, recording_errors(run_trial));  // a throw is recorded
  if (size_ == 1) return run_campaign(options, local);
  if (rank_ != 0) {
    serve_trials(local);
    return std::nullopt;
  }
  MpiTrialExecutor executor(local);
  return run_campaign(options, executor);
}

#else

CampaignProcesses::CampaignProcesses() {
  if (started_by_an_mpi_launcher()) {
    throw std::runtime_error(
        "this handover was built without MPI (HANDOVER_WITH_MPI=OFF), so "
        "under mpirun or srun every process would run the whole campaign; "
        "start it without a launcher or rebuild with MPI");
  }
}

CampaignProcesses::~CampaignProcesses() = default;

std::optional<CampaignSummary> CampaignProcesses::run(const CampaignOptions& options,
                                                      const TrialFunction& run_trial) const {
  return run_campaign(options, run_trial);
}

#endif

}  // namespace handover

#pragma once
// The processes a campaign runs on. Built with HANDOVER_WITH_MPI and started by an MPI launcher
// (mpirun, or srun with PMIx/PMI), they are the ranks of MPI_COMM_WORLD: rank 0 runs the
// campaign and hands out its trials to all ranks (campaign/mpi_trial_executor.hpp), so the
// summary is byte-identical to one process's. Otherwise it is this process alone, exactly
// run_campaign; a build without MPI refuses to be started by a launcher, which would run the
// whole campaign once per process into the same directory.
#include <optional>

#include "campaign/campaign_runner.hpp"

namespace handover {

class CampaignProcesses {
 public:
  CampaignProcesses();   // initialises MPI when a launcher started this process
  ~CampaignProcesses();  // finalises it
  CampaignProcesses(const CampaignProcesses&) = delete;
  CampaignProcesses& operator=(const CampaignProcesses&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  // Rank 0: runs the campaign over all processes and returns its summary. Other ranks: run the
  // trials rank 0 hands out, on `options.threads` threads each, and return nothing.
  std::optional<CampaignSummary> run(const CampaignOptions& options,
                                     const TrialFunction& run_trial) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool initialised_ = false;
};

}  // namespace handover

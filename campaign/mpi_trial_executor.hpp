#pragma once
// A campaign's trials spread over the ranks of MPI_COMM_WORLD with dynamic work distribution.
// Rank 0 runs the campaign (campaign/campaign_runner.hpp) with an MpiTrialExecutor: of each
// batch it hands a chunk of trial indices to whichever rank asks (a share of what is left,
// weighted by the rank's threads, and at least one trial per thread), runs chunks on its own
// threads as well, and passes every trial record back to the runner, which alone logs, reports
// progress and reduces. Every other rank runs serve_trials: each chunk on its oneTBB threads,
// the records sent back as trials.jsonl lines. Only the thread that made the executor calls
// MPI (MPI_THREAD_FUNNELED), and it waits by polling with short sleeps, never spinning a core.
#include <cstdint>
#include <vector>

#include "campaign/trial_executor.hpp"

namespace handover {

// The largest chunk per thread of the receiving rank: trials then finish in nearly index order,
// so the campaign's in-order reduction (campaign/index_order.hpp) holds back a few chunks at
// most, however many trials the campaign has.
inline constexpr uint64_t kMaxChunkTrialsPerThread = 16;

// The chunk a rank with `threads` of all ranks' `total_threads` threads gets when `left` trials
// of the batch are not handed out yet: threads / (2 total_threads) of them, at least one per
// thread, at most kMaxChunkTrialsPerThread per thread (and at most `left`). Bigger chunks early,
// single trials per thread at the end.
uint64_t chunk_size(uint64_t left, int threads, int total_threads);

class MpiTrialExecutor final : public TrialExecutor {
 public:
  // Collective with serve_trials on every other rank: learns their thread counts.
  explicit MpiTrialExecutor(ThreadTrialExecutor& local);
  // Tells every other rank to stop, after taking back (and dropping) any chunk it still runs.
  ~MpiTrialExecutor() override;
  MpiTrialExecutor(const MpiTrialExecutor&) = delete;
  MpiTrialExecutor& operator=(const MpiTrialExecutor&) = delete;

  void run(const std::vector<uint64_t>& indices, const Finished& finished) override;

 private:
  struct Worker {
    int rank = 0;
    int threads = 1;
    bool busy = false;  // running a chunk we sent it
  };

  ThreadTrialExecutor& local_;
  int local_threads_ = 1;
  int total_threads_ = 1;
  std::vector<Worker> workers_;  // ranks 1..size-1
};

// A rank other than 0: runs the chunks rank 0 hands out on `local` until rank 0 says stop.
void serve_trials(ThreadTrialExecutor& local);

}  // namespace handover

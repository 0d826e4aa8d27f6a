#pragma once
// Where a campaign's trials run: this process's oneTBB threads (ThreadTrialExecutor), or MPI
// ranks (campaign/mpi_trial_executor.hpp). The campaign runner hands an executor batches of
// trial indices and keeps the log, the progress and the ordered reduction itself.
#include <tbb/task_arena.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "campaign/trial_log.hpp"

namespace handover {

// Runs trial `trial_index`; must depend on nothing but the index (and the campaign it closes
// over), so a trial gives the same outcome whichever thread or process runs it and whenever.
// Called concurrently from several threads.
using TrialFunction = std::function<TrialOutcome(uint64_t trial_index)>;

class TrialExecutor {
 public:
  // Takes each finished trial; may be called from several threads at once.
  using Finished = std::function<void(TrialRecord)>;

  virtual ~TrialExecutor() = default;
  // Runs every trial in `indices`, in any order, hands each to `finished` as it finishes and
  // returns when all are handed over. A trial that throws makes it throw std::runtime_error
  // naming the trial, once the trials already under way have finished.
  virtual void run(const std::vector<uint64_t>& indices, const Finished& finished) = 0;
};

// Runs trials 0 .. count − 1 on `executor` and returns their outcomes in index order.
std::vector<TrialOutcome> run_trials_in_order(TrialExecutor& executor, uint64_t count);

class ThreadTrialExecutor final : public TrialExecutor {
 public:
  // `threads` 0: as many as oneTBB sees.
  ThreadTrialExecutor(int threads, TrialFunction run_trial);

  int threads() { return arena_.max_concurrency(); }
  void run(const std::vector<uint64_t>& indices, const Finished& finished) override;

 private:
  tbb::task_arena arena_;
  TrialFunction run_trial_;
};

}  // namespace handover

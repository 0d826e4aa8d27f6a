#include "campaign/trial_executor.hpp"

#include <tbb/parallel_for.h>

#include <chrono>
#include <stdexcept>
#include <string>

namespace handover {
namespace {

// Runs trial `index`, timing it; an exception becomes std::runtime_error naming the trial.
TrialRecord run_timed_trial(const TrialFunction& run_trial, uint64_t index) {
  using Clock = std::chrono::steady_clock;
  TrialRecord record;
  record.index = index;
  const Clock::time_point start = Clock::now();
  try {
    record.outcome = run_trial(index);
  } catch (const std::exception& error) {
    throw std::runtime_error("trial " + std::to_string(index) + ": " + error.what());
  }
  record.duration_s = std::chrono::duration<double>(Clock::now() - start).count();
  return record;
}

}  // namespace

ThreadTrialExecutor::ThreadTrialExecutor(int threads, TrialFunction run_trial)
    : arena_(threads > 0 ? threads : tbb::task_arena::automatic),
      run_trial_(std::move(run_trial)) {}

void ThreadTrialExecutor::run(const std::vector<uint64_t>& indices, const Finished& finished) {
  arena_.execute([&] {
    tbb::parallel_for(size_t{0}, indices.size(), [&](size_t position) {
      finished(run_timed_trial(run_trial_, indices[position]));
    });
  });
}

}  // namespace handover

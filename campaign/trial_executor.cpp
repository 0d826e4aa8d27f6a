#include "campaign/trial_executor.hpp"

#include <tbb/task_group.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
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

std::vector<TrialOutcome> run_trials_in_order(TrialExecutor& executor, uint64_t count) {
  std::vector<uint64_t> indices(count);
  for (uint64_t i = 0; i < count; ++i) indices[i] = i;
  std::vector<TrialOutcome> outcomes(count);
  executor.run(indices,
               [&](TrialRecord record) { outcomes[record.index] = std::move(record.outcome); });
  return outcomes;
}

ThreadTrialExecutor::ThreadTrialExecutor(int threads, TrialFunction run_trial)
    : arena_(threads > 0 ? threads : tbb::task_arena::automatic),
      run_trial_(std::move(run_trial)) {}

// Each thread takes the next index in turn, so trials finish in nearly index order (what the
// campaign's in-order reduction holds back stays a few trials per thread); after a trial throws,
// no new one starts.
void ThreadTrialExecutor::run(const std::vector<uint64_t>& indices, const Finished& finished) {
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  std::mutex error_mutex;
  arena_.execute([&] {
    tbb::task_group threads;
    for (int t = 0; t < arena_.max_concurrency(); ++t)
      threads.run([&] {
        for (size_t position; !failed && (position = next++) < indices.size();) {
          try {
            finished(run_timed_trial(run_trial_, indices[position]));
          } catch (...) {
            const std::lock_guard<std::mutex> lock(error_mutex);
            if (!first_error) first_error = std::current_exception();
            failed = true;
          }
        }
      });
    threads.wait();
  });
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace handover

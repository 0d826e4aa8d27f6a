#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "campaign/trial_executor.hpp"

namespace handover {
namespace {

TrialOutcome square_trial(uint64_t index) {
  std::this_thread::sleep_for(std::chrono::microseconds(50 * (index % 3)));
  TrialOutcome outcome;
  outcome.verdicts["even"] = index % 2 == 0;
  outcome.details["square"] = index * index;
  return outcome;
}

TEST(ThreadTrialExecutor, RunsEveryGivenTrialOnceAndHandsItOver) {
  ThreadTrialExecutor executor(3, square_trial);
  EXPECT_EQ(executor.threads(), 3);
  const std::vector<uint64_t> indices = {4, 9, 2, 17, 5, 30, 11};
  std::mutex mutex;
  std::vector<TrialRecord> records;
  executor.run(indices, [&](TrialRecord record) {
    const std::lock_guard<std::mutex> lock(mutex);
    records.push_back(std::move(record));
  });
  ASSERT_EQ(records.size(), indices.size());
  std::sort(records.begin(), records.end(),
            [](const TrialRecord& a, const TrialRecord& b) { return a.index < b.index; });
  std::vector<uint64_t> sorted = indices;
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 0; i < sorted.size(); ++i) {
    EXPECT_EQ(records[i].index, sorted[i]);
    EXPECT_EQ(records[i].outcome.details["square"], sorted[i] * sorted[i]);
    EXPECT_EQ(records[i].outcome.verdicts.at("even"), sorted[i] % 2 == 0);
    EXPECT_GE(records[i].duration_s, 0.0);
  }
}

TEST(ThreadTrialExecutor, AThrowingTrialIsNamed) {
  ThreadTrialExecutor executor(1, [](uint64_t index) -> TrialOutcome {
    if (index == 6) throw std::runtime_error("simulator diverged");
    return square_trial(index);
  });
  try {
    executor.run({5, 6, 7}, [](TrialRecord) {});
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "trial 6: simulator diverged");
  }
}

}  // namespace
}  // namespace handover

#include <gtest/gtest.h>

#include <sstream>

#include "campaign/progress_reporter.hpp"

namespace handover {
namespace {

TEST(ProgressReporter, FormatsCountsRateAndTimeLeft) {
  EXPECT_EQ(
      format_progress({.done = 30, .total = 100, .failures = 2, .run_now = 25, .elapsed_s = 2.0}),
      "30/100 trials, 2 failing, 12.5 trials/s, ETA 6 s");
  EXPECT_EQ(
      format_progress({.done = 10, .total = 10, .failures = 0, .run_now = 10, .elapsed_s = 1.0}),
      "10/10 trials, 0 failing, 10 trials/s");
  EXPECT_EQ(
      format_progress({.done = 5, .total = 10, .failures = 0, .run_now = 0, .elapsed_s = 0.0}),
      "5/10 trials, 0 failing");
  EXPECT_EQ(
      format_progress({.done = 0, .total = 7300, .failures = 0, .run_now = 1, .elapsed_s = 1.0}),
      "0/7300 trials, 0 failing, 1 trials/s, ETA 2 h 1 min");
}

TEST(ProgressReporter, PlainLinesAreThrottled) {
  std::ostringstream stream;
  ProgressReporter reporter(stream, false, 5.0);
  for (int second = 0; second <= 10; ++second) {
    reporter.report({.done = static_cast<uint64_t>(second),
                     .total = 10,
                     .failures = 0,
                     .run_now = static_cast<uint64_t>(second),
                     .elapsed_s = static_cast<double>(second)});
  }
  EXPECT_EQ(stream.str(),
            "0/10 trials, 0 failing\n"
            "5/10 trials, 0 failing, 1 trials/s, ETA 5 s\n"
            "10/10 trials, 0 failing, 1 trials/s\n");
}

TEST(ProgressReporter, TerminalRewritesOneLineAndEndsIt) {
  std::ostringstream stream;
  ProgressReporter reporter(stream, true);
  reporter.report({.done = 1, .total = 2, .failures = 1, .run_now = 0, .elapsed_s = 0.0});
  reporter.finish({.done = 2, .total = 5, .failures = 1, .run_now = 0, .elapsed_s = 0.1});
  EXPECT_EQ(stream.str(), "\r1/2 trials, 1 failing    \r2/2 trials, 1 failing    \n");
}

}  // namespace
}  // namespace handover

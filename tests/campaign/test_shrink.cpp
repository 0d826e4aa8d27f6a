#include <gtest/gtest.h>

#include <stdexcept>

#include "campaign/shrink.hpp"

namespace handover {
namespace {

constexpr double kTolerance = 1e-3;

// Fails iff a > 0.3 and b > 0.7; c plays no part.
bool synthetic_failure(const std::vector<double>& values) {
  return values[0] > 0.3 && values[1] > 0.7;
}

std::vector<ShrinkParameter> failing_start() {
  return {{.name = "a", .value = 0.9, .nominal = 0.0},
          {.name = "b", .value = 0.95, .nominal = 0.0},
          {.name = "c", .value = 0.5, .nominal = 0.1}};
}

TEST(Shrink, FindsTheFailureBoundaryAndResetsIrrelevantParameters) {
  ShrinkSummary summary =
      shrink_failure(failing_start(), synthetic_failure, {.tolerance = kTolerance});
  ASSERT_EQ(summary.parameters.size(), 3u);
  EXPECT_GT(summary.parameters[0].value, 0.3);
  EXPECT_LE(summary.parameters[0].value, 0.3 + kTolerance);
  EXPECT_GT(summary.parameters[1].value, 0.7);
  EXPECT_LE(summary.parameters[1].value, 0.7 + kTolerance);
  EXPECT_EQ(summary.parameters[2].value, 0.1);
  EXPECT_EQ(summary.parameters[2].name, "c");
  EXPECT_FALSE(summary.budget_exhausted);
  // Two passes of about log2(1/tolerance) bisection steps per parameter.
  EXPECT_LT(summary.evaluations, 60u);
  EXPECT_TRUE(synthetic_failure({summary.parameters[0].value, summary.parameters[1].value, 0.1}));
}

TEST(Shrink, AimsAtTheNominalValueClampedIntoTheBounds) {
  std::vector<ShrinkParameter> start = failing_start();
  start[2].lower = 0.25;
  ShrinkSummary summary = shrink_failure(start, synthetic_failure);
  EXPECT_EQ(summary.parameters[2].value, 0.25);
}

TEST(Shrink, StopsAtTheBudgetWithAFailingResult) {
  ShrinkSummary summary = shrink_failure(failing_start(), synthetic_failure,
                                         {.tolerance = kTolerance, .max_evaluations = 6});
  EXPECT_TRUE(summary.budget_exhausted);
  EXPECT_EQ(summary.evaluations, 6u);
  EXPECT_TRUE(synthetic_failure(
      {summary.parameters[0].value, summary.parameters[1].value, summary.parameters[2].value}));
}

TEST(Shrink, RejectsAStartThatDoesNotFail) {
  std::vector<ShrinkParameter> start = failing_start();
  start[0].value = 0.1;
  EXPECT_THROW(shrink_failure(start, synthetic_failure), std::invalid_argument);
  start[0].upper = 0.05;
  EXPECT_THROW(shrink_failure(start, synthetic_failure), std::invalid_argument);
}

}  // namespace
}  // namespace handover

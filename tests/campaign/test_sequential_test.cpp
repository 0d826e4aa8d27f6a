#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "campaign/sequential_test.hpp"

namespace handover {
namespace {

constexpr SequentialTestOptions kOptions{
    .threshold = 0.9, .indifference = 0.05, .alpha = 0.05, .beta = 0.1};

// Frequency of each decision over `runs` tests on a Bernoulli(p) source.
struct OperatingPoint {
  double accept_null = 0.0;
  double accept_alternative = 0.0;
};

OperatingPoint simulate(double probability, int runs, uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::bernoulli_distribution source(probability);
  int null_count = 0;
  int alternative_count = 0;
  for (int run = 0; run < runs; ++run) {
    SequentialProbabilityRatioTest test(kOptions);
    SequentialDecision decision = SequentialDecision::continue_testing;
    while (decision == SequentialDecision::continue_testing) decision = test.add(source(engine));
    (decision == SequentialDecision::accept_null ? null_count : alternative_count) += 1;
  }
  return {static_cast<double>(null_count) / runs, static_cast<double>(alternative_count) / runs};
}

TEST(SequentialProbabilityRatioTest, OperatingCharacteristicMeetsAlphaAndBeta) {
  constexpr int kRuns = 2000;
  constexpr double kSamplingTolerance = 0.02;  // ≈ 3 standard errors of a frequency near 0.9
  EXPECT_GE(simulate(0.95, kRuns, 1).accept_null, 1.0 - kOptions.alpha - kSamplingTolerance);
  EXPECT_GE(simulate(0.85, kRuns, 2).accept_alternative, 1.0 - kOptions.beta - kSamplingTolerance);
  // Far from the indifference region the right answer is nearly certain.
  EXPECT_GT(simulate(0.99, kRuns, 3).accept_null, 0.999);
  EXPECT_GT(simulate(0.6, kRuns, 4).accept_alternative, 0.999);
}

TEST(SequentialProbabilityRatioTest, DecisionIsFinal) {
  SequentialProbabilityRatioTest test(kOptions);
  while (test.add(false) == SequentialDecision::continue_testing) {
  }
  const uint64_t trials = test.trials();
  EXPECT_EQ(test.decision(), SequentialDecision::accept_alternative);
  EXPECT_EQ(test.add(true), SequentialDecision::accept_alternative);
  EXPECT_EQ(test.trials(), trials);
  // Each failure adds log(0.15/0.05); the bound is log(0.9/0.05), crossed at the third failure.
  EXPECT_EQ(trials, 3u);
}

TEST(SequentialProbabilityRatioTest, RejectsInvalidOptions) {
  EXPECT_THROW(SequentialProbabilityRatioTest({.threshold = 0.97, .indifference = 0.05}),
               std::invalid_argument);
  EXPECT_THROW(SequentialProbabilityRatioTest({.threshold = 0.9, .indifference = 0.0}),
               std::invalid_argument);
  EXPECT_THROW(SequentialProbabilityRatioTest({.alpha = 0.0}), std::invalid_argument);
}

TEST(SequentialDecision, NamesForSummaries) {
  EXPECT_EQ(to_string(SequentialDecision::continue_testing), "continue");
  EXPECT_EQ(to_string(SequentialDecision::accept_null), "accept_h0");
  EXPECT_EQ(to_string(SequentialDecision::accept_alternative), "accept_h1");
}

}  // namespace
}  // namespace handover

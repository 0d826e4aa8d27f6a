#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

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

// The exact probability that Wald's test accepts H0 (p = threshold + indifference) when each
// trial succeeds with `probability`, written out independently of the implementation: the log
// likelihood ratio of H1 (p = threshold − indifference) against H0 is a walk over the number of
// failures f after n trials, absorbed at log(β / (1 − α)) (accept H0) or log((1 − β) / α) (accept
// H1); the walk's distribution is carried forward until less than 1e-13 of it is left.
double exact_accept_null(double probability) {
  const double p0 = kOptions.threshold + kOptions.indifference;
  const double p1 = kOptions.threshold - kOptions.indifference;
  const double lower = std::log(kOptions.beta / (1.0 - kOptions.alpha));
  const double upper = std::log((1.0 - kOptions.beta) / kOptions.alpha);
  const double success = std::log(p1 / p0), failure = std::log((1.0 - p1) / (1.0 - p0));
  std::vector<double> alive = {1.0};  // by failures so far
  double accepted_null = 0.0, remaining = 1.0;
  for (int n = 1; remaining > 1e-13; ++n) {
    std::vector<double> next(alive.size() + 1, 0.0);
    for (size_t f = 0; f < alive.size(); ++f) {
      next[f] += alive[f] * probability;
      next[f + 1] += alive[f] * (1.0 - probability);
    }
    remaining = 0.0;
    for (size_t f = 0; f < next.size(); ++f) {
      const double ratio = static_cast<double>(n - static_cast<int>(f)) * success + f * failure;
      if (ratio <= lower) {
        accepted_null += next[f];
        next[f] = 0.0;
      } else if (ratio >= upper) {
        next[f] = 0.0;
      }
      remaining += next[f];
    }
    alive = std::move(next);
  }
  return accepted_null;
}

// The simulated decisions follow the exact operating characteristic within sampling error
// (3 standard errors of 4000 runs), and the exact error rates meet Wald's bounds
// α' ≤ α / (1 − β) and β' ≤ β / (1 − α).
TEST(SequentialProbabilityRatioTest, OperatingCharacteristicIsWaldsExactly) {
  constexpr int kRuns = 4000;
  for (const double p : {0.97, 0.95, 0.92, 0.9, 0.88, 0.85, 0.8}) {
    const double exact = exact_accept_null(p);
    const double simulated = simulate(p, kRuns, static_cast<uint64_t>(1000 * p)).accept_null;
    const double standard_error = std::sqrt(std::max(exact * (1.0 - exact), 1e-4) / kRuns);
    EXPECT_NEAR(simulated, exact, 3.0 * standard_error) << "p = " << p;
  }
  const double alpha = 1.0 - exact_accept_null(kOptions.threshold + kOptions.indifference);
  const double beta = exact_accept_null(kOptions.threshold - kOptions.indifference);
  EXPECT_LE(alpha, kOptions.alpha / (1.0 - kOptions.beta));
  EXPECT_LE(beta, kOptions.beta / (1.0 - kOptions.alpha));
  // Far from the indifference region the right answer is nearly certain.
  EXPECT_GT(simulate(0.99, 2000, 3).accept_null, 0.999);
  EXPECT_GT(simulate(0.6, 2000, 4).accept_alternative, 0.999);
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

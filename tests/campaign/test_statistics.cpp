#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "campaign/statistics.hpp"

namespace handover {
namespace {

constexpr double kTolerance = 1e-5;

TEST(ClopperPearson, MatchesPublishedValues) {
  ProbabilityInterval a = clopper_pearson_interval(3, 10, 0.95);
  EXPECT_NEAR(a.lower, 0.066739, kTolerance);
  EXPECT_NEAR(a.upper, 0.652453, kTolerance);
  ProbabilityInterval b = clopper_pearson_interval(95, 100, 0.95);
  EXPECT_NEAR(b.lower, 0.887164, kTolerance);
  EXPECT_NEAR(b.upper, 0.983575, kTolerance);
}

TEST(ClopperPearson, EdgesHaveClosedForms) {
  // k = 0: upper = 1 - (α/2)^(1/n); k = n: lower = (α/2)^(1/n).
  ProbabilityInterval none = clopper_pearson_interval(0, 20, 0.95);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, 0.168433, kTolerance);
  EXPECT_NEAR(none.upper, 1.0 - std::pow(0.025, 1.0 / 20.0), 1e-12);
  ProbabilityInterval all = clopper_pearson_interval(20, 20, 0.95);
  EXPECT_EQ(all.upper, 1.0);
  EXPECT_NEAR(all.lower, std::pow(0.025, 1.0 / 20.0), 1e-12);
}

TEST(ClopperPearson, IsSymmetricUnderSwappingSuccessesAndFailures) {
  ProbabilityInterval a = clopper_pearson_interval(7, 40, 0.99);
  ProbabilityInterval b = clopper_pearson_interval(33, 40, 0.99);
  EXPECT_NEAR(a.lower, 1.0 - b.upper, 1e-12);
  EXPECT_NEAR(a.upper, 1.0 - b.lower, 1e-12);
}

TEST(ClopperPearson, RejectsInvalidInput) {
  EXPECT_THROW(clopper_pearson_interval(1, 0, 0.95), std::invalid_argument);
  EXPECT_THROW(clopper_pearson_interval(5, 4, 0.95), std::invalid_argument);
  EXPECT_THROW(clopper_pearson_interval(2, 4, 1.0), std::invalid_argument);
}

TEST(Wilson, MatchesPublishedValues) {
  // k = 3, n = 10, z = 1.959964: Newcombe (1998), method 3.
  ProbabilityInterval a = wilson_interval(3, 10, 0.95);
  EXPECT_NEAR(a.lower, 0.107789, kTolerance);
  EXPECT_NEAR(a.upper, 0.603222, kTolerance);
  ProbabilityInterval none = wilson_interval(0, 20, 0.95);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, 0.161125, kTolerance);  // z²/(n + z²)
}

TEST(MeanConfidenceInterval, UsesStudentT) {
  // Mean 3, sample standard deviation √2.5, t(0.975; 4) = 2.776445.
  MeanInterval interval = mean_confidence_interval({1, 2, 3, 4, 5}, 0.95);
  EXPECT_DOUBLE_EQ(interval.mean, 3.0);
  const double half_width = 2.776445105 * std::sqrt(2.5 / 5.0);
  EXPECT_NEAR(interval.lower, 3.0 - half_width, 1e-8);
  EXPECT_NEAR(interval.upper, 3.0 + half_width, 1e-8);
  // t(0.995; 1) = 63.656741: two values 0 and 2 give mean 1, standard error 1.
  MeanInterval pair = mean_confidence_interval({0, 2}, 0.99);
  EXPECT_NEAR(pair.upper - pair.mean, 63.6567411, 1e-6);
  EXPECT_THROW(mean_confidence_interval({1.0}, 0.95), std::invalid_argument);
}

// Fed one value at a time it gives the batch interval (the same mean, the spread to round-off),
// also for values far from zero, where a sum of squares would cancel.
TEST(MeanConfidenceInterval, RunningMeanEqualsTheBatchInterval) {
  std::vector<double> values;
  RunningMean running;
  for (int i = 0; i < 1000; ++i) {
    values.push_back(1e6 + std::sin(0.37 * i));
    running.add(values.back());
  }
  const MeanInterval batch = mean_confidence_interval(values, 0.95);
  const MeanInterval streamed = running.interval(0.95);
  EXPECT_EQ(running.count(), 1000u);
  EXPECT_EQ(streamed.mean, batch.mean);
  EXPECT_NEAR(streamed.upper - streamed.mean, batch.upper - batch.mean,
              1e-9 * (batch.upper - batch.mean));
  RunningMean one;
  one.add(1.0);
  EXPECT_THROW(one.interval(0.95), std::invalid_argument);
}

// Fisher's tea-tasting table [[3, 1], [1, 3]]: one-sided p = (C(4,0)C(4,4) + C(4,1)C(4,3)) /
// C(8,4).
TEST(TwoProportions, FisherExactMatchesTheHypergeometricTail) {
  EXPECT_NEAR(fisher_exact_p_worse(3, 4, 1, 4), 17.0 / 70.0, 1e-12);
  EXPECT_NEAR(fisher_exact_p_worse(1, 4, 3, 4), 69.0 / 70.0, 1e-12);  // the other tail, and 1/70
  EXPECT_NEAR(fisher_exact_p_worse(200, 200, 200, 200), 1.0, 1e-12);
  // All of B's successes at the lowest count the margins allow: the tail is one term.
  EXPECT_NEAR(fisher_exact_p_worse(4, 4, 0, 4), 1.0 / 70.0, 1e-12);
  EXPECT_LT(fisher_exact_p_worse(9900, 10000, 9800, 10000), 1e-5);
}

// Newcombe (1998), Table II, example (a): 56/70 against 48/80, method 10: 0.0524 to 0.3339.
TEST(TwoProportions, NewcombeIntervalMatchesThePublishedExample) {
  const ProbabilityInterval d = newcombe_difference_interval(48, 80, 56, 70, 0.95);
  EXPECT_NEAR(d.lower, 0.0524, 5e-5);
  EXPECT_NEAR(d.upper, 0.3339, 5e-5);
}

// Two samples of 4: means 2.5 and 6.5, variances 5/3 each, so se = √(5/6), dof = 6,
// t(0.975; 6) = 2.446912, and t = 4/√(5/6) = 4.38178 has upper tail 0.0023296 at 6 dof.
TEST(TwoSamples, WelchMatchesTheClosedForm) {
  const WelchComparison w = welch_comparison({1, 2, 3, 4}, {5, 6, 7, 8}, 0.95);
  EXPECT_DOUBLE_EQ(w.difference, 4.0);
  EXPECT_NEAR(w.upper - w.difference, 2.446912 * std::sqrt(5.0 / 6.0), 1e-6);
  EXPECT_NEAR(w.p_larger, 0.0023296, 1e-6);
  EXPECT_NEAR(welch_comparison({5, 6, 7, 8}, {1, 2, 3, 4}, 0.95).p_larger, 1.0 - 0.0023296, 1e-6);
}

TEST(MultipleTesting, HolmStepsDown) {
  // α = 0.05 over 4: 0.01 ≤ 0.0125, 0.015 ≤ 0.0167, 0.03 > 0.025 stops.
  EXPECT_EQ(holm_rejections({0.03, 0.01, 0.2, 0.015}, 0.05),
            (std::vector<bool>{false, true, false, true}));
  EXPECT_EQ(holm_rejections({0.04, 0.04}, 0.05), (std::vector<bool>{false, false}));
}

TEST(SampleSize, HoeffdingMatchesClosedForm) {
  // ln(2/0.05) / (2 · 0.01²) = 18444.4
  EXPECT_EQ(hoeffding_sample_size(0.01, 0.95), 18445u);
  // ln(2/0.01) / (2 · 0.05²) = 1059.66
  EXPECT_EQ(hoeffding_sample_size(0.05, 0.99), 1060u);
  EXPECT_THROW(hoeffding_sample_size(0.0, 0.95), std::invalid_argument);
}

TEST(SampleSize, ClopperPearsonIsTheSmallestSufficientN) {
  for (double half_width : {0.1, 0.05, 0.02}) {
    for (double confidence : {0.9, 0.95, 0.99}) {
      const uint64_t n = clopper_pearson_sample_size(half_width, confidence);
      EXPECT_LE(clopper_pearson_interval(n / 2, n, confidence).half_width(), half_width);
      EXPECT_GT(clopper_pearson_interval((n - 1) / 2, n - 1, confidence).half_width(), half_width);
      // Between the normal approximation z²/(4ε²) and the Hoeffding bound.
      const double z = confidence == 0.9 ? 1.644854 : confidence == 0.95 ? 1.959964 : 2.575829;
      EXPECT_GE(static_cast<double>(n), z * z / (4.0 * half_width * half_width));
      EXPECT_LT(n, hoeffding_sample_size(half_width, confidence));
    }
  }
}

TEST(SampleSize, ClopperPearsonWorstCaseHalfWidthShrinksWithN) {
  // The bisection in clopper_pearson_sample_size relies on this.
  double previous = 1.0;
  for (uint64_t n = 1; n <= 3000; ++n) {
    const double half_width = clopper_pearson_interval(n / 2, n, 0.95).half_width();
    ASSERT_LT(half_width, previous) << "n = " << n;
    previous = half_width;
  }
}

// All n trials held: the lower bound is (α/2)^(1/n), at least 0.99 from n = ⌈ln 0.025 / ln 0.99⌉
// = ⌈367.04⌉ on. None held: the upper bound 1 − (α/2)^(1/n) is below 0.1 from n = ⌈35.01⌉ on.
TEST(TrialsToDecide, MatchClosedFormsAtTheEdges) {
  EXPECT_EQ(clopper_pearson_trials_to_decide(1.0, 0.99, 0.95), 368u);
  EXPECT_EQ(clopper_pearson_trials_to_decide(0.0, 0.1, 0.95), 36u);
}

// At rate 1/2 the successes are whole at even n, where the real interval is the campaign's own:
// the answer lies within two of the first even n whose interval excludes the threshold.
TEST(TrialsToDecide, AgreeWithAScanOfTheCampaignsIntervals) {
  for (double threshold : {0.3, 0.45, 0.6, 0.58}) {
    uint64_t scanned = 2;
    auto decided = [&](uint64_t n) {
      const ProbabilityInterval interval = clopper_pearson_interval(n / 2, n, 0.95);
      return threshold < 0.5 ? interval.lower >= threshold : interval.upper < threshold;
    };
    while (!decided(scanned)) scanned += 2;
    const std::optional<uint64_t> found = clopper_pearson_trials_to_decide(0.5, threshold, 0.95);
    ASSERT_TRUE(found.has_value()) << threshold;
    EXPECT_LE(*found, scanned) << threshold;
    EXPECT_GE(*found + 2, scanned) << threshold;
  }
}

TEST(TrialsToDecide, NoneWhenTheRateIsTheThresholdOrTheGapTooSmall) {
  EXPECT_FALSE(clopper_pearson_trials_to_decide(0.96, 0.96, 0.95).has_value());
  EXPECT_FALSE(clopper_pearson_trials_to_decide(1.0, 1.0, 0.95).has_value());
  // About z²/4 / 1e-18 ≈ 1e18 trials, beyond the 2⁴⁰ it searches.
  EXPECT_FALSE(clopper_pearson_trials_to_decide(0.5, 0.5 + 1e-9, 0.95).has_value());
  EXPECT_THROW(clopper_pearson_trials_to_decide(0.5, 1.5, 0.95), std::invalid_argument);
  EXPECT_THROW(clopper_pearson_trials_to_decide(0.5, std::nan(""), 0.95), std::invalid_argument);
}

// Mean 3, s = √2.5 (the values 1..5): within 1 of the mean from n = 13 on, t(0.975; 12) √2.5 /
// √13 = 0.955 (at 12: 1.005); within 0.5 from n = 41 (0.4991; at 40: 0.5057).
TEST(TrialsToDecide, OfAMeanAreWhereItsStudentTIntervalLeavesTheThreshold) {
  const double deviation = std::sqrt(2.5);
  EXPECT_EQ(student_t_trials_to_decide(3.0, deviation, 4.0, 0.95), 13u);
  EXPECT_EQ(student_t_trials_to_decide(3.0, deviation, 2.0, 0.95), 13u);
  EXPECT_EQ(student_t_trials_to_decide(3.0, deviation, 3.5, 0.95), 41u);
  EXPECT_EQ(student_t_trials_to_decide(3.0, 0.0, 3.5, 0.95), 2u);  // no spread: two values
  EXPECT_FALSE(student_t_trials_to_decide(3.0, deviation, 3.0, 0.95).has_value());
}

TEST(TrialsToDecide, TheBoundsAtAFixedRateCloseInWithN) {
  // The bisection in clopper_pearson_trials_to_decide relies on this.
  double previous_lower = 0.0, previous_upper = 1.0;
  for (uint64_t n = 2; n <= 3000; n += 2) {
    const ProbabilityInterval interval = clopper_pearson_interval(n / 2, n, 0.95);
    ASSERT_GT(interval.lower, previous_lower) << "n = " << n;
    ASSERT_LT(interval.upper, previous_upper) << "n = " << n;
    previous_lower = interval.lower;
    previous_upper = interval.upper;
  }
}

}  // namespace
}  // namespace handover

namespace handover {
namespace {

// Issue 25, finding 4: two trials gave "missed 17.64 % [0.00, 241.74]".
TEST(MeanInterval, ClippedToTheSupport) {
  const MeanInterval wide = mean_confidence_interval({0.0, 35.28}, 0.95);
  ASSERT_GT(wide.upper, 100.0);
  ASSERT_LT(wide.lower, 0.0);
  const MeanInterval cut = clip_to_support(wide, 0.0, 100.0);
  EXPECT_EQ(cut.lower, 0.0);
  EXPECT_EQ(cut.upper, 100.0);
  EXPECT_EQ(cut.mean, wide.mean);
}

}  // namespace
}  // namespace handover

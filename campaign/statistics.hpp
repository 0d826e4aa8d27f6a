#pragma once
// Confidence intervals and sample-size plans for Monte-Carlo estimates of a property's
// satisfaction probability p (successes k out of n independent trials), and a confidence
// interval for a mean (the mean-of-percentages plots).
#include <cstdint>
#include <optional>
#include <vector>

namespace handover {

struct ProbabilityInterval {
  double lower = 0.0;
  double upper = 1.0;
  double half_width() const { return 0.5 * (upper - lower); }
};

// Clopper-Pearson "exact" two-sided interval: coverage is at least `confidence` for every p.
// With α = 1 - confidence, lower = B⁻¹(α/2; k, n-k+1), upper = B⁻¹(1-α/2; k+1, n-k), where B⁻¹
// is the inverse regularised incomplete beta function; lower = 0 at k = 0, upper = 1 at k = n.
ProbabilityInterval clopper_pearson_interval(uint64_t successes, uint64_t trials,
                                             double confidence);

// Wilson score interval: shorter than Clopper-Pearson, coverage close to nominal on average.
ProbabilityInterval wilson_interval(uint64_t successes, uint64_t trials, double confidence);

struct MeanInterval {
  double mean = 0.0;
  double lower = 0.0;
  double upper = 0.0;
};

// z(1-α/2), the two-sided standard normal quantile of a confidence level.
double normal_quantile(double confidence);

// mean ± t(1-α/2; n-1)·s/√n with the Student t quantile; needs at least two values.
MeanInterval mean_confidence_interval(const std::vector<double>& values, double confidence);

// The same over values fed one at a time, without keeping them: the mean as their sum over n
// (as above, so equal to it for values fed in the same order), the spread by Welford's update.
class RunningMean {
 public:
  void add(double value);
  uint64_t count() const { return count_; }
  double mean() const { return sum_ / static_cast<double>(count_); }
  MeanInterval interval(double confidence) const;  // needs at least two values

 private:
  uint64_t count_ = 0;
  double sum_ = 0.0;
  double welford_mean_ = 0.0;
  double squared_deviations_ = 0.0;
};

// The interval cut to the support [low, high] of the quantity (a percentage: [0, 100]): the
// Student-t interval assumes normal means and, with few values, can reach outside it.
MeanInterval clip_to_support(MeanInterval interval, double low, double high);

// Two campaigns' success probabilities, A's s_a of n_a and B's s_b of n_b: an interval for
// p_b − p_a at `confidence` (Newcombe's hybrid score interval from the two Wilson intervals,
// Statistics in Medicine 17, 1998, method 10; good coverage also near 0 and 1).
ProbabilityInterval newcombe_difference_interval(uint64_t successes_a, uint64_t trials_a,
                                                 uint64_t successes_b, uint64_t trials_b,
                                                 double confidence);

// Fisher's exact test, one-sided: the probability, given the total successes, that B has at
// most s_b of them (small: B is worse than A). Swap A and B for "B is better".
double fisher_exact_p_worse(uint64_t successes_a, uint64_t trials_a, uint64_t successes_b,
                            uint64_t trials_b);

// Welch's two-sample comparison of means (unequal variances): an interval for mean_b − mean_a at
// `confidence` and the one-sided p-value of mean_b > mean_a (small: B's values are larger).
struct WelchComparison {
  double difference = 0.0;
  double lower = 0.0, upper = 0.0;
  double p_larger = 1.0;
};
WelchComparison welch_comparison(const std::vector<double>& a, const std::vector<double>& b,
                                 double confidence);

// Holm's step-down procedure: which of the p-values are rejected with the family-wise error
// rate at most `alpha`.
std::vector<bool> holm_rejections(const std::vector<double>& p_values, double alpha);

// Trials so that P(|p̂ - p| > ε) ≤ δ for every p, by Chernoff-Hoeffding:
// n = ⌈ln(2/δ) / (2ε²)⌉ with δ = 1 - confidence.
uint64_t hoeffding_sample_size(double half_width, double confidence);

// Smallest n whose Clopper-Pearson interval at the worst case k = ⌊n/2⌋ has half-width ≤ ε.
// Smaller than the Hoeffding n (≈ z²/(4ε²) instead of ln(2/δ)/(2ε²)).
uint64_t clopper_pearson_sample_size(double half_width, double confidence);

// Smallest n whose Clopper-Pearson interval, were the successes the fraction `rate` of n (as a
// real number, so the bounds grow smoothly with n), lies on rate's side of `threshold`: its lower
// bound at least the threshold when rate > threshold, its upper bound below it when rate <
// threshold. The trials that would likely decide "p ≥ threshold" if the observed rate held.
// None when no number of trials would (rate = threshold) or it would take over 2⁴⁰ (10¹²).
std::optional<uint64_t> clopper_pearson_trials_to_decide(double rate, double threshold,
                                                         double confidence);

// The same for a mean: the smallest n ≥ 2 whose Student-t interval, were the values' mean and
// standard deviation to stay `mean` and `deviation`, lies on the mean's side of `threshold`
// (t(1-α/2; n-1)·s/√n ≤ |mean - threshold|). None when mean = threshold or it would take
// over 2⁴⁰.
std::optional<uint64_t> student_t_trials_to_decide(double mean, double deviation, double threshold,
                                                   double confidence);

}  // namespace handover

#include "campaign/statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace handover {
namespace {

void check_confidence(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument("confidence must lie in (0, 1), got " + std::to_string(confidence));
  }
}

void check_counts(uint64_t successes, uint64_t trials) {
  if (trials == 0) throw std::invalid_argument("an interval needs at least one trial");
  if (successes > trials) {
    throw std::invalid_argument("successes (" + std::to_string(successes) + ") exceed trials (" +
                                std::to_string(trials) + ")");
  }
}

void check_half_width(double half_width) {
  if (!(half_width > 0.0 && half_width < 0.5)) {
    throw std::invalid_argument("half-width must lie in (0, 0.5), got " +
                                std::to_string(half_width));
  }
}

// z(1-α/2), the two-sided standard normal quantile.
double normal_quantile(double confidence) {
  return boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * confidence);
}

// The Clopper-Pearson bounds for k successes in n trials, k real in [0, n].
ProbabilityInterval clopper_pearson_bounds(double k, double n, double confidence) {
  const double alpha = 1.0 - confidence;
  ProbabilityInterval interval;
  if (k > 0.0) interval.lower = boost::math::ibeta_inv(k, n - k + 1.0, alpha / 2.0);
  if (k < n) interval.upper = boost::math::ibeta_inv(k + 1.0, n - k, 1.0 - alpha / 2.0);
  return interval;
}

// The smallest n ≥ 1 at which `enough` holds, for a condition that, once it holds, holds for
// every larger n; none if it does not hold at `limit`. Doubles from `start` past the answer,
// then bisects between a failing and a passing n.
std::optional<uint64_t> smallest_sufficient(const std::function<bool(uint64_t)>& enough,
                                            uint64_t start, uint64_t limit) {
  uint64_t passing = std::clamp<uint64_t>(start, 2, limit);
  while (!enough(passing)) {
    if (passing == limit) return std::nullopt;
    passing = std::min(limit, 2 * passing);
  }
  uint64_t failing = 1;
  if (enough(failing)) return failing;
  while (passing - failing > 1) {
    const uint64_t middle = failing + (passing - failing) / 2;
    (enough(middle) ? passing : failing) = middle;
  }
  return passing;
}

MeanInterval student_t_interval(double n, double mean, double squared_deviations,
                                double confidence) {
  check_confidence(confidence);
  if (n < 2.0)
    throw std::invalid_argument("a confidence interval of a mean needs at least two values");
  const double standard_error = std::sqrt(squared_deviations / (n - 1.0) / n);
  const double t = boost::math::quantile(boost::math::students_t(n - 1.0), 0.5 + 0.5 * confidence);
  return {mean, mean - t * standard_error, mean + t * standard_error};
}

}  // namespace

ProbabilityInterval clopper_pearson_interval(uint64_t successes, uint64_t trials,
                                             double confidence) {
  check_confidence(confidence);
  check_counts(successes, trials);
  return clopper_pearson_bounds(static_cast<double>(successes), static_cast<double>(trials),
                                confidence);
}

ProbabilityInterval wilson_interval(uint64_t successes, uint64_t trials, double confidence) {
  check_confidence(confidence);
  check_counts(successes, trials);
  const double z = normal_quantile(confidence);
  const auto n = static_cast<double>(trials);
  const double estimate = static_cast<double>(successes) / n;
  const double denominator = 1.0 + z * z / n;
  const double centre = (estimate + z * z / (2.0 * n)) / denominator;
  const double spread =
      z / denominator * std::sqrt(estimate * (1.0 - estimate) / n + z * z / (4.0 * n * n));
  // Clamped so rounding never puts a bound a hair outside [0, 1].
  return {std::max(0.0, centre - spread), std::min(1.0, centre + spread)};
}

MeanInterval mean_confidence_interval(const std::vector<double>& values, double confidence) {
  const auto n = static_cast<double>(values.size());
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  double squares = 0.0;
  for (double value : values) squares += (value - mean) * (value - mean);
  return student_t_interval(n, mean, squares, confidence);
}

void RunningMean::add(double value) {
  ++count_;
  sum_ += value;
  const double deviation = value - welford_mean_;
  welford_mean_ += deviation / static_cast<double>(count_);
  squared_deviations_ += deviation * (value - welford_mean_);
}

MeanInterval RunningMean::interval(double confidence) const {
  return student_t_interval(static_cast<double>(count_), count_ ? mean() : 0.0, squared_deviations_,
                            confidence);
}

uint64_t hoeffding_sample_size(double half_width, double confidence) {
  check_confidence(confidence);
  check_half_width(half_width);
  const double delta = 1.0 - confidence;
  return static_cast<uint64_t>(std::ceil(std::log(2.0 / delta) / (2.0 * half_width * half_width)));
}

uint64_t clopper_pearson_sample_size(double half_width, double confidence) {
  check_confidence(confidence);
  check_half_width(half_width);
  const auto narrow_enough = [&](uint64_t trials) {
    return clopper_pearson_interval(trials / 2, trials, confidence).half_width() <= half_width;
  };
  // The worst-case half-width shrinks with n; the Hoeffding n is a passing start in practice.
  return *smallest_sufficient(narrow_enough, hoeffding_sample_size(half_width, confidence),
                              std::numeric_limits<uint64_t>::max() / 2);
}

std::optional<uint64_t> clopper_pearson_trials_to_decide(double rate, double threshold,
                                                         double confidence) {
  check_confidence(confidence);
  if (!(rate >= 0.0 && rate <= 1.0 && threshold >= 0.0 && threshold <= 1.0)) {
    throw std::invalid_argument("a rate and a threshold must lie in [0, 1], got " +
                                std::to_string(rate) + " and " + std::to_string(threshold));
  }
  if (rate == threshold) return std::nullopt;  // the interval always holds the rate
  const auto decided = [&](uint64_t trials) {
    const auto n = static_cast<double>(trials);
    const ProbabilityInterval interval = clopper_pearson_bounds(rate * n, n, confidence);
    return rate > threshold ? interval.lower >= threshold : interval.upper < threshold;
  };
  // As n grows the bounds close in on the rate, so once decided it stays decided.
  return smallest_sufficient(decided, 2, uint64_t{1} << 40);
}

MeanInterval clip_to_support(MeanInterval interval, double low, double high) {
  interval.lower = std::clamp(interval.lower, low, high);
  interval.upper = std::clamp(interval.upper, low, high);
  return interval;
}

}  // namespace handover

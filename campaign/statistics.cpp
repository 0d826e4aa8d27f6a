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

double normal_quantile(double confidence) {
  return boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * confidence);
}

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

ProbabilityInterval newcombe_difference_interval(uint64_t successes_a, uint64_t trials_a,
                                                 uint64_t successes_b, uint64_t trials_b,
                                                 double confidence) {
  const ProbabilityInterval a = wilson_interval(successes_a, trials_a, confidence);
  const ProbabilityInterval b = wilson_interval(successes_b, trials_b, confidence);
  const double pa = static_cast<double>(successes_a) / trials_a;
  const double pb = static_cast<double>(successes_b) / trials_b;
  const double difference = pb - pa;
  return {difference - std::hypot(pb - b.lower, a.upper - pa),
          difference + std::hypot(b.upper - pb, pa - a.lower)};
}

double fisher_exact_p_worse(uint64_t successes_a, uint64_t trials_a, uint64_t successes_b,
                            uint64_t trials_b) {
  check_counts(successes_a, trials_a);
  check_counts(successes_b, trials_b);
  // B's successes given the total are hypergeometric: k of the K successes fall in B's n_b of
  // the N trials. The lower tail, summed in logs from its largest term down.
  const double N = static_cast<double>(trials_a + trials_b);
  const double K = static_cast<double>(successes_a + successes_b);
  const double n = static_cast<double>(trials_b);
  auto log_pmf = [&](double k) {
    return std::lgamma(K + 1) - std::lgamma(k + 1) - std::lgamma(K - k + 1) +
           std::lgamma(N - K + 1) - std::lgamma(n - k + 1) - std::lgamma(N - K - n + k + 1) -
           (std::lgamma(N + 1) - std::lgamma(n + 1) - std::lgamma(N - n + 1));
  };
  const double lowest = std::max(0.0, n - (N - K));
  double p = 0.0;
  for (double k = static_cast<double>(successes_b); k >= lowest; k -= 1.0) {
    const double term = std::exp(log_pmf(k));
    p += term;
    if (term < 1e-17 * p) break;  // the tail left is negligible: terms fall geometrically here
  }
  return std::min(p, 1.0);
}

WelchComparison welch_comparison(const std::vector<double>& a, const std::vector<double>& b,
                                 double confidence) {
  check_confidence(confidence);
  if (a.size() < 2 || b.size() < 2)
    throw std::invalid_argument("a two-sample comparison needs at least two values on each side");
  auto moments = [](const std::vector<double>& v) {
    const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    double squares = 0.0;
    for (double x : v) squares += (x - mean) * (x - mean);
    return std::pair{mean,
                     squares / static_cast<double>(v.size() - 1) / static_cast<double>(v.size())};
  };
  const auto [mean_a, se2_a] = moments(a);
  const auto [mean_b, se2_b] = moments(b);
  WelchComparison result;
  result.difference = mean_b - mean_a;
  const double se2 = se2_a + se2_b;
  if (se2 == 0.0) {
    result.lower = result.upper = result.difference;
    result.p_larger = result.difference > 0.0 ? 0.0 : 1.0;
    return result;
  }
  // Welch-Satterthwaite degrees of freedom.
  const double dof = se2 * se2 /
                     (se2_a * se2_a / static_cast<double>(a.size() - 1) +
                      se2_b * se2_b / static_cast<double>(b.size() - 1));
  const boost::math::students_t t(dof);
  const double half = boost::math::quantile(t, 0.5 + 0.5 * confidence) * std::sqrt(se2);
  result.lower = result.difference - half;
  result.upper = result.difference + half;
  result.p_larger =
      boost::math::cdf(boost::math::complement(t, result.difference / std::sqrt(se2)));
  return result;
}

std::vector<bool> holm_rejections(const std::vector<double>& p_values, double alpha) {
  std::vector<size_t> order(p_values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t i, size_t j) { return p_values[i] < p_values[j]; });
  std::vector<bool> rejected(p_values.size(), false);
  const double m = static_cast<double>(p_values.size());
  for (size_t rank = 0; rank < order.size(); ++rank) {
    if (p_values[order[rank]] > alpha / (m - static_cast<double>(rank))) break;
    rejected[order[rank]] = true;
  }
  return rejected;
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

std::optional<uint64_t> student_t_trials_to_decide(double mean, double deviation, double threshold,
                                                   double confidence) {
  check_confidence(confidence);
  if (!(std::isfinite(mean) && std::isfinite(threshold) && deviation >= 0.0))
    throw std::invalid_argument(
        "a mean and a threshold must be finite and a deviation not "
        "negative");
  if (mean == threshold) return std::nullopt;  // the interval always holds the mean
  const auto decided = [&](uint64_t trials) {
    if (trials < 2) return false;  // no interval of one value
    const auto n = static_cast<double>(trials);
    const double t =
        boost::math::quantile(boost::math::students_t(n - 1.0), 0.5 + 0.5 * confidence);
    return t * deviation / std::sqrt(n) <= std::abs(mean - threshold);
  };
  // Both t and 1/√n fall as n grows, so once decided it stays decided.
  return smallest_sufficient(decided, 2, uint64_t{1} << 40);
}

MeanInterval clip_to_support(MeanInterval interval, double low, double high) {
  interval.lower = std::clamp(interval.lower, low, high);
  interval.upper = std::clamp(interval.upper, low, high);
  return interval;
}

}  // namespace handover

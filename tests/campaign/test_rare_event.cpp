#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "campaign/rare_event.hpp"
#include "core/random.hpp"

namespace handover {
namespace {

// P(Z > a) for a standard normal Z.
double upper_tail(double a) { return 0.5 * std::erfc(a / std::sqrt(2.0)); }

std::vector<RareEventInput> normals(int d) {
  std::vector<RareEventInput> inputs;
  for (int k = 0; k < d; ++k) inputs.push_back({"z" + std::to_string(k), {}});
  return inputs;
}

// Fails when every coordinate exceeds `a`: P = upper_tail(a)^d, robustness max_k (a − z_k).
BatchScore corner(double a) {
  return [a](const std::vector<std::vector<double>>& points, uint64_t) {
    std::vector<double> scores;
    for (const std::vector<double>& z : points) {
      double r = -std::numeric_limits<double>::infinity();
      for (double zk : z) r = std::max(r, a - zk);
      scores.push_back(r);
    }
    return scores;
  };
}

TEST(RareEvent, EstimatesAOneInTenThousandCornerWithFarFewerRunsThanMonteCarlo) {
  const double a = 2.3263478740408408;  // upper_tail(a) = 0.01, so p = 1e-4 in two dimensions
  const double truth = upper_tail(a) * upper_tail(a);
  RareEventOptions options;
  options.seed = 7;
  const RareEventSummary s = estimate_rare_event_probability(normals(2), corner(a), options);
  EXPECT_TRUE(s.reached_failures);
  EXPECT_LE(s.lower, truth) << "seed " << options.seed;
  EXPECT_GE(s.upper, truth) << "seed " << options.seed;
  EXPECT_LT(s.relative_half_width, 0.2);
  // Plain Monte Carlo needs z²(1 − p)/(p h²) runs for relative half-width h.
  EXPECT_LT(10.0 * static_cast<double>(s.simulations), s.plain_monte_carlo_simulations);
  EXPECT_EQ(s.simulations, s.stages.size() * options.samples_per_stage + options.final_samples);
  EXPECT_GT(s.final_failures, 100u);
  // The fit moved toward the corner (a, a).
  EXPECT_GT(s.stages.back().density[0].mean, 1.5);
  EXPECT_GT(s.stages.back().density[1].mean, 1.5);
}

// The interval is an interval: over seeds, its coverage is near its confidence.
TEST(RareEvent, IntervalCoversTheTruthAtItsConfidenceOverSeeds) {
  const double a = 2.0;
  const double truth = std::pow(upper_tail(a), 3);  // 1.0e-5 in three dimensions
  RareEventOptions options;
  options.samples_per_stage = 500;
  options.final_samples = 1000;
  int covered = 0;
  const int seeds = 200;
  for (int seed = 1; seed <= seeds; ++seed) {
    options.seed = seed;
    const RareEventSummary s = estimate_rare_event_probability(normals(3), corner(a), options);
    covered += s.lower <= truth && truth <= s.upper ? 1 : 0;
  }
  // 95 % nominal; 200 seeds put a binomial's 99.9 % range at about [0.90, 0.99].
  EXPECT_GE(covered, 180);
  EXPECT_LE(covered, 198);
}

// The simulation's own randomness, drawn per sample index, is averaged over, not steered.
TEST(RareEvent, AveragesOverTheRandomnessItDoesNotSteer) {
  const double a = 3.090232306167813;  // upper_tail(a) = 1e-3
  const BatchScore half_the_time = [a](const std::vector<std::vector<double>>& points,
                                       uint64_t first) {
    std::vector<double> scores;
    for (size_t i = 0; i < points.size(); ++i) {
      RandomStream coin(99, first + i, RandomPurpose::sensor_noise);
      // Fails beyond a on heads only; tails keep a margin of 1.
      scores.push_back(coin.uniform(0.0, 1.0) < 0.5 ? a - points[i][0] : 1.0);
    }
    return scores;
  };
  RareEventOptions options;
  options.seed = 3;
  const RareEventSummary s = estimate_rare_event_probability(normals(1), half_the_time, options);
  const double truth = 0.5 * upper_tail(a);
  EXPECT_LE(s.lower, truth);
  EXPECT_GE(s.upper, truth);
  EXPECT_LT(s.relative_half_width, 0.25);
}

// Categories are steered by their own probabilities: a failure in two of four scenarios that
// are not neighbours (0 and 3), behind a fault that comes once in a thousand runs (category 0 of
// the gate). One Gaussian over a scenario index would cover one of the two.
TEST(RareEvent, SteersCategoriesThatAreNotNeighbours) {
  const double a = 1.0;
  const BatchScore score = [a](const std::vector<std::vector<double>>& points, uint64_t) {
    std::vector<double> scores;
    for (const std::vector<double>& x : points) {
      const bool fault = x[0] == 0.0, bad_scenario = x[1] == 0.0 || x[1] == 3.0;
      scores.push_back(fault && bad_scenario ? a - x[2] : 1.0);
    }
    return scores;
  };
  const std::vector<RareEventInput> inputs = {
      {"fault", {0.001, 0.999}}, {"scenario", {0.25, 0.25, 0.25, 0.25}}, {"z", {}}};
  RareEventOptions options;
  options.seed = 5;
  const RareEventSummary s = estimate_rare_event_probability(inputs, score, options);
  const double truth = 0.001 * 0.5 * upper_tail(a);  // 7.9e-5
  EXPECT_TRUE(s.reached_failures);
  EXPECT_LE(s.lower, truth);
  EXPECT_GE(s.upper, truth);
  EXPECT_LT(s.relative_half_width, 0.2);
  const std::vector<double>& scenario = s.stages.back().density[1].probabilities;
  EXPECT_GT(scenario[0], 0.3);
  EXPECT_GT(scenario[3], 0.3);
  EXPECT_GT(s.stages.back().density[0].probabilities[0], 0.9);
}

TEST(RareEvent, AFrequentFailureNeedsOneFittingStage) {
  RareEventOptions options;
  const RareEventSummary s = estimate_rare_event_probability(normals(1), corner(0.0), options);
  ASSERT_EQ(s.stages.size(), 1u);
  EXPECT_EQ(s.stages[0].level, 0.0);
  EXPECT_LE(s.lower, 0.5);
  EXPECT_GE(s.upper, 0.5);
}

TEST(RareEvent, SameSeedSameEstimate) {
  RareEventOptions options;
  options.seed = 11;
  const RareEventSummary a = estimate_rare_event_probability(normals(2), corner(2.0), options);
  const RareEventSummary b = estimate_rare_event_probability(normals(2), corner(2.0), options);
  EXPECT_EQ(a.probability, b.probability);
  EXPECT_EQ(a.simulations, b.simulations);
  options.seed = 12;
  EXPECT_NE(estimate_rare_event_probability(normals(2), corner(2.0), options).probability,
            a.probability);
}

TEST(RareEvent, RefusesWhatItCannotEstimate) {
  const RareEventOptions options;
  EXPECT_THROW(estimate_rare_event_probability(normals(0), corner(1.0), options),
               std::invalid_argument);
  EXPECT_THROW(estimate_rare_event_probability({{"c", {0.5, 0.6}}}, corner(1.0), options),
               std::invalid_argument);
  const BatchScore no_margin = [](const std::vector<std::vector<double>>& points, uint64_t) {
    return std::vector<double>(points.size(), std::numeric_limits<double>::infinity());
  };
  EXPECT_THROW(estimate_rare_event_probability(normals(1), no_margin, options), std::runtime_error);
  const BatchScore nan = [](const std::vector<std::vector<double>>& points, uint64_t) {
    return std::vector<double>(points.size(), std::nan(""));
  };
  EXPECT_THROW(estimate_rare_event_probability(normals(1), nan, options), std::runtime_error);
  RareEventOptions few = options;
  few.samples_per_stage = 10;
  few.elite_share = 0.1;  // one elite: no fit
  EXPECT_THROW(estimate_rare_event_probability(normals(1), corner(1.0), few),
               std::invalid_argument);
}

}  // namespace
}  // namespace handover

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "campaign/falsification.hpp"
#include "campaign/pagmo_falsification.hpp"

namespace handover {
namespace {

const std::vector<Optimiser> kPagmoOptimisers = {
    Optimiser::cmaes, Optimiser::xnes, Optimiser::simulated_annealing,
    Optimiser::de,    Optimiser::sade, Optimiser::pso};

// Fails only within 0.05 of (0.7, 0.2, −0.4) (a ball of 1/10⁴ of the box's volume), with the
// robustness the distance less 0.05: a small failure region uniform sampling rarely hits.
double ball(const std::vector<double>& x) {
  const double d = std::hypot(x[0] - 0.7, x[1] - 0.2, x[2] + 0.4);
  return d - 0.05;
}

const std::vector<FalsificationBound> kBox = {{"a", -1.0, 1.0}, {"b", -1.0, 1.0}, {"c", -1.0, 1.0}};

TEST(PagmoFalsification, EveryOptimiserFindsASmallFailureRegionInsideTheBox) {
  for (Optimiser optimiser : kPagmoOptimisers) {
    FalsificationOptions options;
    options.optimiser = optimiser;
    options.max_evaluations = 1500;
    options.stop_at_failure = true;
    uint64_t outside = 0;
    const FalsificationSummary found = minimise_robustness(
        kBox,
        [&](const std::vector<double>& x) {
          for (size_t i = 0; i < x.size(); ++i)
            outside += x[i] < kBox[i].lower || x[i] > kBox[i].upper;
          return ball(x);
        },
        options);
    EXPECT_TRUE(found.falsified()) << to_string(optimiser) << " " << found.robustness;
    EXPECT_EQ(outside, 0u) << to_string(optimiser);
    ASSERT_TRUE(found.first_failure) << to_string(optimiser);
    EXPECT_LE(found.evaluations, 1500u);
  }
}

TEST(PagmoFalsification, TheSameSeedGivesTheSameSearch) {
  for (Optimiser optimiser : kPagmoOptimisers) {
    FalsificationOptions options;
    options.optimiser = optimiser;
    options.max_evaluations = 60;
    std::vector<std::vector<double>> first, again, other;
    auto recording = [](std::vector<std::vector<double>>& calls) {
      return [&calls](const std::vector<double>& x) {
        calls.push_back(x);
        return ball(x);
      };
    };
    minimise_robustness(kBox, recording(first), options);
    minimise_robustness(kBox, recording(again), options);
    options.seed = 2;
    minimise_robustness(kBox, recording(other), options);
    EXPECT_EQ(first, again) << to_string(optimiser);
    EXPECT_NE(first, other) << to_string(optimiser);
    EXPECT_EQ(first.size(), 60u) << to_string(optimiser);  // every call counts against the budget
  }
}

TEST(PagmoFalsification, InfiniteRobustnessIsKeptButHandedToPagmoAsFinite) {
  // A property without a finite margin: +inf where it holds, −inf in a corner of the box.
  FalsificationOptions options;
  options.optimiser = Optimiser::cmaes;
  options.max_evaluations = 300;
  const FalsificationSummary found = minimise_robustness(
      {{"x", 0.0, 1.0}, {"y", 0.0, 1.0}},
      [](const std::vector<double>& x) {
        return x[0] > 0.8 && x[1] > 0.8 ? -std::numeric_limits<double>::infinity()
                                        : std::numeric_limits<double>::infinity();
      },
      options);
  EXPECT_EQ(found.robustness, -std::numeric_limits<double>::infinity());
  EXPECT_GT(found.best[0], 0.8);
  EXPECT_GT(found.best[1], 0.8);
}

TEST(PagmoFalsification, RejectsAPopulationTooSmall) {
  FalsificationOptions options;
  options.optimiser = Optimiser::sade;
  options.population = 6;
  EXPECT_THROW(minimise_robustness(kBox, ball, options), std::invalid_argument);
}

}  // namespace
}  // namespace handover

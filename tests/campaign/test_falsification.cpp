#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "campaign/falsification.hpp"

namespace handover {
namespace {

// A synthetic property whose robustness is lowest, −0.01, at (0.3, −0.2).
double bowl(const std::vector<double>& x) {
  return (x[0] - 0.3) * (x[0] - 0.3) + std::abs(x[1] + 0.2) - 0.01;
}

TEST(Falsification, FindsTheKnownMinimiserOfASyntheticProperty) {
  const std::vector<FalsificationBound> box = {{"a", -1.0, 1.0}, {"b", -1.0, 1.0}};
  FalsificationOptions options;
  options.max_evaluations = 300;
  const FalsificationSummary found = minimise_robustness(box, bowl, options);
  EXPECT_TRUE(found.falsified());
  EXPECT_NEAR(found.best[0], 0.3, 0.05);
  EXPECT_NEAR(found.best[1], -0.2, 0.005);
  EXPECT_NEAR(found.robustness, -0.01, 0.005);
  EXPECT_LE(found.evaluations, 300u);
  // Seeded: the same search again, another with another seed.
  const FalsificationSummary again = minimise_robustness(box, bowl, options);
  EXPECT_EQ(again.best, found.best);
  options.seed = 2;
  EXPECT_NE(minimise_robustness(box, bowl, options).best, found.best);
}

TEST(Falsification, StaysInTheBoxAndReportsAPropertyThatHolds) {
  // Robustness x + 2 is lowest at the box's lower edge, and positive there: nothing falsified.
  const FalsificationSummary found = minimise_robustness(
      {{"x", 0.0, 1.0}}, [](const std::vector<double>& x) { return x[0] + 2.0; });
  EXPECT_FALSE(found.falsified());
  EXPECT_NEAR(found.best[0], 0.0, 1e-3);
  EXPECT_GE(found.best[0], 0.0);
  EXPECT_THROW(minimise_robustness({{"x", 1.0, 1.0}}, bowl), std::invalid_argument);
}

TEST(Falsification, StopsAtTheFirstFailureWhenAsked) {
  FalsificationOptions options;
  options.stop_at_failure = true;
  options.samples = 50;
  int calls = 0;
  const FalsificationSummary found = minimise_robustness(
      {{"x", 0.0, 1.0}},
      [&](const std::vector<double>& x) {
        ++calls;
        return 0.5 - x[0];
      },
      options);
  EXPECT_TRUE(found.falsified());
  EXPECT_EQ(found.evaluations, static_cast<uint64_t>(calls));
  EXPECT_LT(calls, 50);  // half the draws fail: the first comes long before the 50th
}

TEST(Falsification, CountsTheSimulationsToTheFirstFailureInTheSearchsOrder) {
  // Uniform draws of x in [0, 1] fail where x > 0.9: the first failure is the first such call.
  std::vector<double> calls;
  FalsificationOptions options;
  options.optimiser = Optimiser::uniform;
  options.max_evaluations = 200;
  const FalsificationSummary found = minimise_robustness(
      {{"x", 0.0, 1.0}},
      [&](const std::vector<double>& x) {
        calls.push_back(x[0]);
        return 0.9 - x[0];
      },
      options);
  ASSERT_EQ(calls.size(), 200u);  // uniform spends the whole budget
  const auto first = std::find_if(calls.begin(), calls.end(), [](double x) { return x > 0.9; });
  ASSERT_NE(first, calls.end());
  EXPECT_EQ(found.first_failure, static_cast<uint64_t>(first - calls.begin()) + 1);
  EXPECT_DOUBLE_EQ(found.robustness, 0.9 - *std::max_element(calls.begin(), calls.end()));
}

TEST(Falsification, ABatchEvaluatedInAnyOrderGivesTheSameSearch) {
  const std::vector<FalsificationBound> box = {{"a", -1.0, 1.0}, {"b", -1.0, 1.0}};
  std::vector<size_t> batch_sizes;
  // Evaluated back to front, as threads may finish them; returned in the batch's order.
  auto backwards = [&](const std::vector<std::vector<double>>& points) {
    batch_sizes.push_back(points.size());
    std::vector<double> values(points.size());
    for (size_t i = points.size(); i-- > 0;) values[i] = bowl(points[i]);
    return values;
  };
  for (Optimiser optimiser : all_optimisers()) {
    FalsificationOptions options;
    options.optimiser = optimiser;
    options.max_evaluations = 120;
    batch_sizes.clear();
    const FalsificationSummary batched = minimise_batch_robustness(box, backwards, options);
    const FalsificationSummary serial = minimise_robustness(box, bowl, options);
    EXPECT_EQ(batched.best, serial.best) << to_string(optimiser);
    EXPECT_EQ(batched.first_failure, serial.first_failure) << to_string(optimiser);
    // The global searches spend the budget; compass stops once its step is below tolerance.
    if (optimiser == Optimiser::compass)
      EXPECT_LE(batched.evaluations, 120u);
    else
      EXPECT_EQ(batched.evaluations, 120u) << to_string(optimiser);
    // The first uniform draws (all of compass's 20, every pagmo population's first) are batches.
    EXPECT_EQ(batch_sizes.front(), options.population) << to_string(optimiser);
  }
}

TEST(Falsification, RejectsANaNRobustnessAndUnknownOptimisers) {
  EXPECT_THROW(minimise_robustness({{"x", 0.0, 1.0}},
                                   [](const std::vector<double>&) { return std::nan(""); }),
               std::invalid_argument);
  EXPECT_EQ(parse_optimiser("cmaes"), Optimiser::cmaes);
  try {
    parse_optimiser("cma-es");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'cma-es'; expected one of uniform, compass, cmaes"),
              std::string::npos)
        << e.what();
  }
  for (Optimiser optimiser : all_optimisers())
    EXPECT_EQ(parse_optimiser(to_string(optimiser)), optimiser);
}

}  // namespace
}  // namespace handover

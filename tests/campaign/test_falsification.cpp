#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace handover

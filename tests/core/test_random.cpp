#include <gtest/gtest.h>

#include <cmath>

#include "core/random.hpp"

namespace handover {
namespace {

TEST(RandomStream, SameSeedTrialPurposeGivesSameNumbers) {
  RandomStream a(7, 3, RandomPurpose::sensor_noise), b(7, 3, RandomPurpose::sensor_noise);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.normal(0, 1), b.normal(0, 1));
}

TEST(RandomStream, TrialsAndPurposesAreDistinctStreams) {
  RandomStream a(7, 3, RandomPurpose::sensor_noise), b(7, 4, RandomPurpose::sensor_noise),
      c(7, 3, RandomPurpose::plant_parameters);
  double x = a.uniform(0, 1);
  EXPECT_NE(x, b.uniform(0, 1));
  EXPECT_NE(x, c.uniform(0, 1));
}

TEST(RandomStream, NormalHasRequestedMoments) {
  RandomStream stream(11, 0, RandomPurpose::sensor_noise);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    double x = stream.normal(2.0, 3.0);
    sum += x;
    sum2 += x * x;
  }
  double mean = sum / n, variance = sum2 / n - mean * mean;
  // 5 standard errors: fails for a wrong scale or offset, not by chance.
  EXPECT_NEAR(mean, 2.0, 5 * 3.0 / std::sqrt(n));
  EXPECT_NEAR(variance, 9.0, 5 * 9.0 * std::sqrt(2.0 / n));
}

TEST(RandomStream, UniformStaysInRange) {
  RandomStream stream(1, 2, RandomPurpose::command_timing);
  for (int i = 0; i < 10000; ++i) {
    double x = stream.uniform(-1.5, 2.5);
    EXPECT_GE(x, -1.5);
    EXPECT_LT(x, 2.5);
  }
}

}  // namespace
}  // namespace handover

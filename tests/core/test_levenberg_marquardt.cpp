#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/levenberg_marquardt.hpp"

namespace handover {
namespace {

TEST(LevenbergMarquardt, FindsRosenbrocksMinimum) {
  auto residuals = [](const Eigen::VectorXd& x) {
    Eigen::VectorXd r(2);
    r << 10.0 * (x[1] - x[0] * x[0]), 1.0 - x[0];
    return r;
  };
  const LevenbergMarquardtSummary s = levenberg_marquardt(residuals, Eigen::Vector2d(-1.2, 1.0));
  EXPECT_TRUE(s.converged) << s.BriefReport();
  EXPECT_NEAR(s.parameters[0], 1.0, 1e-6);
  EXPECT_NEAR(s.parameters[1], 1.0, 1e-6);
}

// y = a exp(−b t) + noise: the standard errors match the spread over repeated fits.
TEST(LevenbergMarquardt, StandardErrorsMatchTheScatterOfEstimates) {
  std::mt19937_64 random(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> estimates;
  double reported = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd y(50);
    for (int k = 0; k < 50; ++k) y[k] = 2.0 * std::exp(-0.3 * 0.1 * k) + noise(random);
    auto residuals = [&](const Eigen::VectorXd& x) {
      Eigen::VectorXd r(50);
      for (int k = 0; k < 50; ++k) r[k] = x[0] * std::exp(-x[1] * 0.1 * k) - y[k];
      return r;
    };
    const LevenbergMarquardtSummary s = levenberg_marquardt(residuals, Eigen::Vector2d(1.0, 1.0));
    estimates.push_back(s.parameters[1]);
    reported += s.standard_errors()[1] / 200.0;
  }
  double mean = 0.0, spread = 0.0;
  for (double e : estimates) mean += e / 200.0;
  for (double e : estimates) spread += (e - mean) * (e - mean) / 199.0;
  EXPECT_NEAR(mean, 0.3, 0.01);
  EXPECT_NEAR(reported / std::sqrt(spread), 1.0, 0.15);
}

}  // namespace
}  // namespace handover

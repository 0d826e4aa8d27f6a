#include <gtest/gtest.h>

#include "pha/gpb2.hpp"
#include "pha/imm.hpp"
#include "scalar_model.hpp"

namespace handover {
namespace {

// With one mode the discrete part is trivial even while a command's outcome is pending: IMM and
// GPB2 both reduce to one Kalman filter, here written out for ẋ = 0.5, Qd = R = 1.
TEST(Gpb2, EqualsImmAndAKalmanFilterWithOneMode) {
  const DiscreteModel model =
      discretise(scalar_model({0.5}, Eigen::MatrixXd::Ones(1, 1), Eigen::VectorXd::Ones(1), 4));
  Gpb2Estimator gpb2(model);
  ImmEstimator imm(model);
  const Eigen::VectorXd none(0);
  const std::vector<double> ys = {0.3, 0.1, 1.2, 1.0, 2.4, 2.2, 3.1, 3.9};
  const std::vector<int> commands = {-1, 0, 0, 0, 0, 0, -1, 0};
  gpb2.initialise(Eigen::VectorXd::Constant(1, ys[0]));
  imm.initialise(Eigen::VectorXd::Constant(1, ys[0]));
  double mean = 0.5 * ys[0], variance = 0.5;  // prior N(0, 1) conditioned on y₀
  for (size_t k = 1; k < ys.size(); ++k) {
    gpb2.step(commands[k], none, Eigen::VectorXd::Constant(1, ys[k]));
    imm.step(commands[k], none, Eigen::VectorXd::Constant(1, ys[k]));
    const double predicted_mean = mean + 0.5, predicted_variance = variance + 1.0;
    const double gain = predicted_variance / (predicted_variance + 1.0);
    mean = predicted_mean + gain * (ys[k] - predicted_mean);
    variance = (1.0 - gain) * predicted_variance;
    for (const HybridEstimator* e :
         {static_cast<const HybridEstimator*>(&gpb2), static_cast<const HybridEstimator*>(&imm)}) {
      EXPECT_NEAR(e->estimate().state_mean[0], mean, 1e-12) << e->name() << " step " << k;
      EXPECT_NEAR(e->estimate().state_covariance(0, 0), variance, 1e-12) << e->name();
      EXPECT_NEAR(e->estimate().mode_probabilities[0], 1.0, 1e-12) << e->name();
    }
  }
}

}  // namespace
}  // namespace handover

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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

// GPB2 written out for the scalar model (ẋ = drift of the mode entered, Qd = R = 1, Δt = 1 s,
// commands with a window of one step): one Gaussian per mode; each step filters every pair
// i → j from i's Gaussian with j's drift, weighs it by w_i T_ij N(y; predicted, S) and merges the
// pairs entering j by moment matching. Independent of pha/ (no shared code but the model).
struct ReferenceGpb2 {
  std::vector<double> weight, mean, variance;

  void step(const Eigen::MatrixXd& transition, const std::vector<double>& drifts, double y) {
    const size_t modes = drifts.size();
    std::vector<double> next_weight(modes, 0.0), next_mean(modes, 0.0), next_variance(modes, 0.0);
    std::vector<std::vector<double>> w(modes, std::vector<double>(modes)),
        m(modes, std::vector<double>(modes)), v(modes, std::vector<double>(modes));
    for (size_t i = 0; i < modes; ++i)
      for (size_t j = 0; j < modes; ++j) {
        const double predicted = mean[i] + drifts[j], p = variance[i] + 1.0, s = p + 1.0;
        const double gain = p / s, innovation = y - predicted;
        m[i][j] = predicted + gain * innovation;
        v[i][j] = (1.0 - gain) * p;
        w[i][j] = weight[i] * transition(i, j) * std::exp(-0.5 * innovation * innovation / s) /
                  std::sqrt(2.0 * M_PI * s);
        next_weight[j] += w[i][j];
      }
    double total = 0.0;
    for (size_t j = 0; j < modes; ++j) {
      for (size_t i = 0; i < modes; ++i) next_mean[j] += w[i][j] * m[i][j] / next_weight[j];
      for (size_t i = 0; i < modes; ++i)
        next_variance[j] += w[i][j] / next_weight[j] *
                            (v[i][j] + (m[i][j] - next_mean[j]) * (m[i][j] - next_mean[j]));
      total += next_weight[j];
    }
    for (double& value : next_weight) value /= total;
    weight = next_weight, mean = next_mean, variance = next_variance;
  }
  double overall_mean() const {
    double sum = 0.0;
    for (size_t j = 0; j < mean.size(); ++j) sum += weight[j] * mean[j];
    return sum;
  }
};

// Three modes (hold, drift up, drift down) and a command whose outcomes leave every mode
// reachable, issued twice: merge weights that ignored the likelihood, the transition or the
// spread of the pairs' means would each move these numbers by far more than 1e-12.
TEST(Gpb2, EqualsGpb2WrittenOutOnThreeModes) {
  const std::vector<double> drifts = {0.0, 1.0, -1.0};
  Eigen::MatrixXd outcome(3, 3);
  outcome << 0.6, 0.3, 0.1, 0.2, 0.5, 0.3, 0.1, 0.1, 0.8;
  const Eigen::Vector3d prior(0.5, 0.3, 0.2);
  const DiscreteModel model = discretise(scalar_model(drifts, outcome, prior, 1));
  Gpb2Estimator gpb2(model);
  const Eigen::VectorXd none(0);
  const std::vector<double> ys = {0.2, 0.1, 1.3, 2.1, 2.9, 2.6, 1.4, 0.7, 0.9, -0.4};
  const std::vector<int> commands = {-1, -1, 0, -1, -1, -1, 0, -1, -1, -1};
  gpb2.initialise(Eigen::VectorXd::Constant(1, ys[0]));
  // Every mode starts from the prior N(0, 1) conditioned on y₀: N(y₀ / 2, 1 / 2).
  ReferenceGpb2 reference{{prior[0], prior[1], prior[2]},
                          std::vector<double>(3, 0.5 * ys[0]),
                          std::vector<double>(3, 0.5)};
  for (size_t k = 1; k < ys.size(); ++k) {
    const Eigen::MatrixXd transition =
        commands[k] == 0 ? outcome : Eigen::MatrixXd(Eigen::MatrixXd::Identity(3, 3));
    gpb2.step(commands[k], none, Eigen::VectorXd::Constant(1, ys[k]));
    reference.step(transition, drifts, ys[k]);
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(gpb2.estimate().mode_probabilities[j], reference.weight[j], 1e-12)
          << "step " << k << " mode " << j;
    EXPECT_NEAR(gpb2.estimate().state_mean[0], reference.overall_mean(), 1e-12) << "step " << k;
  }
}

}  // namespace
}  // namespace handover

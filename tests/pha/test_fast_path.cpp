// The fast path (fixed-size arithmetic for 2-state blocks; in k-best, one covariance for the
// blocks that are filtered alike) is the general path computed faster, not another estimator.
#include <gtest/gtest.h>

#include "handover_window.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;
constexpr double kTolerance = 1e-12;

double largest_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

void expect_same_estimate(const EstimateStep& a, const EstimateStep& b, const std::string& where) {
  EXPECT_LE(largest_difference(a.mode_probabilities, b.mode_probabilities), kTolerance) << where;
  EXPECT_LE(largest_difference(a.state_mean, b.state_mean), kTolerance) << where;
  EXPECT_LE(largest_difference(a.state_covariance, b.state_covariance), kTolerance) << where;
  EXPECT_NEAR(a.captured_mass, b.captured_mass, kTolerance) << where;
  EXPECT_NEAR(a.model_fit, b.model_fit, kTolerance) << where;
  EXPECT_EQ(a.hypotheses, b.hypotheses) << where;
  EXPECT_EQ(a.recovered, b.recovered) << where;
}

// Both estimators over the whole trace, as estimate_trace() steps them, compared at every step.
void expect_same_estimates(HybridEstimator& fast, HybridEstimator& general,
                           const EstimatorInputs& inputs, const std::string& where) {
  fast.initialise(inputs.observations.col(0));
  general.initialise(inputs.observations.col(0));
  expect_same_estimate(fast.estimate(), general.estimate(), where + " step 0");
  Eigen::VectorXd held(inputs.inputs.rows());
  for (long k = 1; k < inputs.observations.cols(); ++k) {
    held = 0.5 * (inputs.inputs.col(k - 1) + inputs.inputs.col(k));
    fast.step(inputs.commands[k - 1], held, inputs.observations.col(k));
    general.step(inputs.commands[k - 1], held, inputs.observations.col(k));
    expect_same_estimate(fast.estimate(), general.estimate(), where + " step " + std::to_string(k));
  }
}

// Whole seeded traces of every scenario, with the paper's model (2-state axis blocks) and with
// the Bullet model (4-state axis blocks, a reset on entry to `both`).
TEST(FastPath, EqualsTheGeneralPathForEveryEstimatorAndScenario) {
  for (const std::string config : {"pha_model.yaml", "pha_model_bullet.yaml"}) {
    const PhaModel model = PhaModel::load(kConfigDir + "/" + config, 1.175);
    const DiscreteModel discrete = discretise(model);
    // The three axes are filtered alike, so k-best's fast path shares their covariance.
    ASSERT_EQ(discrete.blocks.size(), 3u) << config;
    EXPECT_EQ(discrete.blocks[1].same_covariance_as, 0) << config;
    EXPECT_EQ(discrete.blocks[2].same_covariance_as, 0) << config;
    for (const std::string scenario : {"transfer", "stuck", "missed", "slipped"}) {
      const EstimatorInputs inputs =
          bind_trace(model, simulated_trace(scenario, 1.175, 3), "trace");
      for (const std::string name : {"kbest", "kbest-merge", "imm", "gpb2"}) {
        const auto fast = make_estimator(name, discrete, {.k = 20, .fixed_size_blocks = true});
        const auto general = make_estimator(name, discrete, {.k = 20, .fixed_size_blocks = false});
        expect_same_estimates(*fast, *general, inputs, config + " " + scenario + " " + name);
      }
    }
  }
}

// Blocks filtered differently never share a covariance: here the z axis has its own stiffness.
TEST(FastPath, BlocksWithDifferentDynamicsKeepTheirOwnCovariance) {
  PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel isotropic = discretise(model);
  for (ModeDynamics& d : model.dynamics) d.A(5, 2) *= 1.5;  // z's spring: row vz, column z
  const DiscreteModel anisotropic = discretise(model);
  EXPECT_EQ(anisotropic.blocks[1].same_covariance_as, 0);
  EXPECT_EQ(anisotropic.blocks[2].same_covariance_as, -1);
  const EstimatorInputs inputs = handover_window(model, "transfer", 0);
  const auto fast = make_estimator("kbest", anisotropic, {.k = 20, .fixed_size_blocks = true});
  const auto general = make_estimator("kbest", anisotropic, {.k = 20, .fixed_size_blocks = false});
  expect_same_estimates(*fast, *general, inputs, "anisotropic kbest");
  EXPECT_EQ(isotropic.blocks[2].same_covariance_as, 0);
}

}  // namespace
}  // namespace handover

#include <gtest/gtest.h>

#include "handover_window.hpp"
#include "pha/exact.hpp"
#include "pha/kbest.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

// Every mode given the same dynamics: observations then carry no information about the mode.
PhaModel uninformative_model() {
  PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 2.05);
  for (ModeDynamics& d : model.dynamics) d = model.dynamics[0];
  return model;
}

TEST(KBest, Table1HoldsForEveryRowWithUninformativeObservations) {
  for (int command = 0; command < 4; ++command)
    for (int from = 0; from < 3; ++from) {
      PhaModel model = uninformative_model();
      model.initial_mode_probabilities.setZero();
      model.initial_mode_probabilities[from] = 1.0;
      const DiscreteModel discrete = discretise(model);
      KBestEstimator estimator(discrete, KBestOptions{.k = 100});
      const Eigen::VectorXd y = Eigen::VectorXd::Constant(6, 0.4), u = y;
      estimator.initialise(y);
      for (int k = 0; k < model.command_window_steps; ++k) estimator.step(command, u, y);
      for (int k = 0; k < 5; ++k) estimator.step(-1, u, y);
      const Eigen::VectorXd expected = model.transitions[command].row(from).transpose();
      EXPECT_LE((estimator.estimate().mode_probabilities - expected).cwiseAbs().maxCoeff(), 1e-12)
          << model.commands[command] << " from " << model.modes[from];
    }
}

TEST(KBest, WithEnoughSlotsEqualsTheExactPosterior) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  for (const std::string scenario : {"transfer", "slipped"}) {
    const EstimatorInputs inputs = handover_window(model, scenario, 0);
    KBestEstimator kbest(discrete, KBestOptions{.k = 100000});
    ExactEstimator exact(discrete);
    const auto a = estimate_trace(kbest, inputs), b = estimate_trace(exact, inputs);
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_LE((a[k].mode_probabilities - b[k].mode_probabilities).cwiseAbs().maxCoeff(), 1e-9)
          << scenario << " step " << k;
      EXPECT_LE((a[k].state_mean - b[k].state_mean).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_NEAR(a[k].captured_mass, 1.0, 1e-12);
    }
    // The exact estimator needs more hypotheses: the pending flag splits them.
    EXPECT_GT(exact.estimate().hypotheses, kbest.estimate().hypotheses);
  }
}

TEST(KBest, SmallKAgreesWithExactOnTheMapMode) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  int steps = 0, disagreements = 0;
  for (const std::string scenario : {"transfer", "missed", "stuck", "slipped"})
    for (uint64_t trial = 0; trial < 5; ++trial) {
      const EstimatorInputs inputs = handover_window(model, scenario, trial);
      KBestEstimator kbest(discrete, KBestOptions{.k = 20});
      ExactEstimator exact(discrete);
      const auto a = estimate_trace(kbest, inputs), b = estimate_trace(exact, inputs);
      for (size_t k = 0; k < a.size(); ++k) {
        EXPECT_LE(a[k].captured_mass, 1.0);
        EXPECT_GT(a[k].captured_mass, 0.0);
        EXPECT_NEAR(a[k].mode_probabilities.sum(), 1.0, 1e-12);
        ++steps;
        if (a[k].map_mode != b[k].map_mode) ++disagreements;
      }
    }
  EXPECT_EQ(disagreements, 0) << "of " << steps << " steps";
}

TEST(KBest, KEqualOneKeepsOneTrajectoryAndReportsLostMass) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  const EstimatorInputs inputs = handover_window(model, "transfer", 0);
  KBestEstimator kbest(discrete, KBestOptions{.k = 1});
  const auto rows = estimate_trace(kbest, inputs);
  double smallest = 1.0;
  for (const EstimateRow& row : rows) smallest = std::min(smallest, row.captured_mass);
  EXPECT_LT(smallest, 0.999);
  EXPECT_EQ(kbest.estimate().hypotheses, 1);
  EXPECT_THROW(KBestEstimator(discrete, KBestOptions{.k = 0}), std::invalid_argument);
}

// A history reaching back past the first command never merges two trajectories: kbest-merge is then
// k-best.
TEST(KBest, MergeWithAHistoryLongerThanTheHorizonEqualsUnprunedKBest) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  for (const std::string scenario : {"transfer", "slipped"}) {
    const EstimatorInputs inputs = handover_window(model, scenario, 1);
    // Trajectories part at the sample after the first command (sample f + 1); at the last
    // sample N − 1 the key's 40 modes reach back to sample N − 40, so N − 40 ≤ f + 1 is needed.
    const auto first_command =
        std::find_if(inputs.commands.begin(), inputs.commands.end(), [](int c) { return c >= 0; });
    ASSERT_GE(first_command - inputs.commands.begin() + 41, std::ssize(inputs.commands));
    KBestEstimator kbest(discrete, KBestOptions{.k = 100000});
    KBestEstimator merge(discrete, KBestOptions{.k = 100000, .merge_history_steps = 39});
    EXPECT_EQ(merge.name(), "kbest-merge");
    const auto a = estimate_trace(kbest, inputs), b = estimate_trace(merge, inputs);
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_LE((a[k].mode_probabilities - b[k].mode_probabilities).cwiseAbs().maxCoeff(), 1e-12)
          << scenario << " step " << k;
      EXPECT_LE((a[k].state_mean - b[k].state_mean).cwiseAbs().maxCoeff(), 1e-12);
    }
    EXPECT_EQ(kbest.estimate().hypotheses, merge.estimate().hypotheses);
  }
}

// With a short history, trajectories that agree on their last modes are one hypothesis: after
// a quiet spell there is at most one per mode, and nothing is pruned.
TEST(KBest, MergeWithAShortHistoryKeepsOneHypothesisPerModeWhenQuiet) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  const EstimatorInputs inputs = handover_window(model, "transfer", 0);
  KBestEstimator merge(discrete, KBestOptions{.k = 20, .merge_history_steps = 2});
  const auto rows = estimate_trace(merge, inputs);
  EXPECT_LE(merge.estimate().hypotheses, model.mode_count());
  for (const EstimateRow& row : rows) EXPECT_NEAR(row.captured_mass, 1.0, 1e-12);
}

}  // namespace
}  // namespace handover

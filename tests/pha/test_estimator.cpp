#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "handover_window.hpp"
#include "pha/estimator.hpp"
#include "support/counting_allocator.hpp"

namespace handover {
namespace {

// Keeps the probe allocation from being optimised away.
void keep_alive(std::vector<double>& values) { asm volatile("" : : "g"(values.data()) : "memory"); }

const std::string kConfigDir = HANDOVER_CONFIG_DIR;
// The estimators that run a whole trace (exact is for short horizons and grows its storage).
const std::vector<std::string> kBoundedEstimators = {"kbest", "kbest-merge", "imm", "gpb2"};

TEST(Estimator, MakeEstimatorKnowsEveryNameAndRejectsOthers) {
  const DiscreteModel discrete = discretise(PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175));
  for (const char* name : kEstimatorNames) EXPECT_EQ(make_estimator(name, discrete)->name(), name);
  EXPECT_THROW(make_estimator("particle", discrete), std::invalid_argument);
}

// docs/model.md's requirement on the command windows: with uninformative observations (every mode
// given the same dynamics) the mode probabilities after a window equal Table 1's row, and inside
// it the outcome's step is uniform: after k of the window's N steps it has come with probability
// k / N.
TEST(Estimator, EveryEstimatorHoldsTable1WithUninformativeObservations) {
  for (const char* name : kEstimatorNames)
    for (int command = 0; command < 4; ++command)
      for (int from = 0; from < 3; ++from) {
        PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 2.05);
        for (ModeDynamics& d : model.dynamics) d = model.dynamics[0];
        model.initial_mode_probabilities.setZero();
        model.initial_mode_probabilities[from] = 1.0;
        const DiscreteModel discrete = discretise(model);
        auto estimator = make_estimator(name, discrete, {.k = 100});
        const Eigen::VectorXd y = Eigen::VectorXd::Constant(6, 0.4), u = y;
        estimator->initialise(y);
        const Eigen::VectorXd row = model.transitions[command].row(from).transpose();
        const int window = model.command_window_steps;
        for (int k = 1; k <= window; ++k) {
          estimator->step(command, u, y);
          const double came = static_cast<double>(k) / window;
          Eigen::VectorXd expected = came * row;
          expected[from] += 1.0 - came;
          EXPECT_LE((estimator->estimate().mode_probabilities - expected).cwiseAbs().maxCoeff(),
                    1e-12)
              << name << ": " << model.commands[command] << " from " << model.modes[from]
              << " after step " << k;
        }
        for (int k = 0; k < 5; ++k) estimator->step(-1, u, y);
        EXPECT_LE((estimator->estimate().mode_probabilities - row).cwiseAbs().maxCoeff(), 1e-12)
            << name << ": " << model.commands[command] << " from " << model.modes[from];
      }
}

TEST(Estimator, EveryEstimatorsModeMarginalsSumToOne) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  for (const char* name : kEstimatorNames)
    for (const std::string scenario : {"transfer", "missed", "stuck", "slipped"}) {
      auto estimator = make_estimator(name, discrete, {.k = 5});
      for (const EstimateRow& row :
           estimate_trace(*estimator, handover_window(model, scenario, 2))) {
        EXPECT_NEAR(row.mode_probabilities.sum(), 1.0, 1e-12) << name << ' ' << scenario;
        EXPECT_GE(row.mode_probabilities.minCoeff(), 0.0);
      }
    }
}

TEST(Estimator, StepsAllocateNoMemoryAfterConstruction) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  const EstimatorInputs inputs = handover_window(model, "transfer", 0);
  for (const std::string& name : kBoundedEstimators) {
    auto estimator = make_estimator(name, discrete, {.k = 20});
    estimator->initialise(inputs.observations.col(0));
    Eigen::VectorXd held(inputs.inputs.rows());
    {
      const testing::CountingScope probing;
      std::vector<double> probe(16);  // the counter itself works
      keep_alive(probe);
      ASSERT_GE(probing.allocations(), 1);
    }
    const testing::CountingScope counted;
    for (long k = 1; k < inputs.observations.cols(); ++k) {
      held = 0.5 * (inputs.inputs.col(k - 1) + inputs.inputs.col(k));
      estimator->step(inputs.commands[k - 1], held, inputs.observations.col(k));
    }
    EXPECT_EQ(counted.allocations(), 0) << name;
  }
}

bool all_finite(const EstimateRow& row) {
  return row.mode_probabilities.allFinite() && row.state_mean.allFinite() &&
         std::isfinite(row.captured_mass);
}

// An observation a million metres off: every hypothesis's likelihood underflows. The step must
// say it recovered, every output stay finite, and the estimator track again afterwards.
TEST(Estimator, EveryEstimatorRecoversWhenNoHypothesisExplainsTheObservation) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  const EstimatorInputs clean = handover_window(model, "transfer", 0);
  EstimatorInputs glitched = clean;
  constexpr int kGlitch = 10;
  glitched.observations.col(kGlitch).array() += 1e6;
  for (const char* name : kEstimatorNames) {
    const auto expected = estimate_trace(*make_estimator(name, discrete, {.k = 20}), clean);
    const auto rows = estimate_trace(*make_estimator(name, discrete, {.k = 20}), glitched);
    for (size_t k = 0; k < rows.size(); ++k) {
      ASSERT_TRUE(all_finite(rows[k])) << name << " at step " << k;
      EXPECT_NEAR(rows[k].mode_probabilities.sum(), 1.0, 1e-12) << name << " at step " << k;
    }
    for (int k = 0; k < kGlitch; ++k) EXPECT_EQ(rows[k].recovered, Recovery::none) << name;
    EXPECT_EQ(rows[kGlitch].recovered, Recovery::likelihood_underflow) << name;
    // The step after re-anchors on the real observations; from then on the filter tracks.
    EXPECT_EQ(rows[kGlitch + 1].recovered, Recovery::likelihood_underflow) << name;
    for (size_t k = kGlitch + 2; k < rows.size(); ++k)
      EXPECT_EQ(rows[k].recovered, Recovery::none) << name << " at step " << k;
    EXPECT_EQ(rows.back().map_mode, expected.back().map_mode) << name;
    EXPECT_LT((rows.back().state_mean - expected.back().state_mean).norm(), 0.05) << name;
  }
}

TEST(Estimator, StepsRejectNonFiniteObservationsAndInputs) {
  const DiscreteModel discrete = discretise(PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175));
  auto estimator = make_estimator("kbest", discrete);
  const Eigen::VectorXd y = Eigen::VectorXd::Constant(6, 0.4);
  Eigen::VectorXd bad = y;
  bad[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(estimator->initialise(bad), std::invalid_argument);
  estimator->initialise(y);
  EXPECT_THROW(estimator->step(-1, y, bad), std::invalid_argument);
  EXPECT_THROW(estimator->step(-1, bad, y), std::invalid_argument);
}

}  // namespace
}  // namespace handover

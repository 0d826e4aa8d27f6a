// Resets (jump maps) and mode-entry states in the PHA model, and the model-validity test.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "handover_window.hpp"
#include "pha/exact.hpp"
#include "pha/kbest.hpp"
#include "scalar_model.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The shipped paper model with `extra` added to its dynamics (after the initial state).
PhaModel paper_model_with(const std::string& extra, double mass_kg) {
  std::string text = file_text(kConfigDir + "/pha_model.yaml");
  const std::string anchor = "    velocity_sigma_m_per_s: 1.0\n";
  const size_t at = text.find(anchor, text.find("initial_state:"));
  EXPECT_NE(at, std::string::npos);
  text.insert(at + anchor.size(), extra);
  return PhaModel::read(ConfigMap::load_text(text, "pha_model.yaml"), mass_kg);
}

// One state, two modes, the outcome certain within a one-step window; entering mode 1 resets
// x⁺ = 0.5 x + 2 + N(0, 0.25). Checked by hand against the Kalman recursion.
TEST(Resets, ScalarResetIsAppliedBeforeThePredictionOfTheEnteredMode) {
  Eigen::MatrixXd outcome(2, 2);
  outcome << 0.0, 1.0, 0.0, 1.0;
  PhaModel model = scalar_model({0.0, 0.0}, outcome, Eigen::Vector2d(1.0, 0.0), 1);
  model.resets.assign(4, std::nullopt);
  model.resets[0 * 2 + 1] =
      ModeReset{Eigen::MatrixXd::Constant(1, 1, 0.5), Eigen::MatrixXd::Zero(1, 0),
                Eigen::VectorXd::Constant(1, 2.0), Eigen::MatrixXd::Constant(1, 1, 0.25)};
  const DiscreteModel discrete = discretise(model);
  for (const char* name : kEstimatorNames) {
    auto estimator = make_estimator(name, discrete, {.k = 10});
    const Eigen::VectorXd y0 = Eigen::VectorXd::Constant(1, 1.0),
                          y1 = Eigen::VectorXd::Constant(1, 3.0);
    estimator->initialise(y0);
    estimator->step(0, Eigen::VectorXd::Zero(0), y1);
    // Prior N(0, 1), R = 1: after y0 = 1, N(0.5, 0.5). Reset: N(2.25, 0.375); predict (Q = 1):
    // N(2.25, 1.375); update on y1 = 3: gain 1.375 / 2.375.
    const double gain = 1.375 / 2.375;
    EXPECT_NEAR(estimator->estimate().state_mean[0], 2.25 + gain * 0.75, 1e-12) << name;
    EXPECT_NEAR(estimator->estimate().state_covariance(0, 0), 1.375 * (1.0 - gain), 1e-12) << name;
    EXPECT_NEAR(estimator->estimate().mode_probabilities[1], 1.0, 1e-12) << name;
  }
}

// The exact posterior (every trajectory, the pending flag explicit) and k-best with room for
// every trajectory are independent derivations: with the grasp-offset resets they still agree.
TEST(Resets, KBestWithEnoughSlotsEqualsTheExactPosteriorWithResets) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model_bullet.yaml", 1.175);
  ASSERT_NE(model.reset(0, 2), nullptr);
  const DiscreteModel discrete = discretise(model);
  for (const std::string scenario : {"transfer", "stuck", "slipped"}) {
    const EstimatorInputs inputs = handover_window(model, scenario, 0);
    KBestEstimator kbest(discrete, KBestOptions{.k = 100000});
    ExactEstimator exact(discrete);
    const auto a = estimate_trace(kbest, inputs), b = estimate_trace(exact, inputs);
    double largest_both = 0.0;
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_LE((a[k].mode_probabilities - b[k].mode_probabilities).cwiseAbs().maxCoeff(), 1e-9)
          << scenario << " step " << k;
      EXPECT_LE((a[k].state_mean - b[k].state_mean).cwiseAbs().maxCoeff(), 1e-9)
          << scenario << " step " << k;
      largest_both = std::max(largest_both, b[k].mode_probabilities[2]);
    }
    EXPECT_GT(largest_both, 0.01) << scenario << ": the window must exercise the reset";
  }
}

// Table 1's semantics do not depend on the resets: with every mode given the same dynamics the
// reset offset touches no observed state, and every estimator still gives Table 1's rows.
TEST(Resets, Table1HoldsForEveryEstimatorWithResets) {
  for (const char* name : kEstimatorNames)
    for (int command = 0; command < 4; ++command)
      for (int from = 0; from < 3; ++from) {
        PhaModel model = PhaModel::load(kConfigDir + "/pha_model_bullet.yaml", 2.05);
        // Modes that predict alike (dynamics and noise), so the data say nothing.
        for (ModeDynamics& d : model.dynamics) d = model.dynamics[0];
        for (Eigen::MatrixXd& noise : model.process_noise_density)
          noise = model.process_noise_density[0];
        model.no_command_transition.setIdentity();  // Table 1 alone (no slip hazard)
        model.initial_mode_probabilities.setZero();
        model.initial_mode_probabilities[from] = 1.0;
        const DiscreteModel discrete = discretise(model);
        auto estimator = make_estimator(name, discrete, {.k = 100});
        const Eigen::VectorXd y = Eigen::VectorXd::Constant(6, 0.4), u = y;
        estimator->initialise(y);
        for (int k = 0; k < model.command_window_steps; ++k) estimator->step(command, u, y);
        for (int k = 0; k < 5; ++k) estimator->step(-1, u, y);
        const Eigen::VectorXd expected = model.transitions[command].row(from).transpose();
        EXPECT_LE((estimator->estimate().mode_probabilities - expected).cwiseAbs().maxCoeff(),
                  1e-12)
            << name << ": " << model.commands[command] << " from " << model.modes[from];
      }
}

// The grasp offset with the `coincident` prior (d = 0 exactly on entry to `both`) is eq. 6: every
// estimator's posterior on whole seeded traces equals the one of the model without the state.
TEST(Resets, ZeroOffsetPriorReproducesThePaperModelsPosteriors) {
  const PhaModel paper = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const PhaModel coincident = paper_model_with("  grasp_offset: {prior: coincident}\n", 1.175);
  ASSERT_EQ(coincident.state_size(), 9);
  const DiscreteModel a_model = discretise(paper), b_model = discretise(coincident);
  for (const char* name : kEstimatorNames)
    for (const std::string scenario : {"transfer", "missed", "stuck", "slipped"}) {
      const EstimatorInputs inputs = handover_window(paper, scenario, 1);
      const auto a = estimate_trace(*make_estimator(name, a_model, {.k = 20}), inputs);
      const auto b = estimate_trace(*make_estimator(name, b_model, {.k = 20}), inputs);
      for (size_t k = 0; k < a.size(); ++k) {
        EXPECT_LE((a[k].mode_probabilities - b[k].mode_probabilities).cwiseAbs().maxCoeff(), 1e-9)
            << name << ' ' << scenario << " step " << k;
        EXPECT_LE((a[k].state_mean - b[k].state_mean.head(6)).cwiseAbs().maxCoeff(), 1e-9)
            << name << ' ' << scenario << " step " << k;
      }
    }
}

// The offset state enters only `both`'s dynamics and is set only on entry to it.
TEST(Resets, GraspOffsetModelHasTheEntryStateInBothOnly) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model_bullet.yaml", 2.05);
  ASSERT_EQ(model.state_size(), 12);  // x, v, the grasp offset d, the bias force b
  EXPECT_EQ(model.state_names[6], "grasp_dx");
  EXPECT_EQ(model.state_names[9], "bias_fx");
  for (int mode : {0, 1}) EXPECT_EQ(model.dynamics[mode].A.middleCols(6, 3).norm(), 0.0);
  EXPECT_NEAR(model.dynamics[2].A(5, 8), 500.0 / (3.0 + 2.05 + 3.0), 1e-12);
  EXPECT_NEAR(model.dynamics[0].A(5, 11), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(model.dynamics[2].A(5, 11), 1.0 / (3.0 + 2.05 + 3.0), 1e-12);
  const ModeReset* reset = model.reset(0, 2);
  ASSERT_NE(reset, nullptr);
  EXPECT_EQ(reset->R(8, 2), 1.0);
  EXPECT_EQ(reset->R(8, 8), 0.0);
  EXPECT_EQ(reset->G(8, 2), -1.0);
  EXPECT_NEAR(reset->r(8), 2.05 * 9.81 / 500.0, 1e-12);
  EXPECT_EQ(model.reset(2, 0), nullptr);
  EXPECT_EQ(model.reset(2, 2), nullptr);
  // Three axis blocks of [x, v, d, b]: the block structure is kept.
  const DiscreteModel discrete = discretise(model);
  ASSERT_EQ(discrete.blocks.size(), 3u);
  EXPECT_EQ(discrete.blocks[2].states, (std::vector<int>{2, 5, 8, 11}));
}

// Equilibrium at the grasp: WAM1 carrying the object at its sag, WAM2 at its set point. The
// grasp-offset model's `both` predicts no motion; the paper's predicts the sag jump.
TEST(Resets, GraspOffsetModelPredictsNoSagJumpAtTheGrasp) {
  for (const auto& [file, expect_jump] :
       {std::pair{"pha_model_bullet.yaml", false}, std::pair{"pha_model.yaml", true}}) {
    const PhaModel model = PhaModel::load(kConfigDir + "/" + file, 2.05);
    const DiscreteModel discrete = discretise(model);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(model.state_size());
    Eigen::VectorXd u(6);
    u << 0.40, 0.0, 0.35, 0.41, 0.0, 0.35;  // x_d1, x_d2
    x.head(3) = u.tail(3);
    if (const ModeReset* reset = model.reset(0, 2)) x = reset->R * x + reset->G * u + reset->r;
    const DiscreteMode& both = discrete.modes[2];
    Eigen::VectorXd next = x;
    for (int k = 0; k < 50; ++k) next = both.Ad * next + both.Bd * u + both.cd;
    const double moved = (next.head(3) - x.head(3)).norm();
    if (expect_jump)
      EXPECT_GT(moved, 0.01) << file;
    else
      EXPECT_LT(moved, 1e-9) << file;
  }
}

TEST(Resets, LinearModelsReadResetsAndRejectBadOnes) {
  const std::string base = R"(
step_s: 1.0
modes: [a, b]
commands: [go]
dynamics:
  type: linear
  states: [x, d]
  observations: [y]
  modes:
    a: {A: [[0, 0], [0, 0]]}
    b: {A: [[0, 1], [0, 0]]}
  C: [[1, 0]]
  process_noise_density: [[1, 0], [0, 0]]
  observation_noise: [[1]]
  initial_state_mean: [0, 0]
  initial_state_covariance: [[1, 0], [0, 0]]
  resets:
    b: RESET
transitions:
  go: {a: [0, 1]}
initial_mode_probabilities: {a: 1.0}
)";
  const auto read = [&](const std::string& reset) {
    return PhaModel::read(
        ConfigMap::load_text(std::regex_replace(base, std::regex("RESET"), reset), "r.yaml"));
  };
  const PhaModel model = read("{R: [[1, 0], [1, 0]], r: [0, 0.5], Q: [[0, 0], [0, 0.04]]}");
  ASSERT_NE(model.reset(0, 1), nullptr);
  EXPECT_EQ(model.reset(0, 1)->R(1, 0), 1.0);
  EXPECT_EQ(model.reset(0, 1)->r[1], 0.5);
  EXPECT_EQ(model.reset(1, 0), nullptr);
  EXPECT_THROW(read("{from: [b]}"), InputError);             // from = to
  EXPECT_THROW(read("{from: [c]}"), InputError);             // unknown mode
  EXPECT_THROW(read("{Q: [[0, 0], [0, -1]]}"), InputError);  // not semi-definite
  EXPECT_THROW(read("{S: [[1, 0], [0, 1]]}"), InputError);   // unknown key
}

// The windowed NIS threshold: on data the model generated, the alarm rate per step is about the
// false-alarm probability (scalar random walk observed in noise; the exponential window makes
// the χ² match approximate).
TEST(ModelValidity, FalseAlarmRateOnTheModelsOwnDataIsNearItsProbability) {
  Eigen::MatrixXd outcome = Eigen::MatrixXd::Identity(1, 1);
  PhaModel model = scalar_model({0.0}, outcome, Eigen::VectorXd::Ones(1), 1);
  model.validity.false_alarm_probability = 0.01;
  const DiscreteModel discrete = discretise(model);
  auto estimator = make_estimator("kbest", discrete, {.k = 1});
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal;
  double x = normal(random);
  estimator->initialise(Eigen::VectorXd::Constant(1, x + normal(random)));
  int alarms = 0;
  const int steps = 200000;
  for (int k = 0; k < steps; ++k) {
    x += normal(random);
    estimator->step(-1, Eigen::VectorXd::Zero(0), Eigen::VectorXd::Constant(1, x + normal(random)));
    alarms += estimator->estimate().model_explains_data ? 0 : 1;
  }
  const double rate = static_cast<double>(alarms) / steps;
  EXPECT_GT(rate, 0.003);
  EXPECT_LT(rate, 0.02);
  // An offset the model cannot explain is caught within the window.
  int first_alarm = -1;
  for (int k = 0; k < 30 && first_alarm < 0; ++k) {
    estimator->step(-1, Eigen::VectorXd::Zero(0), Eigen::VectorXd::Constant(1, x + 8.0 * (k + 1)));
    if (!estimator->estimate().model_explains_data) first_alarm = k;
  }
  EXPECT_GE(first_alarm, 0);
  EXPECT_LE(first_alarm, 3);
}

TEST(ModelValidity, ThresholdIsTheChiSquaredQuantileForAOneStepWindow) {
  // χ²(6) at 0.999: 22.458.
  EXPECT_NEAR(windowed_nis_threshold(6, 1, 1e-3), 22.4577, 1e-3);
  // The exponential window's mean is p / (1 − λ) = p W: the threshold lies above it.
  EXPECT_GT(windowed_nis_threshold(6, 10, 1e-3), 60.0);
}

// Fault-free endpoint runs with the paper's model: every estimator's alarm stays quiet on
// nearly every step (the issue asks for < 1 %).
TEST(ModelValidity, QuietOnFaultFreeEndpointRuns) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  for (const char* name : {"kbest", "kbest-merge", "imm", "gpb2"}) {
    int steps = 0, alarms = 0;
    for (uint64_t trial = 0; trial < 5; ++trial) {
      const Trace trace = simulated_trace("transfer", 1.175, trial);
      const auto rows = estimate_trace(*make_estimator(name, discrete, {.k = 20}),
                                       bind_trace(model, trace, "transfer"));
      for (const EstimateRow& row : rows) {
        ++steps;
        alarms += row.model_explains_data ? 0 : 1;
      }
    }
    EXPECT_LT(static_cast<double>(alarms) / steps, 0.01)
        << name << ": " << alarms << " of " << steps;
  }
}

}  // namespace
}  // namespace handover

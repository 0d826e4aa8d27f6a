#include <gtest/gtest.h>

#include "pha/imm.hpp"
#include "scalar_model.hpp"

namespace handover {
namespace {

// Two modes on one scalar state: mode0 holds x (ẋ = 0), mode1 drifts (ẋ = 1 /s). Prior
// P(mode0) = 0.6, P(mode1) = 0.4, x ~ N(0, 1); Q_c = R = 1, Δt = 1 s, so Qd = 1. The command
// "go" moves mode0 to mode1 with probability 0.5 in a window of one step (hazard 1).
TEST(Imm, MatchesAHandDerivedStep) {
  Eigen::MatrixXd outcome(2, 2);
  outcome << 0.5, 0.5, 0.0, 1.0;
  const DiscreteModel model =
      discretise(scalar_model({0.0, 1.0}, outcome, Eigen::Vector2d(0.6, 0.4), 1));
  ImmEstimator imm(model);
  const Eigen::VectorXd none(0);
  // y₀ = 0: K = 1/2, both modes hold N(0, 0.5).
  imm.initialise(Eigen::VectorXd::Constant(1, 0.0));
  // No command, y₁ = 1. mode0: x⁻ ~ N(0, 1.5), S = 2.5, K = 0.6 → N(0.6, 0.6);
  // mode1: x⁻ ~ N(1, 1.5) → N(1, 0.6). μ ∝ 0.6 N(1; 0, 2.5), 0.4 N(1; 1, 2.5):
  // μ0 = 0.6 e^{−0.2} / (0.6 e^{−0.2} + 0.4) = 0.551186330469544.
  imm.step(-1, none, Eigen::VectorXd::Constant(1, 1.0));
  EXPECT_NEAR(imm.estimate().mode_probabilities[0], 0.551186330469544, 1e-12);
  // "go", y₂ = 2. Predicted mode probabilities: c0 = 0.5 μ0 = 0.275593165234772,
  // c1 = 0.5 μ0 + μ1 = 0.724406834765228. Mixing into mode1: weights 0.5 μ0 / c1 and μ1 / c1,
  // mean 0.847824094412865, variance 0.637712855993589 (0.6 plus the spread of 0.6 and 1).
  // mode0 filter: N(0.6, 1.6) predicted, S = 2.6 → N(1.461538461538462, 0.615384615384615),
  // likelihood 0.169717950814202; mode1: N(1.847824, 1.637713) predicted, S = 2.637713,
  // → N(1.942307630172348, 0.620883676656565), likelihood 0.244562512686632.
  // μ ∝ c · likelihood: μ0 = 0.208868318989649, μ1 = 0.791131681010351;
  // mean 0.208868 · 1.461538 + 0.791132 · 1.942308 = 1.841890182097737.
  imm.step(0, none, Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_NEAR(imm.estimate().mode_probabilities[0], 0.208868318989649, 1e-12);
  EXPECT_NEAR(imm.estimate().mode_probabilities[1], 0.791131681010351, 1e-12);
  EXPECT_NEAR(imm.estimate().state_mean[0], 1.841890182097737, 1e-12);
  EXPECT_EQ(imm.estimate().map_mode, 1);
}

}  // namespace
}  // namespace handover

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "pha/innovation_consistency.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

// Draws from N(0, covariance) (positive semi-definite) with `normal`.
Eigen::VectorXd draw(const Eigen::MatrixXd& covariance, std::mt19937_64& random) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(covariance);
  std::normal_distribution<double> normal;
  Eigen::VectorXd z(covariance.rows());
  for (int i = 0; i < z.size(); ++i) z[i] = normal(random);
  return eigen.eigenvectors() * (eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() * z);
}

// Observations sampled from the discrete model `truth` itself in one mode: exact Gaussian process
// and observation noise, the prior drawn too; WAM2's set point steps 10 cm every 3 s.
EstimatorInputs sample_trace(const DiscreteModel& truth, int mode, int steps, uint64_t seed) {
  std::mt19937_64 random(seed);
  const PhaModel& m = truth.model;
  EstimatorInputs in;
  in.inputs = Eigen::MatrixXd::Zero(m.input_size(), steps + 1);
  in.observations.resize(m.observation_size(), steps + 1);
  for (int k = 0; k <= steps; ++k) {
    in.times_s.push_back(k * m.step_s);
    in.commands.push_back(-1);
    in.true_modes.push_back(mode);
    const double step = 0.1 * ((k / 30) % 2);
    in.inputs.col(k) << 0.5, 0.0, 0.4, 0.5 + step, -step, 0.4 + step;
  }
  Eigen::VectorXd x = m.initial_state_mean + draw(m.initial_state_covariance, random);
  in.observations.col(0) = m.C * x + draw(m.observation_noise, random);
  const DiscreteMode& d = truth.modes[mode];
  for (int k = 1; k <= steps; ++k) {
    const Eigen::VectorXd held = 0.5 * (in.inputs.col(k - 1) + in.inputs.col(k));
    x = d.Ad * x + d.Bd * held + d.cd + draw(d.Qd, random);
    in.observations.col(k) = m.C * x + draw(m.observation_noise, random);
  }
  return in;
}

PhaModel shipped_model() { return PhaModel::load(kConfigDir + "/pha_model.yaml", 2.05); }

TEST(InnovationConsistency, TheModelsOwnSamplesAreConsistent) {
  const DiscreteModel model = discretise(shipped_model());
  for (int mode = 0; mode < 3; ++mode) {
    const EstimatorInputs in = sample_trace(model, mode, 600, 11 + mode);
    const InnovationConsistency c = innovation_consistency(model, in, in.true_modes);
    EXPECT_EQ(c.steps, 600);
    EXPECT_EQ(c.observation_size, 6);
    EXPECT_LT(c.lower_bound, 6.0);
    EXPECT_GT(c.upper_bound, 6.0);
    EXPECT_TRUE(c.consistent) << "mode " << mode << ": " << c.BriefReport();
  }
}

TEST(InnovationConsistency, TwiceTheStiffnessIsDetected) {
  PhaModel stiffer = shipped_model();
  for (int i = 0; i < 3; ++i) {  // K_P2 × 2 in mode empty: both its terms in eq. 4
    stiffer.dynamics[0].A(3 + i, i) *= 2.0;
    stiffer.dynamics[0].B(3 + i, 3 + i) *= 2.0;
  }
  const EstimatorInputs in = sample_trace(discretise(stiffer), 0, 600, 5);
  const InnovationConsistency c =
      innovation_consistency(discretise(shipped_model()), in, in.true_modes);
  EXPECT_FALSE(c.consistent) << c.BriefReport();
  EXPECT_GT(c.mean_nis, c.upper_bound);
}

TEST(InnovationConsistency, ThreeTimesTheMassIsDetected) {
  const DiscreteModel heavy = discretise(PhaModel::load(kConfigDir + "/pha_model.yaml", 3 * 2.05));
  const EstimatorInputs in = sample_trace(heavy, 1, 600, 9);  // mode WAM2 carries the object
  const InnovationConsistency c =
      innovation_consistency(discretise(shipped_model()), in, in.true_modes);
  EXPECT_FALSE(c.consistent) << c.BriefReport();
}

TEST(InnovationConsistency, RejectsModesOutsideTheModel) {
  const DiscreteModel model = discretise(shipped_model());
  const EstimatorInputs in = sample_trace(model, 0, 10, 1);
  EXPECT_THROW(innovation_consistency(model, in, std::vector<int>(11, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace handover

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "pha/kalman.hpp"

namespace handover {
namespace {

// Three steps of a 2-state system observed in its first state, filtered, against batch
// Gaussian conditioning of the joint distribution of (x_3, y_1..y_3).
TEST(Kalman, FilterEqualsBatchGaussianConditioning) {
  BlockMatrix A(2, 2), Q(2, 2), C(1, 2), R(1, 1), P0(2, 2);
  A << 0.9, 0.1, -0.2, 0.95;
  Q << 0.02, 0.005, 0.005, 0.03;
  C << 1.0, 0.5;
  R << 0.1;
  P0 << 1.0, 0.2, 0.2, 0.5;
  BlockVector f(2), m0(2);
  f << 0.05, -0.02;
  m0 << 0.3, -0.1;
  const double ys[3] = {0.4, 0.1, -0.25};

  BlockGaussian g{m0, P0};
  double log_likelihood = 0.0;
  for (double y : ys) {
    kalman_predict(g, A, f, Q);
    log_likelihood += kalman_update(g, BlockVector::Constant(1, y), C, R);
  }

  // Joint of z = (x0, w1, w2, w3, v1, v2, v3): x_k = A x_{k-1} + f + w_k, y_k = C x_k + v_k.
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(11, 11);
  cov.block(0, 0, 2, 2) = P0;
  for (int k = 0; k < 3; ++k) cov.block(2 + 2 * k, 2 + 2 * k, 2, 2) = Q;
  for (int k = 0; k < 3; ++k) cov(8 + k, 8 + k) = R(0, 0);
  Eigen::VectorXd mean_z = Eigen::VectorXd::Zero(11);
  mean_z.head(2) = m0;
  // x_k = M_k z + offset_k, linear maps built step by step.
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2, 11);
  M.block(0, 0, 2, 2) = Eigen::Matrix2d::Identity();
  Eigen::VectorXd offset = Eigen::VectorXd::Zero(2);
  Eigen::MatrixXd H(3, 11);
  Eigen::VectorXd h_offset(3);
  for (int k = 0; k < 3; ++k) {
    M = Eigen::MatrixXd(A) * M;
    M.block(0, 2 + 2 * k, 2, 2) += Eigen::Matrix2d::Identity();
    offset = Eigen::MatrixXd(A) * offset + Eigen::VectorXd(f);
    H.row(k) = Eigen::MatrixXd(C) * M;
    H(k, 8 + k) += 1.0;
    h_offset[k] = (Eigen::MatrixXd(C) * offset)(0);
  }
  const Eigen::VectorXd mean_x = M * mean_z + offset, mean_y = H * mean_z + h_offset;
  const Eigen::MatrixXd Sxx = M * cov * M.transpose(), Sxy = M * cov * H.transpose(),
                        Syy = H * cov * H.transpose();
  const Eigen::Vector3d y(ys[0], ys[1], ys[2]);
  const Eigen::VectorXd posterior_mean = mean_x + Sxy * Syy.ldlt().solve(y - mean_y);
  const Eigen::MatrixXd posterior_cov = Sxx - Sxy * Syy.ldlt().solve(Sxy.transpose());
  const double batch_log_likelihood =
      -0.5 * ((y - mean_y).dot(Syy.ldlt().solve(y - mean_y)) + std::log(Syy.determinant()) +
              3.0 * std::log(2.0 * std::numbers::pi));

  EXPECT_LE((Eigen::VectorXd(g.mean) - posterior_mean).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((Eigen::MatrixXd(g.covariance) - posterior_cov).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(log_likelihood, batch_log_likelihood, 1e-9);
}

TEST(Kalman, IndefiniteInnovationCovarianceGivesMinusInfinity) {
  BlockGaussian g{BlockVector::Zero(1), BlockMatrix::Constant(1, 1, -2.0)};
  const double result = kalman_update(g, BlockVector::Zero(1), BlockMatrix::Identity(1, 1),
                                      BlockMatrix::Constant(1, 1, 1.0));
  EXPECT_TRUE(std::isinf(result) && result < 0);
  EXPECT_EQ(g.covariance(0, 0), -2.0);
}

}  // namespace
}  // namespace handover

#include "pha/kalman.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <numbers>

namespace handover {

void kalman_predict(BlockGaussian& g, const BlockMatrix& Ad, const BlockVector& forcing,
                    const BlockMatrix& Qd) {
  BlockVector mean = forcing;
  mean.noalias() += Ad * g.mean;
  g.mean = mean;
  BlockMatrix product;
  product.noalias() = Ad * g.covariance;
  g.covariance = Qd;
  g.covariance.noalias() += product * Ad.transpose();
}

double kalman_update(BlockGaussian& g, const BlockVector& y, const BlockMatrix& C,
                     const BlockMatrix& R) {
  BlockVector innovation = y;
  innovation.noalias() -= C * g.mean;
  BlockMatrix PCt;
  PCt.noalias() = g.covariance * C.transpose();
  BlockMatrix S = R;
  S.noalias() += C * PCt;
  const Eigen::LLT<BlockMatrix> factor(S);
  if (factor.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  // K = P Cᵀ S⁻¹, computed as (S⁻¹ C P)ᵀ through the factor.
  const BlockMatrix gain = factor.solve(PCt.transpose()).transpose();
  const BlockVector whitened = factor.matrixL().solve(innovation);
  double log_determinant = 0.0;
  for (int i = 0; i < S.rows(); ++i) log_determinant += 2.0 * std::log(factor.matrixLLT()(i, i));
  g.mean.noalias() += gain * innovation;
  // Joseph form: P = (I − K C) P (I − K C)ᵀ + K R Kᵀ stays symmetric positive semi-definite.
  BlockMatrix I_KC = BlockMatrix::Identity(g.covariance.rows(), g.covariance.cols());
  I_KC.noalias() -= gain * C;
  BlockMatrix left;
  left.noalias() = I_KC * g.covariance;
  BlockMatrix KR;
  KR.noalias() = gain * R;
  g.covariance.noalias() = left * I_KC.transpose();
  g.covariance.noalias() += KR * gain.transpose();
  return -0.5 * (whitened.squaredNorm() + log_determinant +
                 static_cast<double>(S.rows()) * std::log(2.0 * std::numbers::pi));
}

}  // namespace handover

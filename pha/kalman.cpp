#include "pha/kalman.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <numbers>

namespace handover {
namespace {

// Fixed sizes where known, else the block capacity: either way no heap.
template <int Rows, int Cols>
using Sized = Eigen::Matrix<double, Rows, Cols, Eigen::ColMajor,
                            Rows == Eigen::Dynamic ? kMaxBlockSize : Rows,
                            Cols == Eigen::Dynamic ? kMaxBlockSize : Cols>;

}  // namespace

template <int S, int P>
void kalman_predict_sized(BlockGaussian& g, const BlockMatrix& Ad_block, const BlockVector& forcing,
                          const BlockMatrix& Qd) {
  const Sized<S, S> Ad = Ad_block;
  Sized<S, 1> mean = forcing;
  mean.noalias() += Ad * Sized<S, 1>(g.mean);
  g.mean = mean;
  Sized<S, S> product;
  product.noalias() = Ad * Sized<S, S>(g.covariance);
  Sized<S, S> covariance = Qd;
  covariance.noalias() += product * Ad.transpose();
  g.covariance = covariance;
}

template <int S, int P>
double kalman_update_sized(BlockGaussian& g, const BlockVector& y, const BlockMatrix& C_block,
                           const BlockMatrix& R_block, double* normalised_innovation_squared) {
  const Sized<P, S> C = C_block;
  const Sized<P, P> R = R_block;
  Sized<S, 1> mean = g.mean;
  const Sized<S, S> covariance = g.covariance;
  Sized<P, 1> innovation = y;
  innovation.noalias() -= C * mean;
  Sized<S, P> PCt;
  PCt.noalias() = covariance * C.transpose();
  Sized<P, P> innovation_covariance = R;
  innovation_covariance.noalias() += C * PCt;
  const Eigen::LLT<Sized<P, P>> factor(innovation_covariance);
  if (factor.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  // K = P Cᵀ S⁻¹, computed as (S⁻¹ C P)ᵀ through the factor.
  const Sized<S, P> gain = factor.solve(PCt.transpose()).transpose();
  const Sized<P, 1> whitened = factor.matrixL().solve(innovation);
  double log_determinant = 0.0;
  for (int i = 0; i < innovation_covariance.rows(); ++i)
    log_determinant += 2.0 * std::log(factor.matrixLLT()(i, i));
  if (normalised_innovation_squared) *normalised_innovation_squared = whitened.squaredNorm();
  mean.noalias() += gain * innovation;
  g.mean = mean;
  // Joseph form: P = (I − K C) P (I − K C)ᵀ + K R Kᵀ stays symmetric positive semi-definite.
  Sized<S, S> I_KC = Sized<S, S>::Identity(covariance.rows(), covariance.cols());
  I_KC.noalias() -= gain * C;
  Sized<S, S> left;
  left.noalias() = I_KC * covariance;
  Sized<S, P> KR;
  KR.noalias() = gain * R;
  Sized<S, S> updated;
  updated.noalias() = left * I_KC.transpose();
  updated.noalias() += KR * gain.transpose();
  g.covariance = updated;
  return -0.5 *
         (whitened.squaredNorm() + log_determinant +
          static_cast<double>(innovation_covariance.rows()) * std::log(2.0 * std::numbers::pi));
}

template void kalman_predict_sized<Eigen::Dynamic, Eigen::Dynamic>(BlockGaussian&,
                                                                   const BlockMatrix&,
                                                                   const BlockVector&,
                                                                   const BlockMatrix&);
template double kalman_update_sized<Eigen::Dynamic, Eigen::Dynamic>(BlockGaussian&,
                                                                    const BlockVector&,
                                                                    const BlockMatrix&,
                                                                    const BlockMatrix&, double*);
template void kalman_predict_sized<2, 2>(BlockGaussian&, const BlockMatrix&, const BlockVector&,
                                         const BlockMatrix&);
template double kalman_update_sized<2, 2>(BlockGaussian&, const BlockVector&, const BlockMatrix&,
                                          const BlockMatrix&, double*);

void kalman_predict(BlockGaussian& g, const BlockMatrix& Ad, const BlockVector& forcing,
                    const BlockMatrix& Qd) {
  kalman_predict_sized<Eigen::Dynamic, Eigen::Dynamic>(g, Ad, forcing, Qd);
}

double kalman_update(BlockGaussian& g, const BlockVector& y, const BlockMatrix& C,
                     const BlockMatrix& R) {
  return kalman_update_sized<Eigen::Dynamic, Eigen::Dynamic>(g, y, C, R);
}

double kalman_update(BlockGaussian& g, const BlockVector& y, const BlockMatrix& C,
                     const BlockMatrix& R, double& normalised_innovation_squared) {
  return kalman_update_sized<Eigen::Dynamic, Eigen::Dynamic>(g, y, C, R,
                                                             &normalised_innovation_squared);
}

}  // namespace handover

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

// The Cholesky factor and its solves: Eigen's LLT arithmetic, written out for 2 × 2, where
// Eigen's factorisation and triangular solves take a generic, non-inlined path that was most of
// the time of a 2-state step.

// S = L Lᵀ, L lower triangular; false when S is not positive definite.
template <int P>
bool cholesky(const Sized<P, P>& s, Sized<P, P>& lower) {
  if constexpr (P == 2) {
    if (!(s(0, 0) > 0.0)) return false;
    lower(0, 0) = std::sqrt(s(0, 0));
    lower(1, 0) = s(1, 0) / lower(0, 0);
    lower(0, 1) = 0.0;
    const double rest = s(1, 1) - lower(1, 0) * lower(1, 0);
    if (!(rest > 0.0)) return false;
    lower(1, 1) = std::sqrt(rest);
  } else {
    const Eigen::LLT<Sized<P, P>> factor(s);
    if (factor.info() != Eigen::Success) return false;
    lower = factor.matrixL();
  }
  return true;
}

// L⁻¹ b.
template <int P, int Cols>
Sized<P, Cols> solve_lower(const Sized<P, P>& lower, Sized<P, Cols> b) {
  if constexpr (P == 2) {
    for (int c = 0; c < b.cols(); ++c) {
      b(0, c) /= lower(0, 0);
      b(1, c) = (b(1, c) - b(0, c) * lower(1, 0)) / lower(1, 1);
    }
  } else {
    lower.template triangularView<Eigen::Lower>().solveInPlace(b);
  }
  return b;
}

// (L Lᵀ)⁻¹ b.
template <int P, int Cols>
Sized<P, Cols> solve_factored(const Sized<P, P>& lower, const Sized<P, Cols>& b) {
  Sized<P, Cols> x = solve_lower<P, Cols>(lower, b);
  if constexpr (P == 2) {
    for (int c = 0; c < x.cols(); ++c) {
      x(1, c) /= lower(1, 1);
      x(0, c) = (x(0, c) - x(1, c) * lower(1, 0)) / lower(0, 0);
    }
  } else {
    lower.transpose().template triangularView<Eigen::Upper>().solveInPlace(x);
  }
  return x;
}

}  // namespace

template <int S, int P>
void kalman_predict_mean_sized(BlockVector& mean_block, const BlockMatrix& Ad_block,
                               const BlockVector& forcing) {
  const Sized<S, S> Ad = Ad_block;
  Sized<S, 1> mean = forcing;
  mean.noalias() += Ad * Sized<S, 1>(mean_block);
  mean_block = mean;
}

template <int S, int P>
void kalman_predict_covariance_sized(BlockMatrix& covariance_block, const BlockMatrix& Ad_block,
                                     const BlockMatrix& Qd) {
  const Sized<S, S> Ad = Ad_block;
  Sized<S, S> product;
  product.noalias() = Ad * Sized<S, S>(covariance_block);
  Sized<S, S> covariance = Qd;
  covariance.noalias() += product * Ad.transpose();
  covariance_block = covariance;
}

template <int S, int P>
void kalman_predict_sized(BlockGaussian& g, const BlockMatrix& Ad, const BlockVector& forcing,
                          const BlockMatrix& Qd) {
  kalman_predict_mean_sized<S, P>(g.mean, Ad, forcing);
  kalman_predict_covariance_sized<S, P>(g.covariance, Ad, Qd);
}

template <int S, int P>
void kalman_gain_sized(const BlockMatrix& covariance_block, const BlockMatrix& C_block,
                       const BlockMatrix& R_block, KalmanGain& out) {
  const Sized<P, S> C = C_block;
  const Sized<P, P> R = R_block;
  const Sized<S, S> covariance = covariance_block;
  Sized<S, P> PCt;
  PCt.noalias() = covariance * C.transpose();
  Sized<P, P> innovation_covariance = R;
  innovation_covariance.noalias() += C * PCt;
  Sized<P, P> lower(innovation_covariance.rows(), innovation_covariance.cols());
  out.valid = cholesky<P>(innovation_covariance, lower);
  if (!out.valid) return;
  // K = P Cᵀ S⁻¹, computed as (S⁻¹ C P)ᵀ through the factor.
  const Sized<S, P> gain = solve_factored<P, S>(lower, PCt.transpose()).transpose();
  out.log_determinant = 0.0;
  for (int i = 0; i < lower.rows(); ++i) out.log_determinant += 2.0 * std::log(lower(i, i));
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
  out.gain = gain;
  out.factor = lower;
  out.covariance = updated;
}

template <int S, int P>
double kalman_condition_mean_sized(BlockVector& mean_block, const BlockVector& y,
                                   const BlockMatrix& C_block, const KalmanGain& gain,
                                   double* normalised_innovation_squared) {
  const Sized<P, S> C = C_block;
  Sized<S, 1> mean = mean_block;
  Sized<P, 1> innovation = y;
  innovation.noalias() -= C * mean;
  const Sized<P, 1> whitened = solve_lower<P, 1>(gain.factor, innovation);
  if (normalised_innovation_squared) *normalised_innovation_squared = whitened.squaredNorm();
  mean.noalias() += Sized<S, P>(gain.gain) * innovation;
  mean_block = mean;
  return -0.5 * (whitened.squaredNorm() + gain.log_determinant +
                 static_cast<double>(innovation.rows()) * std::log(2.0 * std::numbers::pi));
}

template <int S, int P>
double kalman_update_sized(BlockGaussian& g, const BlockVector& y, const BlockMatrix& C,
                           const BlockMatrix& R, double* normalised_innovation_squared) {
  KalmanGain gain;
  kalman_gain_sized<S, P>(g.covariance, C, R, gain);
  if (!gain.valid) return -std::numeric_limits<double>::infinity();
  const double log_likelihood =
      kalman_condition_mean_sized<S, P>(g.mean, y, C, gain, normalised_innovation_squared);
  g.covariance = gain.covariance;
  return log_likelihood;
}

// Both sizes of every step: the general path and the 2-state fast path.
#define HANDOVER_KALMAN_SIZES(S, P)                                                                \
  template void kalman_predict_mean_sized<S, P>(BlockVector&, const BlockMatrix&,                  \
                                                const BlockVector&);                               \
  template void kalman_predict_covariance_sized<S, P>(BlockMatrix&, const BlockMatrix&,            \
                                                      const BlockMatrix&);                         \
  template void kalman_predict_sized<S, P>(BlockGaussian&, const BlockMatrix&, const BlockVector&, \
                                           const BlockMatrix&);                                    \
  template void kalman_gain_sized<S, P>(const BlockMatrix&, const BlockMatrix&,                    \
                                        const BlockMatrix&, KalmanGain&);                          \
  template double kalman_condition_mean_sized<S, P>(                                               \
      BlockVector&, const BlockVector&, const BlockMatrix&, const KalmanGain&, double*);           \
  template double kalman_update_sized<S, P>(BlockGaussian&, const BlockVector&,                    \
                                            const BlockMatrix&, const BlockMatrix&, double*);
HANDOVER_KALMAN_SIZES(Eigen::Dynamic, Eigen::Dynamic)
HANDOVER_KALMAN_SIZES(2, 2)
#undef HANDOVER_KALMAN_SIZES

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

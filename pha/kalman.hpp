#pragma once
// Kalman prediction and update for one independent block, in Joseph form, with the
// log-likelihood of the observation computed from a Cholesky factor. Fixed-capacity matrices:
// no heap allocation.
#include "pha/discretisation.hpp"

namespace handover {

struct BlockGaussian {
  BlockVector mean;
  BlockMatrix covariance;
};

// x ← Ad x + forcing, P ← Ad P Adᵀ + Qd.
void kalman_predict(BlockGaussian& gaussian, const BlockMatrix& Ad, const BlockVector& forcing,
                    const BlockMatrix& Qd);

// Conditions on y = C x + v, v ~ N(0, R); returns log N(y; C x⁻, C P⁻ Cᵀ + R), or −∞ (leaving
// the Gaussian untouched) when the innovation covariance is not positive definite.
double kalman_update(BlockGaussian& gaussian, const BlockVector& observation, const BlockMatrix& C,
                     const BlockMatrix& R);
// The same, also giving the normalised innovation squared eᵀ S⁻¹ e (model consistency checks).
double kalman_update(BlockGaussian& gaussian, const BlockVector& observation, const BlockMatrix& C,
                     const BlockMatrix& R, double& normalised_innovation_squared);

// The half of an update that does not depend on the observation: the same for every block with
// equal C, R and predicted covariance (the axes of an isotropic model), so computed once for them.
struct KalmanGain {
  bool valid = false;            // the innovation covariance S = C P Cᵀ + R is positive definite
  BlockMatrix gain;              // K = P Cᵀ S⁻¹
  BlockMatrix factor;            // L, lower triangular: S = L Lᵀ
  BlockMatrix covariance;        // the conditioned covariance (Joseph form)
  double log_determinant = 0.0;  // log det S
};

// The same steps with the block's sizes known at compile time (Eigen::Dynamic: any size up to
// the capacity). Instantiated for <Dynamic, Dynamic> (the functions above) and <2, 2> (one axis
// of position and velocity, observed): the estimators' fast path for such blocks.
template <int States, int Observations>
void kalman_predict_sized(BlockGaussian& gaussian, const BlockMatrix& Ad,
                          const BlockVector& forcing, const BlockMatrix& Qd);
template <int States, int Observations>
double kalman_update_sized(BlockGaussian& gaussian, const BlockVector& observation,
                           const BlockMatrix& C, const BlockMatrix& R,
                           double* normalised_innovation_squared = nullptr);
// The halves of each, for blocks that share their covariance: x ← Ad x + forcing; P ← Ad P Adᵀ +
// Qd; the gain of the predicted covariance; the mean conditioned through a valid gain, returning
// the log-likelihood.
template <int States, int Observations>
void kalman_predict_mean_sized(BlockVector& mean, const BlockMatrix& Ad,
                               const BlockVector& forcing);
template <int States, int Observations>
void kalman_predict_covariance_sized(BlockMatrix& covariance, const BlockMatrix& Ad,
                                     const BlockMatrix& Qd);
template <int States, int Observations>
void kalman_gain_sized(const BlockMatrix& covariance, const BlockMatrix& C, const BlockMatrix& R,
                       KalmanGain& gain);
template <int States, int Observations>
double kalman_condition_mean_sized(BlockVector& mean, const BlockVector& observation,
                                   const BlockMatrix& C, const KalmanGain& gain,
                                   double* normalised_innovation_squared = nullptr);

}  // namespace handover

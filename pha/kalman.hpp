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

}  // namespace handover

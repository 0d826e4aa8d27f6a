#pragma once
// Moment matching: the single Gaussian with the mean and covariance of a Gaussian mixture. The
// one merging step of IMM (mixing), GPB2 (merging over the previous mode) and kbest-merge
// (merging trajectories with the same recent history).
#include <span>

#include "pha/estimator.hpp"

namespace handover {

struct WeightedGaussian {
  double weight = 0.0;  // ≥ 0, not necessarily normalised
  const HybridGaussian* gaussian = nullptr;
};

// Per block: m = Σ wᵢ mᵢ / Σ wᵢ, P = Σ wᵢ (Pᵢ + (mᵢ − m)(mᵢ − m)ᵀ) / Σ wᵢ. The merged Gaussian
// keeps the block structure: the spread of means across blocks is not kept, as every hypothesis
// carries independent blocks. `merged` must not be one of the components; weights sum to > 0.
void moment_match(std::span<const WeightedGaussian> components, size_t block_count,
                  HybridGaussian& merged);

}  // namespace handover

#include "pha/moment_matching.hpp"

namespace handover {

void moment_match(std::span<const WeightedGaussian> components, size_t block_count,
                  HybridGaussian& merged) {
  double total = 0.0;
  for (const WeightedGaussian& c : components) total += c.weight;
  for (size_t b = 0; b < block_count; ++b) {
    BlockGaussian& out = merged.blocks[b];
    const BlockGaussian& first = components.front().gaussian->blocks[b];
    out.mean.setZero(first.mean.size());
    out.covariance.setZero(first.covariance.rows(), first.covariance.cols());
    for (const WeightedGaussian& c : components)
      out.mean.noalias() += (c.weight / total) * c.gaussian->blocks[b].mean;
    for (const WeightedGaussian& c : components) {
      const BlockGaussian& g = c.gaussian->blocks[b];
      const BlockVector deviation = g.mean - out.mean;
      out.covariance.noalias() += (c.weight / total) * g.covariance;
      out.covariance.noalias() += (c.weight / total) * deviation * deviation.transpose();
    }
  }
}

}  // namespace handover

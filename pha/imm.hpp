#pragma once
// Interacting multiple model (Blom & Bar-Shalom) over the augmented discrete state
// (mode, pending/done): mix the per-state Gaussians by the step's transition probabilities,
// run one mode-matched Kalman filter per state, update the state probabilities by likelihood.
// The augmented state makes the command-dependent transitions Markov, so Table 1's outcome
// happens once at a uniformly unknown step of the window: the discrete part is exact.
#include "pha/flagged_mixture.hpp"

namespace handover {

class ImmEstimator final : public FlaggedMixtureEstimator {
 public:
  explicit ImmEstimator(const DiscreteModel& model, bool fixed_size_blocks = true)
      : FlaggedMixtureEstimator(model, fixed_size_blocks), reset_(2 * model.model.mode_count()) {}
  std::string name() const override { return "imm"; }

 private:
  void do_step(int command) override;
  std::vector<HybridGaussian> reset_;  // per source state: its Gaussian through a reset
};

}  // namespace handover

#pragma once
// Generalised pseudo-Bayesian estimator of order 2 over the augmented discrete state
// (mode, pending/done): each state's Gaussian is filtered in every mode it can move to (the
// hypotheses over the last two states), then the filters reaching the same state are merged by
// moment matching. Exact discrete transitions, as in IMM; one Kalman step per (state, next
// mode) pair instead of one per state.
#include "pha/flagged_mixture.hpp"

namespace handover {

class Gpb2Estimator final : public FlaggedMixtureEstimator {
 public:
  explicit Gpb2Estimator(const DiscreteModel& model, bool fixed_size_blocks = true);
  std::string name() const override { return "gpb2"; }

 private:
  void do_step(int command) override;

  std::vector<HybridGaussian> filtered_;  // [from × modes + to_mode]
  std::vector<double> log_likelihoods_;   // same index
  std::vector<double> fits_;              // same index: windowed NIS after the step
};

}  // namespace handover

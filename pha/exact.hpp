#pragma once
// The exact hybrid posterior for short horizons: every mode trajectory is kept, none merged,
// none pruned. The command's pending/done flag is an explicit part of each hypothesis here
// (unlike k-best, which carries its probability inside one hypothesis), so the two are
// independent derivations of the same posterior: the reference in tests.
#include "pha/estimator.hpp"

namespace handover {

class ExactEstimator final : public HybridEstimator {
 public:
  explicit ExactEstimator(const DiscreteModel& model, bool fixed_size_blocks = true,
                          size_t max_hypotheses = 200000);
  std::string name() const override { return "exact"; }

 private:
  void do_initialise(const HybridGaussian& gaussian, const Eigen::VectorXd& mode_probabilities,
                     const Eigen::VectorXd& outcome_pending) override;
  void do_step(int command) override;

  size_t max_hypotheses_;
  std::vector<Hypothesis> hypotheses_;  // pending is exactly 0 (done) or 1 (to come)
  std::vector<Hypothesis> successors_;
  std::vector<double> log_weights_;
};

}  // namespace handover

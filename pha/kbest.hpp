#pragma once
// k-best mode-trajectory enumeration (Hofbaur & Williams; the paper's estimator): keep the k
// most probable mode trajectories, each with its own Kalman filter.
#include "pha/estimator.hpp"

namespace handover {

class KBestEstimator final : public HybridEstimator {
 public:
  KBestEstimator(const DiscreteModel& model, int k);
  std::string name() const override { return "kbest"; }
  int k() const { return k_; }

 private:
  void do_initialise(const HybridGaussian& gaussian, double log_likelihood) override;
  void do_step(int command) override;

  int k_;
  std::vector<Hypothesis> hypotheses_;
  std::vector<Hypothesis> successors_;  // capacity k × modes, reserved once
  std::vector<double> log_weights_;     // scratch, same capacity
  std::vector<int> order_;
};

}  // namespace handover

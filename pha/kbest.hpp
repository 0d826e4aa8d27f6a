#pragma once
// k-best mode-trajectory enumeration (Hofbaur & Williams; the paper's estimator): keep the k
// most probable mode trajectories, each with its own Kalman filter. With a merge history it is
// the belief-state variant kbest-merge: trajectories that end in the same last modes are merged
// by moment matching before pruning, so probability reached by several paths is not split.
#include <optional>

#include "pha/estimator.hpp"
#include "pha/moment_matching.hpp"

namespace handover {

struct KBestOptions {
  int k = 20;
  // Merge trajectories whose current mode and this many earlier modes agree (0: merge by the
  // current mode alone); none: never merge (plain k-best).
  std::optional<int> merge_history_steps = std::nullopt;
  bool fixed_size_blocks = true;
};

class KBestEstimator final : public HybridEstimator {
 public:
  KBestEstimator(const DiscreteModel& model, const KBestOptions& options);
  std::string name() const override { return merge_modulus_ ? "kbest-merge" : "kbest"; }
  int k() const { return k_; }

 private:
  void do_initialise(const HybridGaussian& gaussian, const Eigen::VectorXd& mode_probabilities,
                     const Eigen::VectorXd& outcome_pending) override;
  void do_step(int command) override;
  bool each_stays(const StepCommand& step) const;
  void merge_shared_histories();
  void keep_best(double total_log_weight);

  int k_;
  uint64_t merge_modulus_ = 0;  // mode count^(history + 1); 0: no merging
  std::vector<Hypothesis> hypotheses_;
  std::vector<Hypothesis> successors_;  // capacity k × modes, reserved once
  std::vector<double> log_weights_;     // scratch, same capacity
  std::vector<int> order_;
  std::vector<WeightedGaussian> components_;
  HybridGaussian merged_;
};

}  // namespace handover

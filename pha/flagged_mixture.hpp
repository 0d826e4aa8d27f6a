#pragma once
// The common part of IMM and GPB2: one moment-matched Gaussian per augmented discrete state
// (mode, pending/done), the exact discrete transitions between them (docs/model.md's "outcome once,
// at a uniformly unknown step of the window" holds exactly, as in the exact estimator). The two
// differ only in when they merge: IMM before the Kalman step (mixing), GPB2 after it.
#include "pha/estimator.hpp"
#include "pha/moment_matching.hpp"

namespace handover {

class FlaggedMixtureEstimator : public HybridEstimator {
 protected:
  FlaggedMixtureEstimator(const DiscreteModel& model, bool fixed_size_blocks);

  int state_count() const { return 2 * model_.model.mode_count(); }
  // Starts the step: advances the clock and fills transition_.
  void begin_step(int command);
  // Adds a component (with its windowed NIS) to the merge being built.
  void add_component(double log_weight, const HybridGaussian& gaussian, double fit);
  // Moment-matches the components added since the last merge into `merged` (their fits by
  // weight into `fit`); returns the log of their total weight, −∞ (merged untouched) if none.
  double merge_components(HybridGaussian& merged, double& fit);
  // Normalises next_, makes it the current states and fills the estimate.
  void finish_step();

  std::vector<Hypothesis> states_;  // indexed by flagged_state(); log weight −∞: impossible
  std::vector<Hypothesis> next_;
  Eigen::MatrixXd transition_;  // transition_(from, to) over augmented states, this step

 private:
  void do_initialise(const HybridGaussian& gaussian, const Eigen::VectorXd& mode_probabilities,
                     const Eigen::VectorXd& outcome_pending) override;

  std::vector<double> component_log_weights_;
  std::vector<double> component_fits_;
  std::vector<WeightedGaussian> components_;
  std::vector<double> log_weights_;
};

}  // namespace handover

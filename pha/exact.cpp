#include "pha/exact.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace handover {

ExactEstimator::ExactEstimator(const DiscreteModel& model, bool fixed_size_blocks,
                               size_t max_hypotheses)
    : HybridEstimator(model, fixed_size_blocks), max_hypotheses_(max_hypotheses) {}

void ExactEstimator::do_initialise(const HybridGaussian& gaussian, const Eigen::VectorXd& prior,
                                   const Eigen::VectorXd& outcome_pending) {
  hypotheses_.clear();
  // The pending flag is explicit here: a mode splits into its done and pending trajectories.
  for (int mode = 0; mode < prior.size(); ++mode)
    for (const double pending : {0.0, 1.0}) {
      const double share = pending == 1.0 ? outcome_pending[mode] : 1.0 - outcome_pending[mode];
      if (prior[mode] * share > 0.0)
        hypotheses_.push_back({mode, std::log(prior[mode] * share), pending, gaussian});
    }
  summarise(hypotheses_, 1.0);
}

void ExactEstimator::do_step(int command) {
  const StepCommand step = clock_.advance(command);
  successors_.clear();
  for (const Hypothesis& h : hypotheses_)
    visit_flagged_successors(model_.model, step, h.mode, h.pending == 1.0,
                             [&](int to, bool pending, double probability) {
                               successors_.push_back({to, h.log_weight + std::log(probability),
                                                      pending ? 1.0 : 0.0, h.gaussian, 0, h.fit});
                               apply_reset(successors_.back().gaussian, h.mode, to);
                             });
  if (successors_.size() > max_hypotheses_)
    throw std::length_error("exact estimator: " + std::to_string(successors_.size()) +
                            " mode trajectories exceed the limit of " +
                            std::to_string(max_hypotheses_) + "; use it on short horizons only");
  log_weights_.resize(successors_.size());
  for (size_t i = 0; i < successors_.size(); ++i) {
    successors_[i].log_weight +=
        propagate(successors_[i].gaussian, successors_[i].mode, successors_[i].fit);
    log_weights_[i] = successors_[i].log_weight;
  }
  const double total = log_sum_exp(log_weights_.data(), log_weights_.size());
  for (Hypothesis& s : successors_) s.log_weight -= total;
  hypotheses_.swap(successors_);
  summarise(hypotheses_, 1.0);
}

}  // namespace handover

#include "pha/exact.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace handover {

ExactEstimator::ExactEstimator(const DiscreteModel& model, size_t max_hypotheses)
    : HybridEstimator(model), max_hypotheses_(max_hypotheses) {}

void ExactEstimator::do_initialise(const HybridGaussian& gaussian, double) {
  hypotheses_.clear();
  const Eigen::VectorXd& prior = model_.model.initial_mode_probabilities;
  for (int mode = 0; mode < prior.size(); ++mode)
    if (prior[mode] > 0.0) hypotheses_.push_back({mode, std::log(prior[mode]), 0.0, gaussian});
  summarise(hypotheses_, 1.0);
}

void ExactEstimator::do_step(int command) {
  const bool new_run = clock_.advance(command);
  const double hazard = clock_.hazard();
  successors_.clear();
  auto add = [&](const Hypothesis& parent, int mode, double probability, double pending) {
    if (probability > 0.0)
      successors_.push_back({mode, parent.log_weight + std::log(probability), pending, parent.gaussian});
  };
  for (const Hypothesis& h : hypotheses_) {
    if (command < 0) {
      const auto row = model_.model.no_command_transition.row(h.mode);
      for (int to = 0; to < row.size(); ++to) add(h, to, row[to], 0.0);
      continue;
    }
    const bool pending = new_run || h.pending == 1.0;
    if (!pending) {
      add(h, h.mode, 1.0, 0.0);
      continue;
    }
    add(h, h.mode, 1.0 - hazard, 1.0);  // the outcome is still to come
    const Eigen::MatrixXd& T = model_.model.transitions[command];
    for (int to = 0; to < T.cols(); ++to) add(h, to, hazard * T(h.mode, to), 0.0);
  }
  if (successors_.size() > max_hypotheses_)
    throw std::length_error("exact estimator: " + std::to_string(successors_.size()) +
                            " mode trajectories exceed the limit of " +
                            std::to_string(max_hypotheses_) + "; use it on short horizons only");
  log_weights_.resize(successors_.size());
  for (size_t i = 0; i < successors_.size(); ++i) {
    successors_[i].log_weight += propagate(successors_[i].gaussian, successors_[i].mode);
    log_weights_[i] = successors_[i].log_weight;
  }
  const double total = log_sum_exp(log_weights_.data(), log_weights_.size());
  for (Hypothesis& s : successors_) s.log_weight -= total;
  hypotheses_.swap(successors_);
  summarise(hypotheses_, 1.0);
}

}  // namespace handover

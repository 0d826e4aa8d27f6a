#include "pha/kbest.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace handover {

KBestEstimator::KBestEstimator(const DiscreteModel& model, int k) : HybridEstimator(model), k_(k) {
  if (k < 1) throw std::invalid_argument("k must be at least 1");
  const size_t capacity = static_cast<size_t>(k) * model.model.mode_count();
  hypotheses_.reserve(capacity);
  successors_.reserve(capacity);
  log_weights_.reserve(capacity);
  order_.reserve(capacity);
}

void KBestEstimator::do_initialise(const HybridGaussian& gaussian, double) {
  hypotheses_.clear();
  const Eigen::VectorXd& prior = model_.model.initial_mode_probabilities;
  for (int mode = 0; mode < prior.size(); ++mode)
    if (prior[mode] > 0.0) hypotheses_.push_back({mode, std::log(prior[mode]), 0.0, gaussian});
  // The prior's modes are equally likely to have produced the first observation.
  if (static_cast<int>(hypotheses_.size()) > k_) {
    std::partial_sort(hypotheses_.begin(), hypotheses_.begin() + k_, hypotheses_.end(),
                      [](const Hypothesis& a, const Hypothesis& b) { return a.log_weight > b.log_weight; });
    hypotheses_.resize(k_);
  }
  log_weights_.clear();
  for (const Hypothesis& h : hypotheses_) log_weights_.push_back(h.log_weight);
  const double total = log_sum_exp(log_weights_.data(), log_weights_.size());
  for (Hypothesis& h : hypotheses_) h.log_weight -= total;
  summarise(hypotheses_, 1.0);
}

void KBestEstimator::do_step(int command) {
  const bool new_run = clock_.advance(command);
  const double hazard = clock_.hazard();
  successors_.clear();
  auto add = [&](const Hypothesis& parent, int mode, double probability, double pending) {
    successors_.push_back({mode, parent.log_weight + std::log(probability), pending, parent.gaussian});
  };
  for (const Hypothesis& h : hypotheses_) {
    if (command < 0) {
      const auto row = model_.model.no_command_transition.row(h.mode);
      for (int to = 0; to < row.size(); ++to)
        if (row[to] > 0.0) add(h, to, row[to], 0.0);
      continue;
    }
    const Eigen::MatrixXd& T = model_.model.transitions[command];
    const double pending = new_run ? 1.0 : h.pending;
    const double happens_now = pending * hazard;
    // Staying covers: the outcome happens now and is "stay", it is still to come, or it came.
    const double stay = 1.0 - happens_now * (1.0 - T(h.mode, h.mode));
    if (stay > 0.0) add(h, h.mode, stay, pending * (1.0 - hazard) / stay);
    if (happens_now > 0.0)
      for (int to = 0; to < T.cols(); ++to)
        if (to != h.mode && T(h.mode, to) > 0.0) add(h, to, happens_now * T(h.mode, to), 0.0);
  }
  log_weights_.resize(successors_.size());
  for (size_t i = 0; i < successors_.size(); ++i) {
    Hypothesis& s = successors_[i];
    s.log_weight += propagate(s.gaussian, s.mode);
    log_weights_[i] = s.log_weight;
  }
  const double total = log_sum_exp(log_weights_.data(), log_weights_.size());
  order_.resize(successors_.size());
  std::iota(order_.begin(), order_.end(), 0);
  const size_t kept = std::min<size_t>(k_, successors_.size());
  // Ties broken by index, so the kept set never depends on the sort's internals.
  std::partial_sort(order_.begin(), order_.begin() + kept, order_.end(), [&](int a, int b) {
    return log_weights_[a] != log_weights_[b] ? log_weights_[a] > log_weights_[b] : a < b;
  });
  hypotheses_.clear();
  for (size_t i = 0; i < kept; ++i) hypotheses_.push_back(successors_[order_[i]]);
  for (size_t i = 0; i < kept; ++i) log_weights_[i] = hypotheses_[i].log_weight;
  const double kept_total = log_sum_exp(log_weights_.data(), kept);
  for (Hypothesis& h : hypotheses_) h.log_weight -= kept_total;
  summarise(hypotheses_, std::exp(kept_total - total));
}

}  // namespace handover

#include "pha/kbest.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace handover {

KBestEstimator::KBestEstimator(const DiscreteModel& model, const KBestOptions& options)
    : HybridEstimator(model, options.fixed_size_blocks), k_(options.k) {
  if (k_ < 1) throw std::invalid_argument("k must be at least 1");
  const int modes = model.model.mode_count();
  if (options.merge_history_steps) {
    if (*options.merge_history_steps < 0)
      throw std::invalid_argument("merge history must be at least 0 steps");
    merge_modulus_ = 1;
    for (int i = 0; i <= *options.merge_history_steps; ++i) {
      if (merge_modulus_ > std::numeric_limits<uint64_t>::max() / modes)
        throw std::invalid_argument("merge history of " +
                                    std::to_string(*options.merge_history_steps) +
                                    " steps does not fit a 64-bit key");
      merge_modulus_ *= modes;
    }
  }
  // Without merging, blocks filtered alike keep equal covariances (the fast path shares them).
  if (options.fixed_size_blocks && !merge_modulus_) share_equal_covariances();
  const size_t capacity = static_cast<size_t>(k_) * modes;
  hypotheses_.reserve(capacity);
  successors_.reserve(capacity);
  log_weights_.reserve(capacity);
  order_.reserve(capacity);
  components_.reserve(capacity);
  reserve_summary(k_);
}

void KBestEstimator::do_initialise(const HybridGaussian& gaussian, const Eigen::VectorXd& prior,
                                   const Eigen::VectorXd& outcome_pending) {
  successors_.clear();
  for (int mode = 0; mode < prior.size(); ++mode)
    if (prior[mode] > 0.0)
      successors_.push_back({mode, std::log(prior[mode]), outcome_pending[mode], gaussian,
                             static_cast<uint64_t>(mode)});
  // The prior's modes are equally likely to have produced the first observation.
  log_weights_.resize(successors_.size());
  for (size_t i = 0; i < successors_.size(); ++i) log_weights_[i] = successors_[i].log_weight;
  keep_best(log_sum_exp(log_weights_.data(), log_weights_.size()));
}

// True when every hypothesis has one successor, in its own mode with probability 1 (a quiet step):
// the hypotheses can then be advanced in place instead of copied.
bool KBestEstimator::each_stays(const StepCommand& step) const {
  for (const Hypothesis& h : hypotheses_) {
    int successors = 0;
    bool stays = true;
    visit_carried_successors(model_.model, step, h.mode, h.pending,
                             [&](int to, double probability, double) {
                               ++successors;
                               stays = stays && to == h.mode && probability == 1.0;
                             });
    if (successors != 1 || !stays) return false;
  }
  return true;
}

void KBestEstimator::do_step(int command) {
  const StepCommand step = clock_.advance(command);
  const uint64_t modes = static_cast<uint64_t>(model_.model.mode_count());
  const bool in_place = each_stays(step);
  successors_.clear();
  for (Hypothesis& h : hypotheses_) {
    const int from = h.mode;
    const uint64_t recent_modes = h.recent_modes;
    visit_carried_successors(
        model_.model, step, from, h.pending, [&](int to, double probability, double pending) {
          Hypothesis& s = in_place ? h : successors_.emplace_back(h);  // at most one copy
          s.mode = to;
          s.log_weight += probability == 1.0 ? 0.0 : std::log(probability);
          s.pending = pending;
          s.recent_modes = merge_modulus_ ? (recent_modes * modes + to) % merge_modulus_ : 0;
          apply_reset(s.gaussian, from, to);
        });
  }
  if (in_place) hypotheses_.swap(successors_);
  log_weights_.resize(successors_.size());
  for (size_t i = 0; i < successors_.size(); ++i) {
    Hypothesis& s = successors_[i];
    s.log_weight += propagate(s.gaussian, s.mode, s.fit);
    log_weights_[i] = s.log_weight;
  }
  const double total = log_sum_exp(log_weights_.data(), log_weights_.size());
  if (merge_modulus_) merge_shared_histories();
  keep_best(total);
}

// Each group of successors with the same recent modes becomes its first member, carrying the
// group's weight, its moment-matched Gaussian and its pending probability; the rest get weight 0.
void KBestEstimator::merge_shared_histories() {
  order_.resize(successors_.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    const uint64_t ka = successors_[a].recent_modes, kb = successors_[b].recent_modes;
    return ka != kb ? ka < kb : a < b;
  });
  for (size_t first = 0; first < order_.size();) {
    size_t end = first + 1;
    while (end < order_.size() &&
           successors_[order_[end]].recent_modes == successors_[order_[first]].recent_modes)
      ++end;
    if (end - first > 1) {
      double largest = -std::numeric_limits<double>::infinity();
      for (size_t i = first; i < end; ++i)
        largest = std::max(largest, successors_[order_[i]].log_weight);
      if (std::isfinite(largest)) {
        components_.clear();
        double weight_sum = 0.0, pending_sum = 0.0, fit_sum = 0.0;
        for (size_t i = first; i < end; ++i) {
          const Hypothesis& s = successors_[order_[i]];
          const double w = std::exp(s.log_weight - largest);
          components_.push_back({w, &s.gaussian});
          weight_sum += w;
          pending_sum += w * s.pending;
          fit_sum += w * s.fit;
        }
        moment_match(components_, model_.blocks.size(), merged_);
        Hypothesis& kept = successors_[order_[first]];
        kept.gaussian = merged_;
        kept.log_weight = largest + std::log(weight_sum);
        kept.pending = pending_sum / weight_sum;
        kept.fit = fit_sum / weight_sum;
        for (size_t i = first + 1; i < end; ++i)
          successors_[order_[i]].log_weight = -std::numeric_limits<double>::infinity();
      }
    }
    first = end;
  }
  for (size_t i = 0; i < successors_.size(); ++i) log_weights_[i] = successors_[i].log_weight;
}

// Keeps the k heaviest successors of nonzero weight, renormalised; the captured mass is their
// share of `total_log_weight`, the weight of all successors.
void KBestEstimator::keep_best(double total_log_weight) {
  const size_t live = static_cast<size_t>(std::count_if(log_weights_.begin(), log_weights_.end(),
                                                        [](double w) { return std::isfinite(w); }));
  const size_t kept = std::min<size_t>(k_, std::max<size_t>(live, 1));
  if (kept == successors_.size()) {
    hypotheses_.swap(successors_);  // all kept: no selection, no copy, in successor order
  } else {
    // Ties broken by index, so the kept set never depends on the sort's internals.
    const auto heavier = [&](int a, int b) {
      return log_weights_[a] != log_weights_[b] ? log_weights_[a] > log_weights_[b] : a < b;
    };
    order_.resize(successors_.size());
    std::iota(order_.begin(), order_.end(), 0);
    std::nth_element(order_.begin(), order_.begin() + kept, order_.end(), heavier);
    std::sort(order_.begin(), order_.begin() + kept, heavier);
    hypotheses_.clear();
    for (size_t i = 0; i < kept; ++i) hypotheses_.push_back(successors_[order_[i]]);
  }
  for (size_t i = 0; i < kept; ++i) log_weights_[i] = hypotheses_[i].log_weight;
  const double kept_total = log_sum_exp(log_weights_.data(), kept);
  for (Hypothesis& h : hypotheses_) h.log_weight -= kept_total;
  summarise(hypotheses_, std::exp(kept_total - total_log_weight));
}

}  // namespace handover

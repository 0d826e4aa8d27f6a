#include "pha/flagged_mixture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace handover {

FlaggedMixtureEstimator::FlaggedMixtureEstimator(const DiscreteModel& model, bool fixed_size_blocks)
    : HybridEstimator(model, fixed_size_blocks) {
  const int n = state_count();
  states_.resize(n);
  next_.resize(n);
  for (int s = 0; s < n; ++s) {
    states_[s].mode = next_[s].mode = s / 2;
    states_[s].pending = next_[s].pending = s % 2;
  }
  transition_ = Eigen::MatrixXd::Zero(n, n);
  component_log_weights_.reserve(n * model.model.mode_count());
  component_fits_.reserve(n * model.model.mode_count());
  components_.reserve(n * model.model.mode_count());
  log_weights_.resize(n);
}

void FlaggedMixtureEstimator::do_initialise(const HybridGaussian& gaussian,
                                            const Eigen::VectorXd& prior,
                                            const Eigen::VectorXd& outcome_pending) {
  for (Hypothesis& s : states_) {
    s.gaussian = gaussian;  // every state holds a finite Gaussian, so zero weights sum safely
    s.fit = 0.0;
    const double share = s.pending == 1.0 ? outcome_pending[s.mode] : 1.0 - outcome_pending[s.mode];
    s.log_weight = prior[s.mode] * share > 0.0 ? std::log(prior[s.mode] * share)
                                               : -std::numeric_limits<double>::infinity();
  }
  for (Hypothesis& s : next_) s.gaussian = gaussian;
  summarise(states_, 1.0);
}

void FlaggedMixtureEstimator::begin_step(int command) {
  flagged_transition_matrix(model_.model, clock_.advance(command), transition_);
}

void FlaggedMixtureEstimator::add_component(double log_weight, const HybridGaussian& gaussian,
                                            double fit) {
  if (log_weight == -std::numeric_limits<double>::infinity()) return;
  component_log_weights_.push_back(log_weight);
  component_fits_.push_back(fit);
  components_.push_back({0.0, &gaussian});
}

double FlaggedMixtureEstimator::merge_components(HybridGaussian& merged, double& fit) {
  double log_total = -std::numeric_limits<double>::infinity();
  if (!components_.empty()) {
    // Weights relative to the largest, so none underflows to 0 unless negligible beside it.
    const double largest =
        *std::max_element(component_log_weights_.begin(), component_log_weights_.end());
    double sum = 0.0, fit_sum = 0.0;
    for (size_t i = 0; i < components_.size(); ++i) {
      sum += components_[i].weight = std::exp(component_log_weights_[i] - largest);
      fit_sum += components_[i].weight * component_fits_[i];
    }
    moment_match(components_, model_.blocks.size(), merged);
    fit = fit_sum / sum;
    log_total = largest + std::log(sum);
  }
  component_log_weights_.clear();
  component_fits_.clear();
  components_.clear();
  return log_total;
}

void FlaggedMixtureEstimator::finish_step() {
  for (size_t s = 0; s < next_.size(); ++s) log_weights_[s] = next_[s].log_weight;
  const double total = log_sum_exp(log_weights_.data(), log_weights_.size());
  for (Hypothesis& s : next_) s.log_weight -= total;
  states_.swap(next_);
  summarise(states_, 1.0);
}

}  // namespace handover

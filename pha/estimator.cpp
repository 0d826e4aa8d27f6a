#include "pha/estimator.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pha/exact.hpp"
#include "pha/gpb2.hpp"
#include "pha/imm.hpp"
#include "pha/kbest.hpp"

namespace handover {
namespace {

// Below this a likelihood is no longer a normal double: exp() of it is subnormal or zero, so
// no hypothesis explains the observation and their relative weights mean nothing.
const double kUnderflowLogLikelihood = std::log(std::numeric_limits<double>::min());

// Necessary for positive definiteness and cheap (no factorisation, no heap): a finite,
// positive diagonal and every correlation within [−1, 1].
// A zero variance is allowed: a state known exactly (a mode-entry state reset to a constant).
bool plausibly_positive_definite(const BlockMatrix& covariance) {
  for (int i = 0; i < covariance.rows(); ++i) {
    if (!std::isfinite(covariance(i, i)) || covariance(i, i) < 0.0) return false;
    for (int j = 0; j < i; ++j)
      if (!(covariance(i, j) * covariance(i, j) <= covariance(i, i) * covariance(j, j)))
        return false;
  }
  return true;
}

}  // namespace

const char* to_string(Recovery recovery) {
  switch (recovery) {
    case Recovery::none:
      return "none";
    case Recovery::likelihood_underflow:
      return "likelihood_underflow";
    case Recovery::covariance_lost:
      return "covariance_lost";
    case Recovery::non_finite_estimate:
      return "non_finite_estimate";
  }
  return "unknown";
}

StepCommand CommandClock::advance(int command) {
  const bool new_run = command >= 0 && command != previous_;
  step_in_run_ = new_run ? 0 : step_in_run_ + 1;
  previous_ = command;
  const int remaining = window_steps_ - step_in_run_;
  return {command, new_run, remaining <= 1 ? 1.0 : 1.0 / remaining};
}

double windowed_nis_threshold(int observation_size, int window_steps,
                              double false_alarm_probability) {
  const double decay = 1.0 - 1.0 / window_steps;
  if (window_steps == 1)
    return boost::math::quantile(boost::math::complement(boost::math::chi_squared(observation_size),
                                                         false_alarm_probability));
  const double scale = 1.0 / (1.0 + decay);
  const double dof = observation_size * (1.0 + decay) / (1.0 - decay);
  return scale * boost::math::quantile(boost::math::complement(boost::math::chi_squared(dof),
                                                               false_alarm_probability));
}

double log_sum_exp(const double* values, size_t count) {
  double largest = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < count; ++i) largest = std::max(largest, values[i]);
  if (!std::isfinite(largest)) return largest;
  double sum = 0.0;
  for (size_t i = 0; i < count; ++i) sum += std::exp(values[i] - largest);
  return largest + std::log(sum);
}

HybridEstimator::HybridEstimator(const DiscreteModel& model, bool fixed_size_blocks)
    : model_(model), clock_(model.model.command_window_steps) {
  fixed_size_blocks_ = fixed_size_blocks;
  for (const StateBlock& block : model.blocks)
    if (block.states.size() != 2 || block.observations.size() != 2) fixed_size_blocks_ = false;
  const int n = model.model.state_size();
  estimate_.mode_probabilities = Eigen::VectorXd::Zero(model.model.mode_count());
  estimate_.state_mean = Eigen::VectorXd::Zero(n);
  estimate_.state_covariance = Eigen::MatrixXd::Zero(n, n);
  forcing_.resize(model.modes.size() * model.blocks.size());
  reset_offset_.resize(model.modes.size() * model.modes.size() * model.blocks.size());
  fit_decay_ = 1.0 - 1.0 / model.model.validity.window_steps;
  estimate_.model_fit_threshold =
      windowed_nis_threshold(model.model.observation_size(), model.model.validity.window_steps,
                             model.model.validity.false_alarm_probability);
  deviation_ = Eigen::VectorXd::Zero(n);
  weighted_deviation_ = deviation_;
  outcome_pending_ = Eigen::VectorXd::Zero(model.model.mode_count());
  previous_mode_probabilities_ = outcome_pending_;
  previous_outcome_pending_ = outcome_pending_;
}

HybridGaussian HybridEstimator::condition_prior(
    const Eigen::Ref<const Eigen::VectorXd>& observation) const {
  HybridGaussian gaussian;
  for (size_t b = 0; b < model_.blocks.size(); ++b) {
    const StateBlock& block = model_.blocks[b];
    BlockGaussian& g = gaussian.blocks[b];
    g.mean.resize(block.states.size());
    for (size_t i = 0; i < block.states.size(); ++i)
      g.mean[i] = model_.model.initial_state_mean[block.states[i]];
    g.covariance = block.initial_covariance;
    BlockVector y(block.observations.size());
    for (size_t i = 0; i < block.observations.size(); ++i)
      y[i] = observation[block.observations[i]];
    kalman_update(g, y, block.C, block.R);
  }
  return gaussian;
}

void HybridEstimator::initialise(const Eigen::Ref<const Eigen::VectorXd>& observation) {
  if (observation.size() != model_.model.observation_size())
    throw std::invalid_argument("observation has the wrong size");
  if (!observation.allFinite()) throw std::invalid_argument("observation is not finite");
  clock_.reset();
  outcome_pending_.setZero();
  do_initialise(condition_prior(observation), model_.model.initial_mode_probabilities,
                outcome_pending_);
  estimate_.recovered = Recovery::none;
}

void HybridEstimator::step(int command, const Eigen::Ref<const Eigen::VectorXd>& input,
                           const Eigen::Ref<const Eigen::VectorXd>& observation) {
  if (command >= static_cast<int>(model_.model.commands.size()))
    throw std::invalid_argument("command index out of range");
  if (!observation.allFinite() || !input.allFinite())
    throw std::invalid_argument("observation or input is not finite");
  const size_t blocks = model_.blocks.size();
  for (size_t mode = 0; mode < model_.modes.size(); ++mode) {
    const DiscreteMode& d = model_.modes[mode];
    for (size_t b = 0; b < blocks; ++b) {
      const StateBlock& block = model_.blocks[b];
      BlockVector& f = forcing_[mode * blocks + b];
      f.resize(block.states.size());
      for (size_t i = 0; i < block.states.size(); ++i)
        f[i] = d.cd[block.states[i]] + d.Bd.row(block.states[i]).dot(input);
    }
  }
  const size_t modes = model_.modes.size();
  for (size_t t = 0; t < modes * modes && !model_.model.resets.empty(); ++t) {
    const auto& reset = model_.model.resets[t];
    if (!reset) continue;
    for (size_t b = 0; b < blocks; ++b) {
      const StateBlock& block = model_.blocks[b];
      BlockVector& r = reset_offset_[t * blocks + b];
      r.resize(block.states.size());
      for (size_t i = 0; i < block.states.size(); ++i)
        r[i] = reset->r[block.states[i]] + reset->G.row(block.states[i]).dot(input);
    }
  }
  for (size_t b = 0; b < blocks; ++b) {
    const StateBlock& block = model_.blocks[b];
    observation_[b].resize(block.observations.size());
    for (size_t i = 0; i < block.observations.size(); ++i)
      observation_[b][i] = observation[block.observations[i]];
  }
  previous_mode_probabilities_ = estimate_.mode_probabilities;
  previous_outcome_pending_ = outcome_pending_;
  best_log_likelihood_ = -std::numeric_limits<double>::infinity();
  covariance_lost_ = false;
  do_step(command);
  estimate_.recovered = diagnose();
  if (estimate_.recovered != Recovery::none) recover(estimate_.recovered, observation);
}

Recovery HybridEstimator::diagnose() const {
  if (covariance_lost_) return Recovery::covariance_lost;
  // NaN log-likelihoods never raise the best above −∞, so all-NaN counts as underflow.
  if (!(best_log_likelihood_ >= kUnderflowLogLikelihood)) return Recovery::likelihood_underflow;
  const EstimateStep& e = estimate_;
  if (!e.mode_probabilities.allFinite() || !e.state_mean.allFinite() ||
      !e.state_covariance.allFinite() || !std::isfinite(e.captured_mass))
    return Recovery::non_finite_estimate;
  return Recovery::none;
}

// Starts afresh from this observation, as initialise() does, keeping what is still known about
// the modes: the marginals and pending outcomes before the step if they are a distribution,
// else the prior. The command clock runs on.
void HybridEstimator::recover(Recovery reason,
                              const Eigen::Ref<const Eigen::VectorXd>& observation) {
  const Eigen::VectorXd& previous = previous_mode_probabilities_;
  const bool usable = previous.allFinite() && previous.minCoeff() >= 0.0 &&
                      std::abs(previous.sum() - 1.0) < 1e-6 &&
                      previous_outcome_pending_.allFinite();
  if (!usable) previous_outcome_pending_.setZero();
  do_initialise(condition_prior(observation),
                usable ? previous : model_.model.initial_mode_probabilities,
                previous_outcome_pending_);
  estimate_.recovered = reason;
}

double HybridEstimator::propagate(HybridGaussian& gaussian, int mode, double& fit) {
  return fixed_size_blocks_ ? propagate_sized<2, 2>(gaussian, mode, fit)
                            : propagate_sized<Eigen::Dynamic, Eigen::Dynamic>(gaussian, mode, fit);
}

template <int S, int P>
double HybridEstimator::propagate_sized(HybridGaussian& gaussian, int mode, double& fit) {
  const size_t blocks = model_.blocks.size();
  double log_likelihood = 0.0, nis = 0.0;
  for (size_t b = 0; b < blocks; ++b) {
    const StateBlock& block = model_.blocks[b];
    BlockGaussian& g = gaussian.blocks[b];
    const int twin = share_covariances_ ? block.same_covariance_as : -1;
    kalman_predict_mean_sized<S, P>(g.mean, block.Ad[mode], forcing_[mode * blocks + b]);
    if (twin < 0) {
      kalman_predict_covariance_sized<S, P>(g.covariance, block.Ad[mode], block.Qd[mode]);
      kalman_gain_sized<S, P>(g.covariance, block.C, block.R, gains_[b]);
    }
    const KalmanGain& gain = gains_[twin < 0 ? b : twin];
    double block_nis = 0.0;
    if (gain.valid) {
      log_likelihood +=
          kalman_condition_mean_sized<S, P>(g.mean, observation_[b], block.C, gain, &block_nis);
      if (twin < 0) g.covariance = gain.covariance;
    } else {
      log_likelihood += -std::numeric_limits<double>::infinity();  // the Gaussian stays predicted
    }
    nis += block_nis;
    if (twin >= 0)
      g.covariance = gaussian.blocks[twin].covariance;
    else
      covariance_lost_ = covariance_lost_ || !plausibly_positive_definite(g.covariance);
  }
  fit = fit_decay_ * fit + nis;
  best_log_likelihood_ = std::max(best_log_likelihood_, log_likelihood);
  return log_likelihood;
}

void HybridEstimator::apply_reset(HybridGaussian& gaussian, int from, int to) const {
  if (!has_reset(from, to)) return;
  const size_t blocks = model_.blocks.size();
  const size_t transition = static_cast<size_t>(from) * model_.modes.size() + to;
  for (size_t b = 0; b < blocks; ++b) {
    const StateBlock& block = model_.blocks[b];
    kalman_predict(gaussian.blocks[b], block.reset_R[transition],
                   reset_offset_[transition * blocks + b], block.reset_Q[transition]);
  }
}

void HybridEstimator::summarise(std::span<const Hypothesis> hypotheses, double captured_mass) {
  EstimateStep& e = estimate_;
  e.mode_probabilities.setZero();
  e.state_mean.setZero();
  e.state_covariance.setZero();
  e.hypotheses = 0;
  outcome_pending_.setZero();
  e.model_fit = std::numeric_limits<double>::infinity();
  weights_.resize(hypotheses.size());
  for (size_t k = 0; k < hypotheses.size(); ++k) {
    const Hypothesis& h = hypotheses[k];
    const double w = weights_[k] = std::exp(h.log_weight);
    if (w == 0.0) continue;  // impossible states (IMM, GPB2) hold stale Gaussians
    ++e.hypotheses;
    e.model_fit = std::min(e.model_fit, h.fit);
    e.mode_probabilities[h.mode] += w;
    outcome_pending_[h.mode] += w * h.pending;
    for (size_t b = 0; b < model_.blocks.size(); ++b) {
      const auto& states = model_.blocks[b].states;
      for (size_t i = 0; i < states.size(); ++i)
        e.state_mean[states[i]] += w * h.gaussian.blocks[b].mean[i];
    }
  }
  // Mixture covariance: Σ w (P + (m − m̄)(m − m̄)ᵀ), within blocks; the spread of means couples
  // blocks too, so the cross terms are filled from the means. Summed in the lower triangle, then
  // mirrored: the result is symmetric to the bit.
  const int n = static_cast<int>(deviation_.size());
  for (size_t k = 0; k < hypotheses.size(); ++k) {
    const Hypothesis& h = hypotheses[k];
    const double w = weights_[k];
    if (w == 0.0) continue;
    Eigen::VectorXd& deviation = deviation_;
    for (size_t b = 0; b < model_.blocks.size(); ++b) {
      const auto& states = model_.blocks[b].states;
      for (size_t i = 0; i < states.size(); ++i) {
        deviation[states[i]] = h.gaussian.blocks[b].mean[i] - e.state_mean[states[i]];
        for (size_t j = 0; j < states.size(); ++j)
          if (states[i] >= states[j])
            e.state_covariance(states[i], states[j]) += w * h.gaussian.blocks[b].covariance(i, j);
      }
    }
    weighted_deviation_ = w * deviation;
    for (int j = 0; j < n; ++j)
      e.state_covariance.col(j).tail(n - j) += deviation[j] * weighted_deviation_.tail(n - j);
  }
  for (int j = 1; j < n; ++j)
    for (int i = 0; i < j; ++i) e.state_covariance(i, j) = e.state_covariance(j, i);
  for (int m = 0; m < outcome_pending_.size(); ++m)
    if (e.mode_probabilities[m] > 0.0) outcome_pending_[m] /= e.mode_probabilities[m];
  e.mode_probabilities.maxCoeff(&e.map_mode);
  e.captured_mass = captured_mass;
  if (e.hypotheses == 0) e.model_fit = 0.0;
  e.model_explains_data = e.model_fit <= e.model_fit_threshold;
}

std::unique_ptr<HybridEstimator> make_estimator(const std::string& name, const DiscreteModel& model,
                                                const EstimatorOptions& options) {
  const bool fixed = options.fixed_size_blocks;
  if (name == "kbest")
    return std::make_unique<KBestEstimator>(model, KBestOptions{options.k, {}, fixed});
  if (name == "kbest-merge")
    return std::make_unique<KBestEstimator>(
        model, KBestOptions{options.k, options.merge_history_steps, fixed});
  if (name == "imm") return std::make_unique<ImmEstimator>(model, fixed);
  if (name == "gpb2") return std::make_unique<Gpb2Estimator>(model, fixed);
  if (name == "exact") return std::make_unique<ExactEstimator>(model, fixed);
  std::string known;
  for (const char* n : kEstimatorNames) known += (known.empty() ? "" : ", ") + std::string(n);
  throw std::invalid_argument("unknown estimator '" + name + "'; known: " + known);
}

}  // namespace handover

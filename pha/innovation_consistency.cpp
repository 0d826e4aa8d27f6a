#include "pha/innovation_consistency.hpp"

#include <boost/math/distributions/chi_squared.hpp>
#include <sstream>
#include <stdexcept>

#include "pha/kalman.hpp"

namespace handover {
namespace {

BlockVector block_observation(const StateBlock& block, const Eigen::VectorXd& observation) {
  BlockVector y(block.observations.size());
  for (size_t i = 0; i < block.observations.size(); ++i) y[i] = observation[block.observations[i]];
  return y;
}

}  // namespace

InnovationConsistency innovation_consistency(const DiscreteModel& model,
                                             const EstimatorInputs& inputs,
                                             const std::vector<int>& modes,
                                             const ConsistencyOptions& options) {
  const size_t samples = inputs.times_s.size();
  if (modes.size() != samples) throw std::invalid_argument("one mode per sample is needed");
  if (samples < 2) throw std::invalid_argument("consistency needs at least two samples");
  for (int mode : modes)
    if (mode < 0 || mode >= model.model.mode_count())
      throw std::invalid_argument("mode index " + std::to_string(mode) + " is not in the model");

  std::vector<BlockGaussian> gaussians(model.blocks.size());
  for (size_t b = 0; b < model.blocks.size(); ++b) {
    const StateBlock& block = model.blocks[b];
    BlockGaussian& g = gaussians[b];
    g.mean.resize(block.states.size());
    for (size_t i = 0; i < block.states.size(); ++i)
      g.mean[i] = model.model.initial_state_mean[block.states[i]];
    g.covariance = block.initial_covariance;
    kalman_update(g, block_observation(block, inputs.observations.col(0)), block.C, block.R);
  }
  InnovationConsistency result;
  result.confidence = options.confidence;
  result.observation_size = model.model.observation_size();
  Eigen::VectorXd held(inputs.inputs.rows());
  for (size_t k = 1; k < samples; ++k) {
    held = 0.5 * (inputs.inputs.col(k - 1) + inputs.inputs.col(k));
    const DiscreteMode& d = model.modes[modes[k]];
    const Eigen::VectorXd forcing = d.Bd * held + d.cd;
    const Eigen::VectorXd observation = inputs.observations.col(k);
    double step_nis = 0.0;  // blocks are independent: their NIS add up to the whole step's
    for (size_t b = 0; b < model.blocks.size(); ++b) {
      const StateBlock& block = model.blocks[b];
      BlockVector block_forcing(block.states.size());
      for (size_t i = 0; i < block.states.size(); ++i) block_forcing[i] = forcing[block.states[i]];
      kalman_predict(gaussians[b], block.Ad[modes[k]], block_forcing, block.Qd[modes[k]]);
      double block_nis = 0.0;
      kalman_update(gaussians[b], block_observation(block, observation), block.C, block.R,
                    block_nis);
      step_nis += block_nis;
    }
    result.nis.push_back(step_nis);
  }
  result.steps = static_cast<int>(result.nis.size());
  double sum = 0.0;
  for (double value : result.nis) sum += value;
  result.mean_nis = sum / result.steps;
  const boost::math::chi_squared distribution(static_cast<double>(result.steps) *
                                              result.observation_size);
  const double tail = 0.5 * (1.0 - options.confidence);
  result.lower_bound = boost::math::quantile(distribution, tail) / result.steps;
  result.upper_bound = boost::math::quantile(distribution, 1.0 - tail) / result.steps;
  result.consistent =
      result.mean_nis >= result.lower_bound && result.mean_nis <= result.upper_bound;
  return result;
}

std::string InnovationConsistency::BriefReport() const {
  std::ostringstream text;
  text.precision(4);
  text << "Mean NIS " << mean_nis << " over " << steps << " steps (p = " << observation_size
       << "); " << confidence * 100.0 << " % interval [" << lower_bound << ", " << upper_bound
       << "]: the model is " << (consistent ? "consistent" : "NOT consistent") << " with the trace"
       << (consistent ? "."
                      : (mean_nis > upper_bound ? " (innovations too large)."
                                                : " (innovations too small)."));
  return text.str();
}

}  // namespace handover

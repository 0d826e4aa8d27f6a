#include "pha/gpb2.hpp"

#include <cmath>
#include <limits>

namespace handover {

Gpb2Estimator::Gpb2Estimator(const DiscreteModel& model, bool fixed_size_blocks)
    : FlaggedMixtureEstimator(model, fixed_size_blocks) {
  filtered_.resize(static_cast<size_t>(state_count()) * model.model.mode_count());
  log_likelihoods_.resize(filtered_.size());
  fits_.resize(filtered_.size());
}

void Gpb2Estimator::do_step(int command) {
  begin_step(command);
  const int n = state_count(), modes = model_.model.mode_count();
  constexpr double impossible = -std::numeric_limits<double>::infinity();
  for (int from = 0; from < n; ++from)
    for (int mode = 0; mode < modes; ++mode) {
      const size_t pair = static_cast<size_t>(from) * modes + mode;
      const bool reachable = states_[from].log_weight != impossible &&
                             (transition_(from, flagged_state(mode, false)) > 0.0 ||
                              transition_(from, flagged_state(mode, true)) > 0.0);
      log_likelihoods_[pair] = impossible;
      if (!reachable) continue;
      filtered_[pair] = states_[from].gaussian;
      apply_reset(filtered_[pair], states_[from].mode, mode);
      fits_[pair] = states_[from].fit;
      log_likelihoods_[pair] = propagate(filtered_[pair], mode, fits_[pair]);
    }
  for (int to = 0; to < n; ++to) {
    Hypothesis& next = next_[to];
    for (int from = 0; from < n; ++from) {
      const size_t pair = static_cast<size_t>(from) * modes + next.mode;
      if (transition_(from, to) > 0.0)
        add_component(
            states_[from].log_weight + std::log(transition_(from, to)) + log_likelihoods_[pair],
            filtered_[pair], fits_[pair]);
    }
    next.log_weight = merge_components(next.gaussian, next.fit);
  }
  finish_step();
}

}  // namespace handover

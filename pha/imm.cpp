#include "pha/imm.hpp"

#include <cmath>
#include <limits>

namespace handover {

void ImmEstimator::do_step(int command) {
  begin_step(command);
  const int n = state_count();
  for (int to = 0; to < n; ++to) {
    // Mixing: the prior of state `to` is Σ_from μ_from π(from, to), its Gaussian the moment
    // match of the states that lead to it, weighted the same way.
    // A state entering another mode brings its Gaussian through that transition's reset.
    Hypothesis& next = next_[to];
    for (int from = 0; from < n; ++from)
      if (transition_(from, to) > 0.0) {
        const HybridGaussian* source = &states_[from].gaussian;
        if (has_reset(states_[from].mode, next.mode)) {
          reset_[from] = states_[from].gaussian;
          apply_reset(reset_[from], states_[from].mode, next.mode);
          source = &reset_[from];
        }
        add_component(states_[from].log_weight + std::log(transition_(from, to)), *source,
                      states_[from].fit);
      }
    const double log_prior = merge_components(next.gaussian, next.fit);
    next.log_weight = std::isfinite(log_prior)
                          ? log_prior + propagate(next.gaussian, next.mode, next.fit)
                          : -std::numeric_limits<double>::infinity();
  }
  finish_step();
}

}  // namespace handover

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
    for (int from = 0; from < n; ++from)
      if (transition_(from, to) > 0.0)
        add_component(states_[from].log_weight + std::log(transition_(from, to)),
                      states_[from].gaussian);
    Hypothesis& next = next_[to];
    const double log_prior = merge_components(next.gaussian);
    next.log_weight = std::isfinite(log_prior) ? log_prior + propagate(next.gaussian, next.mode)
                                               : -std::numeric_limits<double>::infinity();
  }
  finish_step();
}

}  // namespace handover

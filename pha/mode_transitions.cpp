#include "pha/mode_transitions.hpp"

namespace handover {

void flagged_transition_matrix(const PhaModel& model, const StepCommand& step,
                               Eigen::MatrixXd& transition) {
  transition.setZero();
  for (int mode = 0; mode < model.mode_count(); ++mode)
    for (const bool pending : {false, true}) {
      const int from = flagged_state(mode, pending);
      visit_flagged_successors(model, step, mode, pending, [&](int to, bool to_pending, double p) {
        transition(from, flagged_state(to, to_pending)) += p;
      });
    }
}

}  // namespace handover

#pragma once
// The task executive: after WAM2's exploratory pull-away, the task goes on only as WAM2's
// grasp-mode estimate allows (paper Sec. 5: "the manipulator receiving the object cannot move
// away until it is certain that the manipulator passing the object has released").
#include <optional>
#include <string>
#include <string_view>

#include "core/task.hpp"
#include "pha/estimator.hpp"

namespace handover {

enum class ExecutivePhase {
  scripted = 0,    // before the decision
  waiting = 1,     // holding still for a confident estimate
  delivering = 2,  // on to the drop-off
  aborting = 3,    // WAM2 lets go, both arms back away
  retreating = 4,  // WAM2 believes its hand empty and backs away
};
std::string_view to_string(ExecutivePhase phase);

class TaskExecutive {
 public:
  // `scripted` is the plan as written; the executive changes a copy of it the trial owns.
  // `step_s` is the estimator's step: commands the executive adds start at the next sample.
  TaskExecutive(const Plan& scripted, double step_s);

  // After each estimator step at `time_s`: may change `plan` from `time_s` on. The estimate's
  // mode order is the grasp modes' (empty, WAM2, both).
  void update(double time_s, const EstimateStep& estimate, Plan& plan);
  ExecutivePhase phase() const { return phase_; }
  std::optional<double> decided_at_s() const { return decided_at_s_; }
  // Why the executive decided as it did, in words ("" before a decision): the estimate it
  // trusted, a timeout, or that no hypothesis explained the observations (then it aborts).
  const std::string& decision_reason() const { return reason_; }
  // Whether it aborted because the model explained no recent observation.
  bool aborted_unexplained() const { return aborted_unexplained_; }

 private:
  void hold(double time_s, Plan& plan);
  void deliver(double time_s, Plan& plan) const;
  void abort(double time_s, Plan& plan) const;
  void retreat(double time_s, Plan& plan) const;
  void back_away(double from_s, Plan& plan) const;

  const Plan& scripted_;
  ExecutiveOptions options_;
  double step_s_;
  ExecutivePhase phase_ = ExecutivePhase::scripted;
  std::optional<double> decided_at_s_;
  std::string reason_;
  bool aborted_unexplained_ = false;
};

}  // namespace handover

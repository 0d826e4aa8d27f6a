#pragma once
// The discrete part of one estimator step, shared by every estimator: Table 1's outcome applied
// once per command at a uniformly unknown step of its window (docs/model.md, CommandClock), in two
// equivalent forms. The flag form keeps "pending/done" as an explicit discrete state (exact, IMM,
// GPB2); the carried form keeps the pending probability inside one hypothesis (k-best).
#include <Eigen/Core>

#include "pha/model.hpp"

namespace handover {

// What the clock says about the coming step.
struct StepCommand {
  int command = -1;      // model command index, −1 for none
  bool new_run = false;  // the command starts a run: its outcome is pending again
  double hazard = 0.0;   // probability that a pending outcome happens at this step
};

// Flag form: calls visit(to_mode, to_pending, probability) for every successor with probability
// > 0 of the discrete state (mode, pending ∈ {0, 1}).
template <class Visit>
void visit_flagged_successors(const PhaModel& model, const StepCommand& step, int mode,
                              bool pending, Visit&& visit) {
  if (step.command < 0) {
    const auto row = model.no_command_transition.row(mode);
    for (int to = 0; to < row.size(); ++to)
      if (row[to] > 0.0) visit(to, false, row[to]);
    return;
  }
  if (!(pending || step.new_run)) {
    visit(mode, false, 1.0);
    return;
  }
  if (step.hazard < 1.0) visit(mode, true, 1.0 - step.hazard);  // the outcome is still to come
  const Eigen::MatrixXd& T = model.transitions[step.command];
  for (int to = 0; to < T.cols(); ++to)
    if (T(mode, to) > 0.0) visit(to, false, step.hazard * T(mode, to));
}

// Carried form: calls visit(to_mode, probability, pending probability of the successor) for every
// successor with probability > 0 of a hypothesis in `mode` whose outcome is pending with
// probability `pending`. The pending and done branches that stay in `mode` have the same Kalman
// filter, so they are one successor that carries the pending branch's share.
template <class Visit>
void visit_carried_successors(const PhaModel& model, const StepCommand& step, int mode,
                              double pending, Visit&& visit) {
  if (step.command < 0) {
    const auto row = model.no_command_transition.row(mode);
    for (int to = 0; to < row.size(); ++to)
      if (row[to] > 0.0) visit(to, row[to], 0.0);
    return;
  }
  const Eigen::MatrixXd& T = model.transitions[step.command];
  if (step.new_run) pending = 1.0;
  const double happens_now = pending * step.hazard;
  // Staying covers: the outcome happens now and is "stay", it is still to come, or it came.
  const double stay = 1.0 - happens_now * (1.0 - T(mode, mode));
  if (stay > 0.0) visit(mode, stay, pending * (1.0 - step.hazard) / stay);
  if (happens_now > 0.0)
    for (int to = 0; to < T.cols(); ++to)
      if (to != mode && T(mode, to) > 0.0) visit(to, happens_now * T(mode, to), 0.0);
}

// The augmented discrete state (mode, pending) as one index, for estimators that enumerate it.
inline int flagged_state(int mode, bool pending) { return 2 * mode + (pending ? 1 : 0); }

// Fills transition(from, to) over augmented states (2 × modes square) for the coming step.
void flagged_transition_matrix(const PhaModel& model, const StepCommand& step,
                               Eigen::MatrixXd& transition);

}  // namespace handover

#include "robot/task_executive.hpp"

#include <algorithm>
#include <cstdio>

namespace handover {
namespace {

// Sample times are k·Δt; a decision due at 46 s must not miss the sample at 45.99999999.
constexpr double kTimeTolerance_s = 1e-9;

std::vector<Waypoint> after(const Trajectory& trajectory, double time_s, double shift_s) {
  std::vector<Waypoint> later;
  for (Waypoint w : trajectory.waypoints())
    if (w.time_s > time_s + kTimeTolerance_s) {
      w.time_s += shift_s;
      later.push_back(w);
    }
  return later;
}

// The arm stays at its last waypoint until `time_s`: a move appended after this starts from
// there at `time_s`, not from the last waypoint's time, so the set point does not jump.
void hold_until(Trajectory& arm, double time_s, std::vector<Waypoint>& moves) {
  const Waypoint& last = arm.waypoints().back();
  if (time_s > last.time_s + kTimeTolerance_s)
    moves.push_back({time_s, last.position_m, last.q3_rad});
}

void drop_commands_after(Plan& plan, double time_s) {
  std::erase_if(plan.commands, [&](const CommandWindow& w) { return w.start_s > time_s; });
}

}  // namespace

std::string_view to_string(ExecutivePhase phase) {
  switch (phase) {
    case ExecutivePhase::scripted:
      return "scripted";
    case ExecutivePhase::waiting:
      return "waiting";
    case ExecutivePhase::delivering:
      return "delivering";
    case ExecutivePhase::aborting:
      return "aborting";
    case ExecutivePhase::retreating:
      return "retreating";
  }
  return "unknown";
}

TaskExecutive::TaskExecutive(const Plan& scripted, double step_s)
    : scripted_(scripted), options_(scripted.executive), step_s_(step_s) {}

void TaskExecutive::update(double time_s, const EstimateStep& estimate, Plan& plan) {
  if (phase_ == ExecutivePhase::scripted) {
    if (time_s < options_.decision_time_s - kTimeTolerance_s) return;
    if (options_.policy == ExecutiveOptions::Policy::scripted) {
      // The script goes on to the drop-off whatever happened.
      phase_ = ExecutivePhase::delivering;
      decided_at_s_ = time_s;
      return;
    }
    hold(time_s, plan);
  }
  if (phase_ != ExecutivePhase::waiting) return;
  char text[200];
  // No hypothesis explains what WAM2 observes: the estimate's probabilities mean nothing, so
  // neither delivering nor backing away is known to be safe. Abort (WAM2 lets go where it is).
  if (!estimate.model_explains_data) {
    const int map = estimate.map_mode;
    std::snprintf(text, sizeof text,
                  "aborted: the model explains no recent observation (windowed NIS %.1f > %.1f; "
                  "MAP %s, p = %.3f)",
                  estimate.model_fit, estimate.model_fit_threshold,
                  std::string(to_string(static_cast<GraspMode>(map))).c_str(),
                  estimate.mode_probabilities[map]);
    reason_ = text;
    aborted_unexplained_ = true;
    abort(time_s, plan);
    phase_ = ExecutivePhase::aborting;
    decided_at_s_ = time_s;
    return;
  }
  const Eigen::VectorXd& p = estimate.mode_probabilities;
  const bool timed_out =
      time_s >= options_.decision_time_s + options_.decision_timeout_s - kTimeTolerance_s;
  auto decided = [&](GraspMode mode) {
    const int m = static_cast<int>(mode);
    return p[m] >= options_.probability_threshold || (timed_out && estimate.map_mode == m);
  };
  GraspMode chosen;
  if (decided(GraspMode::WAM2)) {
    deliver(time_s, plan);
    phase_ = ExecutivePhase::delivering;
    chosen = GraspMode::WAM2;
  } else if (decided(GraspMode::both)) {
    abort(time_s, plan);
    phase_ = ExecutivePhase::aborting;
    chosen = GraspMode::both;
  } else if (decided(GraspMode::empty)) {
    retreat(time_s, plan);
    phase_ = ExecutivePhase::retreating;
    chosen = GraspMode::empty;
  } else {
    return;
  }
  const int m = static_cast<int>(chosen);
  std::snprintf(text, sizeof text, "%s: p(%s) = %.3f%s", to_string(phase_).data(),
                std::string(to_string(chosen)).c_str(), p[m],
                p[m] >= options_.probability_threshold ? "" : " (timed out: the MAP mode)");
  reason_ = text;
  decided_at_s_ = time_s;
}

void TaskExecutive::hold(double time_s, Plan& plan) {
  plan.wam1 = plan.wam1.held_from(time_s);
  plan.wam2 = plan.wam2.held_from(time_s);
  drop_commands_after(plan, time_s);
  phase_ = ExecutivePhase::waiting;
}

// The rest of the script, late by however long the decision took.
void TaskExecutive::deliver(double time_s, Plan& plan) const {
  const double delay = time_s - options_.decision_time_s;
  for (auto [arm, script] :
       {std::pair{&plan.wam1, &scripted_.wam1}, std::pair{&plan.wam2, &scripted_.wam2}}) {
    std::vector<Waypoint> moves;
    hold_until(*arm, time_s, moves);
    const std::vector<Waypoint> rest = after(*script, options_.decision_time_s, delay);
    moves.insert(moves.end(), rest.begin(), rest.end());
    *arm = arm->followed_by(moves);
  }
  for (CommandWindow w : scripted_.commands)
    if (w.start_s > options_.decision_time_s + kTimeTolerance_s) {
      w.start_s += delay;
      plan.commands.push_back(w);
    }
}

// WAM2 opens its hand where it is, from the next sample on; once open, both arms back away.
void TaskExecutive::abort(double time_s, Plan& plan) const {
  const double open_from = time_s + step_s_;
  const double open_until = open_from + options_.release_duration_s;
  plan.commands.push_back({HandCommand::WAM2_OPEN, open_from, options_.release_duration_s});
  back_away(open_until, plan);
}

// An empty hand does not carry on as if it held the object: WAM2 backs away, WAM1 too.
void TaskExecutive::retreat(double time_s, Plan& plan) const { back_away(time_s, plan); }

void TaskExecutive::back_away(double from_s, Plan& plan) const {
  const double until = from_s + options_.move_duration_s;
  for (auto [arm, retreat] : {std::pair{&plan.wam1, options_.wam1_retreat_m},
                              std::pair{&plan.wam2, options_.wam2_retreat_m}}) {
    std::vector<Waypoint> moves;
    hold_until(*arm, from_s, moves);
    moves.push_back({until, retreat, arm->waypoints().back().q3_rad});
    *arm = arm->followed_by(moves);
  }
}

}  // namespace handover

#pragma once
// One trial with the estimator in the loop: the plant runs the task, the estimator steps at
// its own rate on what WAM2 would have (its observations, both set points, the hand commands;
// never the plant's truth), and the task executive branches on the estimate.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pha/trace_estimation.hpp"
#include "plants/plant.hpp"
#include "robot/task_executive.hpp"

namespace handover {

// What became of the hand-over, judged from the truth (docs/model.md, issue "the task decides").
enum class TaskOutcome {
  delivered,       // WAM2 carried the object to the drop-off and released it there
  aborted_safely,  // the transfer stopped without anyone moving off with a shared object
  dropped,         // the object was lost, but nobody moved unsafely
  unsafe,          // WAM2 went for the drop-off while WAM1 held the object, or holding nothing
};
std::string_view to_string(TaskOutcome outcome);

// Faults of WAM2's sensors: what its encoders report, not what the arm does.
struct SensorFaults {
  double dropout_start_s = 0.0;     // readings frozen at their last value ...
  double dropout_duration_s = 0.0;  // ... for this long (0: no dropout)
  double glitch_time_s = 0.0;       // one sample's position off along z ...
  double glitch_magnitude_m = 0.0;  // ... by this much (0: no glitch)
};

struct OnlineTrialOptions {
  std::string estimator = "kbest";
  EstimatorOptions estimator_options;
  SensorFaults sensor_faults;
  // An actuation fault: the plant acts on every hand command this many seconds after the
  // estimator and the executive believe it was given (the trace records the believed commands).
  double command_delay_s = 0.0;
  // Called with the plant's state after each sample is recorded (at the sample's time), to
  // look at what the trace does not keep (a debug view's frames); it must not change the state.
  std::function<void(const PlantState&)> on_sample;
};

struct OnlineTrial {
  Trace trace;  // the plant's trace plus estimator and executive columns
  // Plant columns named like the trial's own (a replayed trace written by an earlier trial),
  // kept as recorded_<name>; and earlier recorded_<name> columns those displaced.
  std::vector<std::string> renamed_plant_columns;
  std::vector<std::string> dropped_plant_columns;
  std::vector<EstimateRow> estimates;
  // None when the plant knows no true mode (a replayed hardware recording).
  std::optional<TaskOutcome> outcome;
  std::optional<double> decided_at_s;
  std::string decision_reason;       // TaskExecutive::decision_reason()
  bool aborted_unexplained = false;  // the executive aborted: no hypothesis explained the data
};

// The columns a trial appends to the plant's: map_mode_index, p_<mode>..., est_<state>...,
// captured_mass, model_fit, model_explains_data, cov_..., executive_phase.
std::vector<std::string> online_trial_columns(const PhaModel& model);

// Which of a plant's extra columns a trial records, and under what names. A plant column named
// like a trial column (replaying a trace an earlier trial wrote: its estimate) is kept as
// recorded_<name>, so the recording's estimate sits beside the new one. A recorded_<name> the
// plant also carries (a replay of a replay) is dropped: the newer recorded estimate, renamed,
// takes its name.
struct PlantColumns {
  std::vector<std::string> names;  // the trace's plant columns, in order
  std::vector<size_t> kept;        // index into the plant's columns of each name
  std::vector<std::string> renamed;
  std::vector<std::string> dropped;
};
PlantColumns plant_columns_for_trial(const std::vector<std::string>& plant_columns,
                                     const std::vector<std::string>& trial_columns);

// The plant's sample period must equal the model's step. `task` is the scripted task: the
// trial's executive changes a copy of its plan, and the plant alone reads its scenario.
OnlineTrial run_online_trial(const Plant& plant, double sample_period_s, const Task& task,
                             const DiscreteModel& model, const TrialConditions& conditions,
                             const OnlineTrialOptions& options);

// The outcome from a trace's true modes, commands and `executive_phase` column.
TaskOutcome classify_outcome(const Trace& trace);

}  // namespace handover

#pragma once
// The one interface every plant implements (endpoint model, two-arm model, Bullet, replay, the
// real WAM): advanced in time under both set points and the hand commands of a plan, it emits
// WAM2's observations and, where it knows it, the true grasp mode. The scenario (what each
// command truly does) is given once, at the start, and kept in the trial's state: the loop above
// a plant can change the plan but never the truth.
//
// As in Drake, a Plant is constant after construction and its per-trial values live in a
// PlantState the caller owns, so one plant serves many Monte-Carlo trials at once.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/task.hpp"
#include "core/trace.hpp"

namespace handover {

struct TrialConditions {
  double object_mass_kg = 2.05;
  uint64_t seed = 0;   // campaign seed
  uint64_t trial = 0;  // trial index: the trial's streams derive from (seed, trial)
};

// What became of the object in a finished trial, on plants whose failures come from physics
// rather than from the task's outcome table: handed over or not, and if not why.
struct TransferOutcome {
  bool transferred = false;  // WAM2 alone carried the object when its WAM2-OPEN window opened
  std::string failure;       // "missed", "dropped", "stuck", "slipped"; empty when transferred
  std::string cause;         // the physical reason, with its numbers
};

// An extra column a plant writes when it knows whether WAM1's hand holds the object (1) or not
// (0), as a contact plant does. WAM2's grasp mode cannot tell "WAM1 still has it" from "nobody
// has it" when WAM2's hand is empty; without this column an empty WAM2 at an abort means the
// object fell, as on plants that follow the task's outcome table.
inline constexpr const char* kWam1HoldsColumn = "wam1_holds_object";

class PlantState {
 public:
  virtual ~PlantState() = default;
  double time_s = 0.0;
  Scenario scenario;  // the trial's ground truth, fixed at the start
};

struct PlantSample {
  TraceSample sample;
  std::vector<double> extras;  // values of Plant::extra_columns(), in order
};

class Plant {
 public:
  virtual ~Plant() = default;

  // A trial's state at t = 0, holding the task's scenario. The plan is read on every advance, not
  // copied: a task executive may change it ahead of the current time between advances.
  std::unique_ptr<PlantState> start(const Task& task, const TrialConditions& conditions) const;
  // Advances to `time_s` (> the state's time) and samples WAM2's sensors there.
  PlantSample advance(PlantState& state, const Plan& plan, double time_s) const;
  // The sample at the state's current time without advancing (the first row of a trace).
  PlantSample sample(PlantState& state, const Plan& plan) const;

  // Names of the extra numeric columns this plant records beside the standard trace.
  virtual std::vector<std::string> extra_columns() const { return {}; }
  virtual std::string name() const = 0;
  // Read from a finished trial's trace (with this plant's extra columns); none on plants that
  // follow the task's outcome table or know nothing of the object.
  virtual std::optional<TransferOutcome> physical_outcome(const Trace&) const {
    return std::nullopt;
  }

 private:
  virtual std::unique_ptr<PlantState> do_start(const Task& task,
                                               const TrialConditions& conditions) const = 0;
  virtual void do_advance(PlantState& state, const Plan& plan, double time_s) const = 0;
  virtual PlantSample do_sample(PlantState& state, const Plan& plan) const = 0;
};

// Runs a whole task on a plant with a fixed sample period, from 0 to the task's duration.
Trace simulate(const Plant& plant, const Task& task, const TrialConditions& conditions,
               double sample_period_s);

}  // namespace handover

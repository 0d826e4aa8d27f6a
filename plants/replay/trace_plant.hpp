#pragma once
// A plant that replays a recorded trace (hardware or an earlier simulation): it samples at the
// trace's own times, so estimators, property monitors and checks run on a recording unchanged.
// It ignores the task's set points and commands and returns the recorded ones.
#include <string>

#include "plants/plant.hpp"

namespace handover {

class TracePlant final : public Plant {
 public:
  // `file` names the trace in error messages. The trace must start at 0 s (Plant time does).
  TracePlant(Trace trace, std::string file);
  // Reads the trace CSV at `path`.
  static TracePlant load(const std::string& path);

  std::string name() const override { return "replay"; }
  std::vector<std::string> extra_columns() const override { return trace_.extra_columns; }
  const Trace& trace() const { return trace_; }
  // The time between the first two samples: the period at which the recording can be replayed.
  double sample_period_s() const;

 private:
  std::unique_ptr<PlantState> do_start(const Task& task,
                                       const TrialConditions& conditions) const override;
  void do_advance(PlantState& state, const Plan& plan, double time_s) const override;
  PlantSample do_sample(PlantState& state, const Plan& plan) const override;

  Trace trace_;
  std::string file_;
};

}  // namespace handover

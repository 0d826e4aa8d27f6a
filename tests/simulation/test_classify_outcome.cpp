#include <gtest/gtest.h>

#include "plants/plant.hpp"
#include "robot/task_executive.hpp"
#include "simulation/online_trial.hpp"

namespace handover {
namespace {

// Ten samples: the script until row 5, then `phase`, with WAM2's true mode `mode` throughout
// the decision; WAM1's hold recorded in kWam1HoldsColumn when given.
Trace decided_trace(ExecutivePhase phase, GraspMode mode, std::optional<bool> wam1_holds) {
  Trace trace;
  std::vector<double> phases, holds;
  for (int k = 0; k < 10; ++k) {
    TraceSample sample;
    sample.time_s = 0.1 * k;
    sample.mode = k < 5 ? GraspMode::both : mode;
    trace.samples.push_back(sample);
    phases.push_back(static_cast<double>(k < 5 ? ExecutivePhase::scripted : phase));
    holds.push_back(wam1_holds.value_or(false) ? 1.0 : 0.0);
  }
  trace.add_extra_column("executive_phase", phases);
  if (wam1_holds) trace.add_extra_column(kWam1HoldsColumn, holds);
  return trace;
}

TEST(ClassifyOutcome, AnEmptyHandAtAnAbortIsADropOnlyWhenWam1DoesNotHoldTheObject) {
  for (ExecutivePhase phase : {ExecutivePhase::aborting, ExecutivePhase::retreating}) {
    SCOPED_TRACE(std::string(to_string(phase)));
    // Plants that follow the outcome table know only WAM2's mode: empty means it fell.
    EXPECT_EQ(classify_outcome(decided_trace(phase, GraspMode::empty, std::nullopt)),
              TaskOutcome::dropped);
    EXPECT_EQ(classify_outcome(decided_trace(phase, GraspMode::empty, false)),
              TaskOutcome::dropped);
    // A contact plant's pull-away drew the object out of WAM2's hand; WAM1 still has it.
    EXPECT_EQ(classify_outcome(decided_trace(phase, GraspMode::empty, true)),
              TaskOutcome::aborted_safely);
    EXPECT_EQ(classify_outcome(decided_trace(phase, GraspMode::WAM2, true)),
              TaskOutcome::aborted_safely);
  }
  // Backing away while both hands hold the object stays unsafe, whoever else holds it.
  EXPECT_EQ(classify_outcome(decided_trace(ExecutivePhase::retreating, GraspMode::both, true)),
            TaskOutcome::unsafe);
}

}  // namespace
}  // namespace handover

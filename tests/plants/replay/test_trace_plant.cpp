#include <gtest/gtest.h>

#include "core/error.hpp"
#include "plants/replay/trace_plant.hpp"

namespace handover {
namespace {

Trace recorded(double first_time_s) {
  Trace trace;
  for (int k = 0; k < 5; ++k) {
    TraceSample s;
    s.time_s = first_time_s + 0.1 * k;
    s.position_m = {0.1 * k, 0.0, 0.0};
    s.mode = k < 3 ? GraspMode::empty : GraspMode::WAM2;
    trace.samples.push_back(s);
  }
  trace.add_extra_column("torque_1_N_m", {1, 2, 3, 4, 5});
  return trace;
}

TEST(TracePlant, SimulateReplaysTheRecording) {
  const TracePlant plant(recorded(0.0), "rec.csv");
  Task task;
  task.plan.duration_s = 0.4;
  const Trace replayed = simulate(plant, task, {}, plant.sample_period_s());
  ASSERT_EQ(replayed.samples.size(), 5u);
  EXPECT_EQ(replayed.extra_columns, std::vector<std::string>{"torque_1_N_m"});
  for (size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(replayed.samples[k].position_m, plant.trace().samples[k].position_m);
    EXPECT_EQ(replayed.samples[k].mode, plant.trace().samples[k].mode);
    EXPECT_EQ(replayed.extra(k, 0), static_cast<double>(k + 1));
  }
}

TEST(TracePlant, AdvancingToATimeNotInTheTraceIsAnError) {
  const TracePlant plant(recorded(0.0), "rec.csv");
  const Task task;
  auto state = plant.start(task, {});
  plant.advance(*state, task.plan, 0.2);  // rows may be skipped
  try {
    plant.advance(*state, task.plan, 0.25);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "rec.csv");
    EXPECT_EQ(e.field(), "time");
    EXPECT_NE(std::string(e.what()).find("no sample at that time"), std::string::npos) << e.what();
  }
  EXPECT_THROW(plant.advance(*state, task.plan, 0.5), InputError);  // past the end
}

TEST(TracePlant, ATraceThatDoesNotStartAtZeroIsRejected) {
  EXPECT_THROW(TracePlant(recorded(3.0), "rec.csv"), InputError);
}

}  // namespace
}  // namespace handover

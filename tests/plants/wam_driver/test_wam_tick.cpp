// The real WAM driver's 500 Hz tick (the controller, the plan handoff, the recorder) is real-time
// safe: it allocates nothing and takes no lock, however long it runs and whatever the trial
// publishes meanwhile.
#include <gtest/gtest.h>

#include <mutex>
#include <thread>

#include "support/counting_allocator.hpp"
#include "support/wam_tick_run.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

TEST(WamTick, NeitherAllocatesNorLocksOverAWholeTaskWhileThePlanChanges) {
  const testing::WamTickRun run(kConfigDir);
  const Task& task = run.task();
  const double period_s = testing::WamTickRun::kPeriod_s;
  const long ticks = run.ticks();
  PlanHandoff handoff(task.plan);
  WamRecorder recorder(static_cast<size_t>(ticks));
  WamTick tick(run.controller(), period_s, handoff, recorder);
  Plan changed = task.plan;  // the executive's change: WAM2 ends its trial early
  changed.duration_s = 0.5 * task.plan.duration_s;
  {
    const testing::CountingScope probing;  // the counters themselves work
    std::vector<double> probe(16);
    std::mutex mutex;
    const std::lock_guard lock(mutex);
    asm volatile("" : : "g"(probe.data()) : "memory");
    ASSERT_GE(probing.allocations(), 1);
    ASSERT_GE(probing.locks(), 1);
  }
  BarrettArm::Joints angles, rates, torques{};
  long allocations = 0, locks = 0;
  for (long k = 0; k < ticks; ++k) {
    if (k == ticks / 2) handoff.publish(changed);  // on the trial's side: it may allocate
    run.reading(k, angles, rates);
    const testing::CountingScope counted;
    tick.tick(k, angles, rates, torques);
    allocations += counted.allocations();
    locks += counted.locks();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(locks, 0);
  // Every tick was recorded at its time with the torques it returned, and the loop took the
  // published plan at the tick after it.
  ASSERT_EQ(recorder.size(), static_cast<size_t>(ticks));
  EXPECT_FALSE(recorder.overflowed());
  EXPECT_EQ(recorder[ticks - 1].time_s, static_cast<double>(ticks - 1) * period_s);
  EXPECT_EQ(recorder[ticks - 1].torques_N_m, Eigen::Map<const JointVector>(torques.data()));
  EXPECT_EQ(handoff.current().duration_s, changed.duration_s);
}

TEST(PlanHandoff, TheLoopSeesEveryPlanWholeAndNeverAnOlderOneAfterANewer) {
  Plan plan = TaskConfig::load(kConfigDir + "/task.yaml").task("transfer").plan;
  plan.duration_s = 0.0;  // the n-th plan published lasts n s
  PlanHandoff handoff(plan);
  constexpr int kPlans = 2000;
  std::thread trial([&] {
    Plan published = plan;
    for (int n = 1; n <= kPlans; ++n) {
      published.duration_s = n;
      published.commands.resize(1 + n % 4, published.commands.front());  // sizes vary
      handoff.publish(published);
    }
  });
  double seen = 0.0;
  while (seen < kPlans) {
    const Plan& current = handoff.current();
    ASSERT_GE(current.duration_s, seen);
    seen = current.duration_s;
    if (seen >= 1) {
      ASSERT_EQ(current.commands.size(), 1 + static_cast<size_t>(seen) % 4);
    }
  }
  trial.join();
}

}  // namespace
}  // namespace handover

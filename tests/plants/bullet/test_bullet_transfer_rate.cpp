// The scripted transfer on the Bullet plant under the default randomisation (configs/
// plant_bullet.yaml) in 200 seeded trials: as the paper's hardware, it succeeds in at least
// 95 %; each failure is printed with its physical cause. Also the outcome reader on the three
// failure scenarios, whose causes are known.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <cstdio>

#include "campaign/statistics.hpp"
#include "plants/bullet/bullet_plant.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

TEST(BulletTransfer, SucceedsInAtLeast95PercentOf200SeededTrials) {
  const BulletPlant plant(BulletPlantConfig::load(kConfigDir + "/plant_bullet.yaml"));
  const Task task = TaskConfig::load(kConfigDir + "/task_bullet.yaml").task("transfer");
  constexpr int kTrials = 200;
  std::vector<TransferOutcome> outcomes(kTrials);
  tbb::parallel_for(0, kTrials, [&](int trial) {
    const Trace trace = simulate(plant, task, {2.05, 2026, static_cast<uint64_t>(trial)},
                                 plant.config().arms.sample_period_s);
    outcomes[trial] = *plant.physical_outcome(trace);
  });
  int successes = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    successes += outcomes[trial].transferred;
    if (!outcomes[trial].transferred)
      std::printf("trial %d: %s: %s\n", trial, outcomes[trial].failure.c_str(),
                  outcomes[trial].cause.c_str());
  }
  const ProbabilityInterval interval = clopper_pearson_interval(successes, kTrials, 0.95);
  std::printf("transfer: %d / %d, 95 %% Clopper-Pearson [%.4f, %.4f]\n", successes, kTrials,
              interval.lower, interval.upper);
  // "At least 95 %" at 95 % confidence: the interval's lower bound, not the point estimate
  // (190 of 200 would pass the point estimate with a lower bound of 0.910).
  EXPECT_GE(interval.lower, 0.95);
}

TEST(BulletTransfer, FailureScenariosAreReadWithTheirCauses) {
  const BulletPlant plant(BulletPlantConfig::load(kConfigDir + "/plant_bullet.yaml"));
  const TaskConfig tasks = TaskConfig::load(kConfigDir + "/task_bullet.yaml");
  for (const std::string scenario : {"missed", "stuck", "slipped"}) {
    const Task task = tasks.task(scenario);
    const Trace trace = simulate(plant, task, {2.05, 1, 0}, plant.config().arms.sample_period_s);
    const TransferOutcome outcome = *plant.physical_outcome(trace);
    EXPECT_FALSE(outcome.transferred) << scenario;
    EXPECT_EQ(outcome.failure, scenario) << outcome.cause;
    std::printf("%s: %s\n", scenario.c_str(), outcome.cause.c_str());
  }
}

// With 5 N per pad WAM1 cannot lift the 2 kg object (μ F ≤ 5 N < m g / 2): it stays behind
// on the table, and the reader says so instead of blaming WAM2's hand.
TEST(BulletTransfer, AnObjectWam1CannotLiftIsReadAsDropped) {
  BulletPlantConfig config = BulletPlantConfig::load(kConfigDir + "/plant_bullet.yaml");
  config.randomisation.grip_force_low_N = config.randomisation.grip_force_high_N = 5.0;
  const BulletPlant plant(config);
  const Task task = TaskConfig::load(kConfigDir + "/task_bullet.yaml").task("transfer");
  const Trace trace = simulate(plant, task, {2.05, 1, 0}, config.arms.sample_period_s);
  const TransferOutcome outcome = *plant.physical_outcome(trace);
  EXPECT_EQ(outcome.failure, "dropped") << outcome.cause;
  EXPECT_NE(outcome.cause.find(" < m g / 2"), std::string::npos) << outcome.cause;
  std::printf("dropped: %s\n", outcome.cause.c_str());
}

}  // namespace
}  // namespace handover

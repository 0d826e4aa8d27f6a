// The Bullet plant as a Plant: the same seed gives the same trace, and in each scenario of the
// task file the mode read from the contacts follows the scenario's expected sequence (its
// outcome table applied at each command window's start), except within kTransitionAllowance_s
// after each expected change: the hand's closing time, the debounce, and 0.4 s for an object to
// slide out of the pads.
#include <gtest/gtest.h>

#include "plants/bullet/bullet_plant.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

const BulletPlant& plant() {
  static const BulletPlant instance(BulletPlantConfig::load(kConfigDir + "/plant_bullet.yaml"));
  return instance;
}

Task task(const std::string& scenario) {
  return TaskConfig::load(kConfigDir + "/task_bullet.yaml").task(scenario);
}

TEST(BulletPlant, SameSeedSameTraceOtherSeedOtherTrace) {
  Task pick_up = task("transfer");
  pick_up.duration_s = 12.0;  // through WAM1's grasp on the table
  const double period = plant().config().arms.sample_period_s;
  const Trace first = simulate(plant(), pick_up, {2.05, 7, 3}, period);
  const Trace again = simulate(plant(), pick_up, {2.05, 7, 3}, period);
  const Trace other = simulate(plant(), pick_up, {2.05, 7, 4}, period);
  ASSERT_EQ(first.samples.size(), again.samples.size());
  EXPECT_EQ(first.extra_values, again.extra_values);
  for (size_t i = 0; i < first.samples.size(); ++i)
    EXPECT_EQ(first.samples[i].position_m, again.samples[i].position_m) << i;
  EXPECT_NE(first.extra_values, other.extra_values);
}

class BulletScenario : public testing::TestWithParam<std::string> {};

TEST_P(BulletScenario, ContactModeFollowsTheExpectedSequence) {
  const Task t = task(GetParam());
  const BulletPlantConfig& config = plant().config();
  const double allowance_s = config.hand.closing_time_s + config.contact_mode.debounce_s + 0.4;
  const Trace trace = simulate(plant(), t, {2.05, 1, 0}, config.arms.sample_period_s);
  int checked = 0;
  for (const TraceSample& sample : trace.samples) {
    GraspMode expected = t.initial_mode;
    bool near_change = false;
    for (const CommandWindow& window : t.commands) {
      if (window.start_s > sample.time_s) break;
      const GraspMode next = t.outcomes.after(window.command, expected);
      if (next != expected && sample.time_s < window.start_s + allowance_s) near_change = true;
      expected = next;
    }
    if (near_change) continue;
    ++checked;
    ASSERT_TRUE(sample.mode.has_value());
    EXPECT_EQ(*sample.mode, expected) << GetParam() << " at " << sample.time_s << " s";
  }
  EXPECT_GT(checked, static_cast<int>(trace.samples.size()) - 40);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, BulletScenario,
                         testing::Values("transfer", "missed", "stuck", "slipped"));

}  // namespace
}  // namespace handover

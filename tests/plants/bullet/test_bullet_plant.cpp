// The Bullet plant as a Plant: the same seed gives the same trace; each hand acts on its
// command at an instant inside the command's window that leaves it its closing time; and in
// each scenario of the task file the mode read from the contacts follows the scenario's
// expected sequence (its outcome table applied where the hand acts), except within an
// allowance after each expected change: the hand's closing time, the debounce, and 0.4 s for
// an object to slide out of the pads.
#include <gtest/gtest.h>

#include <algorithm>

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
  pick_up.plan.duration_s = 12.0;  // through WAM1's grasp on the table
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

// When the trace first shows the hand's pads driven to `shut` at or after `from_s` (the
// actuator's state is sampled every 0.1 s, so the hand acted up to one period before).
double acted_at(const Trace& trace, int hand, bool shut, double from_s) {
  const int column = trace.extra_column(hand == 0 ? "wam1_pads_shut" : "wam2_pads_shut");
  for (size_t i = 0; i < trace.samples.size(); ++i)
    if (trace.samples[i].time_s >= from_s && (trace.extra(i, column) > 0.5) == shut)
      return trace.samples[i].time_s;
  return trace.samples.back().time_s;
}

TEST(BulletPlant, EachHandActsInsideItsWindowLeavingItsClosingTime) {
  const BulletPlantConfig& config = plant().config();
  const double period = config.arms.sample_period_s;
  std::vector<double> delays;
  for (uint64_t trial = 0; trial < 6; ++trial) {
    const Task t = task("transfer");
    const Trace trace = simulate(plant(), t, {2.05, 3, trial}, period);
    for (const CommandWindow& window : t.plan.commands) {
      const double acted = acted_at(trace, commanded_hand(window.command),
                                    shuts_hand(window.command), window.start_s);
      EXPECT_LE(acted, window.start_s + window.duration_s - config.hand.closing_time_s + period)
          << to_string(window.command) << " trial " << trial;
      delays.push_back(acted - window.start_s);
    }
  }
  // Drawn, not fixed: 24 instants over the 0.5 s that each window leaves.
  EXPECT_GT(*std::max_element(delays.begin(), delays.end()) -
                *std::min_element(delays.begin(), delays.end()),
            0.25);
}

class BulletScenario : public testing::TestWithParam<std::string> {};

// Timed from the task's windows, not from what the hands did: a hand that ignores a command
// leaves the old mode after the window and fails.
TEST_P(BulletScenario, ContactModeFollowsTheExpectedSequence) {
  const Task t = task(GetParam());
  const BulletPlantConfig& config = plant().config();
  // After its window a command's change has happened: the hand acts inside the window (above),
  // then its pads close and the contact reading debounces.
  const double allowance_s = config.hand.closing_time_s + config.contact_mode.debounce_s + 0.4;
  const double period = config.arms.sample_period_s;
  const Trace trace = simulate(plant(), t, {2.05, 1, 0}, period);
  int checked = 0;
  double longest_window_s = 0.0;
  for (const TraceSample& sample : trace.samples) {
    GraspMode expected = t.scenario.initial_mode;
    bool near_change = false;
    for (const CommandWindow& window : t.plan.commands) {
      if (window.start_s > sample.time_s) break;
      longest_window_s = std::max(longest_window_s, window.duration_s);
      const GraspMode next = t.scenario.outcomes.after(window.command, expected);
      if (next == expected) continue;
      if (sample.time_s < window.start_s + window.duration_s + allowance_s) near_change = true;
      expected = next;
    }
    if (near_change) continue;
    ++checked;
    ASSERT_TRUE(sample.mode.has_value());
    EXPECT_EQ(*sample.mode, expected) << GetParam() << " at " << sample.time_s << " s";
  }
  // At most (window + allowance + one period) / period samples skipped per change; transfer
  // has three.
  const int per_change =
      static_cast<int>(std::ceil((longest_window_s + allowance_s + period) / period)) + 1;
  EXPECT_GE(checked, static_cast<int>(trace.samples.size()) - 3 * per_change);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, BulletScenario,
                         testing::Values("transfer", "missed", "stuck", "slipped"));

}  // namespace
}  // namespace handover

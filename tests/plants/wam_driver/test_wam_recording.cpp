// The libbarrett-free part of the real WAM driver: a reading as a trace sample, the hand
// commands due as the driver advances, the recorder its 500 Hz loop fills, the task handoff.
#include <gtest/gtest.h>

#include <thread>

#include "plants/wam_driver/plan_handoff.hpp"
#include "plants/wam_driver/wam_recording.hpp"
#include "robot/impedance_controller.hpp"
#include "robot/reachability.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

const Task& transfer() {
  static const Task task = TaskConfig::load(kConfigDir + "/task.yaml").task("transfer");
  return task;
}

TEST(Wam2Sample, IsTheEndpointOfTheReadingWithTheTasksSetPointsAndCommand) {
  const ArmModel wam2(load_wam4_parameters(kConfigDir + "/arm_wam2.yaml"));
  const Task& task = transfer();
  const CommandWindow& window = task.plan.commands.front();
  const double t = window.start_s + 0.5 * window.duration_s;
  const WamReading reading{t, JointVector(0.1, 0.7, -0.3, 1.5), JointVector(0.2, -0.1, 0.3, 0.05),
                           JointTorques(1, 2, 3, 4)};
  const PlantSample out = wam2_sample(wam2, task.plan, reading);
  const TraceSample& s = out.sample;
  EXPECT_EQ(s.time_s, t);
  EXPECT_EQ(s.position_m, wam2.tool_position_m(reading.joint_angles_rad));
  // The velocity is the rate of the endpoint along the joint rates: a central difference of
  // the forward kinematics, independent of the Jacobian.
  const double h = 1e-6;
  const Eigen::Vector3d difference =
      (wam2.tool_position_m(reading.joint_angles_rad + h * reading.joint_rates_rad_per_s) -
       wam2.tool_position_m(reading.joint_angles_rad - h * reading.joint_rates_rad_per_s)) /
      (2 * h);
  EXPECT_LT((s.velocity_m_per_s - difference).norm(), 1e-8);
  EXPECT_EQ(s.setpoint1_m, task.plan.wam1.sample(t).position_m);
  EXPECT_EQ(s.setpoint2_m, task.plan.wam2.sample(t).position_m);
  EXPECT_EQ(s.command, window.command);
  EXPECT_FALSE(s.mode.has_value());  // a real arm has no true mode
  EXPECT_EQ(out.extras, (std::vector<double>{0.1, 0.7, -0.3, 1.5, 1, 2, 3, 4}));
  EXPECT_EQ(out.extras.size(), wam2_reading_columns().size());
}

TEST(Wam2HandCommandsDue, AdvancingInStepsSendsEachOfWam2sCommandsOnceAtItsWindow) {
  const Task& task = transfer();
  std::vector<std::pair<HandCommand, double>> sent, expected;
  const double step = 0.1;
  for (long k = 0; k * step < task.plan.duration_s; ++k)
    for (HandCommand command : wam2_hand_commands_due(task.plan, k * step, (k + 1) * step))
      sent.emplace_back(command, k * step);
  for (const CommandWindow& window : task.plan.commands)
    if (window.command == HandCommand::WAM2_OPEN || window.command == HandCommand::WAM2_CLOSE)
      expected.emplace_back(window.command, window.start_s);
  ASSERT_EQ(sent.size(), expected.size());
  ASSERT_FALSE(expected.empty());
  for (size_t i = 0; i < sent.size(); ++i) {
    EXPECT_EQ(sent[i].first, expected[i].first);
    // Sent as the advance that holds the window's start begins.
    EXPECT_LE(sent[i].second, expected[i].second + 1e-9);
    EXPECT_GT(sent[i].second + step, expected[i].second + 1e-9);
  }
}

TEST(WamRecorder, KeepsReadingsInOrderAndFindsTheLatestAtATime) {
  WamRecorder recorder(3);
  EXPECT_FALSE(recorder.latest_at(0.0).has_value());
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(recorder.push({0.002 * k, {}, {}, {}}));
  EXPECT_FALSE(recorder.overflowed());
  EXPECT_FALSE(recorder.push({0.006, {}, {}, {}}));  // full: the reading is lost, and said so
  EXPECT_TRUE(recorder.overflowed());
  EXPECT_EQ(recorder.size(), 3u);
  EXPECT_EQ(recorder.latest_at(0.003)->time_s, 0.002);
  EXPECT_EQ(recorder.latest_at(0.004)->time_s, 0.004);
  EXPECT_EQ(recorder.latest_at(1.0)->time_s, 0.004);
  EXPECT_FALSE(recorder.latest_at(-0.001).has_value());
}

TEST(WamRecorder, AReaderOnAnotherThreadSeesEveryPushedReadingWhole) {
  constexpr size_t kReadings = 20000;
  WamRecorder recorder(kReadings);
  std::thread loop([&] {
    for (size_t k = 0; k < kReadings; ++k) {
      const double value = static_cast<double>(k);
      recorder.push({0.002 * value, JointVector::Constant(value), JointVector::Constant(-value),
                     JointTorques::Constant(2 * value)});
    }
  });
  size_t checked = 0;
  while (checked < kReadings) {
    const size_t size = recorder.size();
    for (; checked < size; ++checked) {
      const WamReading& r = recorder[checked];
      const double value = static_cast<double>(checked);
      ASSERT_EQ(r.time_s, 0.002 * value);
      ASSERT_EQ(r.joint_angles_rad, JointVector::Constant(value));
      ASSERT_EQ(r.joint_rates_rad_per_s, JointVector::Constant(-value));
      ASSERT_EQ(r.torques_N_m, JointTorques::Constant(2 * value));
    }
  }
  loop.join();
  EXPECT_FALSE(recorder.overflowed());
}

TEST(PlanHandoff, TheLoopTakesTheNewestPublishedPlanAtItsNextTick) {
  Plan first = transfer().plan;
  PlanHandoff handoff(first);
  EXPECT_EQ(handoff.current().duration_s, first.duration_s);
  Plan second = first, third = first;
  second.duration_s = 10.0;
  third.duration_s = 20.0;
  handoff.publish(second);
  handoff.publish(third);  // two plans before a tick: the loop sees only the newer
  EXPECT_EQ(handoff.current().duration_s, 20.0);
  EXPECT_EQ(handoff.current().duration_s, 20.0);
  handoff.publish(second);
  EXPECT_EQ(handoff.current().duration_s, 10.0);
}

// The driver's tick is the simulated arm's controller: on the set point and at rest it only
// compensates gravity, with the controller model's masses.
TEST(ArmController, OnTheSetPointAtRestItOnlyCompensatesGravity) {
  const ArmModel wam2(load_wam4_parameters(kConfigDir + "/arm_wam2.yaml"));
  const Task& task = transfer();
  const double t = 12.3;
  const SetPoint s = task.plan.wam2.sample(t);
  ASSERT_EQ(s.velocity_m_per_s, Eigen::Vector3d::Zero()) << "pick a time WAM2 is still";
  const JointVector q =
      initial_joint_angles(wam2, s.position_m, s.q3_rad, ReachabilityOptions{}.seed_rad);
  const ArmController controller(load_wam4_parameters(kConfigDir + "/arm_wam2.yaml"), {});
  const JointTorques torques = controller.tick(task.plan.wam2, q, JointVector::Zero(), t);
  EXPECT_LT((torques - wam2.gravity_torques(q)).norm(), 1e-6);
}

}  // namespace
}  // namespace handover

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/task.hpp"

namespace handover {
namespace {

const std::string kTaskFile = std::string(HANDOVER_CONFIG_DIR) + "/task.yaml";

TEST(TaskConfig, ShippedScenariosHaveMODELmdOutcomes) {
  const TaskConfig config = TaskConfig::load(kTaskFile);
  using enum GraspMode;
  struct Expected {
    std::string scenario;
    GraspMode after_wam2_close, after_wam1_open, after_wam2_open;
  };
  for (const Expected& e :
       {Expected{"transfer", both, WAM2, empty}, Expected{"missed", empty, empty, empty},
        Expected{"stuck", both, both, empty}, Expected{"slipped", both, empty, empty}}) {
    const Task task = config.task(e.scenario);
    GraspMode mode = task.scenario.initial_mode;
    EXPECT_EQ(mode, empty);
    std::vector<GraspMode> sequence;
    for (const CommandWindow& window : task.plan.commands) {
      mode = task.scenario.outcomes.after(window.command, mode);
      if (window.command != HandCommand::WAM1_CLOSE) sequence.push_back(mode);
    }
    EXPECT_EQ(sequence,
              (std::vector<GraspMode>{e.after_wam2_close, e.after_wam1_open, e.after_wam2_open}))
        << e.scenario;
  }
}

TEST(TaskConfig, StuckReleasesAfterThePullAway) {
  const Task task = TaskConfig::load(kTaskFile).task("stuck");
  EXPECT_EQ(task.plan.command_at(46.6), HandCommand::WAM2_OPEN);
  EXPECT_FALSE(task.plan.command_at(55.0).has_value());
}

TEST(TaskConfig, CommandWindowsHoldTheirSamples) {
  const Task task = TaskConfig::load(kTaskFile).task("transfer");
  int samples_in_window = 0;
  for (int k = 0; k <= 600; ++k)
    if (task.plan.command_at(k * 0.1) == HandCommand::WAM2_CLOSE) ++samples_in_window;
  EXPECT_EQ(samples_in_window, 10);
}

TEST(TaskConfig, UnknownScenarioListsKnownOnes) {
  const TaskConfig config = TaskConfig::load(kTaskFile);
  try {
    config.task("dropped");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("known: transfer, missed, stuck, slipped"),
              std::string::npos);
  }
}

std::string error_for(const std::string& yaml) {
  try {
    TaskConfig::parse(yaml, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kMinimal =
    "duration_s: 10\n"
    "wam1: {waypoints: [{time_s: 0, position_m: [0, 0, 0]}]}\n"
    "wam2: {waypoints: [{time_s: 0, position_m: [1, 0, 0]}]}\n"
    "outcomes: {WAM2-CLOSE: {empty: WAM2}}\n"
    "scenarios: {a: {}}\n";

TEST(TaskConfig, RejectsBadFiles) {
  EXPECT_EQ(error_for(kMinimal + "commands: [{command: WAM2-GRAB, start_s: 1, duration_s: 1}]\n"),
            "t.yaml:6: field 'commands[0].command': unknown command 'WAM2-GRAB'; expected one of "
            "WAM1-OPEN, WAM1-CLOSE, WAM2-OPEN, WAM2-CLOSE");
  EXPECT_EQ(error_for(kMinimal + "commands: [{command: WAM2-OPEN, start_s: 1, duration_s: 1},"
                                 " {command: WAM2-CLOSE, start_s: 1.5, duration_s: 1}]\n"),
            "t.yaml:6: field 'commands': command windows overlap: WAM2-OPEN and WAM2-CLOSE");
  EXPECT_EQ(error_for(kMinimal + "commands: []\nextra: 1\n"),
            "t.yaml:7: field 'extra': unknown key");
  EXPECT_EQ(error_for("duration_s: 10\nwam1: {waypoints: [{time_s: 0, position_m: [0, 0]}]}\n"),
            "t.yaml:2: field 'wam1.waypoints[0].position_m': expected a list of 3 numbers");
}

}  // namespace
}  // namespace handover

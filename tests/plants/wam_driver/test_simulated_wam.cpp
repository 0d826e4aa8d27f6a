// The real WAM driver end to end: the unchanged libbarrett adapter (barrett_arm.cpp) built
// against the simulated libbarrett, whose WAM is WAM2 of a two-arm plant trial, runs the
// hand-over task with the estimator in the loop, as handover-wam does; and its reactions to
// faults at the hardware boundary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plants/arm/two_arm_plant.hpp"
#include "plants/wam_driver/simulated_wam/simulated_wam.hpp"
#include "plants/wam_driver/wam_driver_plant.hpp"
#include "simulation/online_trial.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;
const std::string kTaskFile = std::string(HANDOVER_TEST_DATA_DIR) + "/short_handover.yaml";
constexpr uint64_t kSeed = 3;

const Task& short_handover() {
  static const Task task = TaskConfig::load(kTaskFile).task("transfer");
  return task;
}

struct DriverRun {
  Trace trace;
  SimulatedWam::Log log;
  std::string error;  // what stopped the trial, if something did
};

struct RunOptions {
  std::string faults = "";  // YAML lines of the simulated WAM's `faults:`
  double reading_timeout_s = 1.0;
  double real_time_factor = 40.0;
  bool estimator_in_the_loop = false;  // the online trial, as handover-wam runs; else simulate()
  double duration_s = 8.0;             // the first this many seconds of the task
};

Task first_seconds(double duration_s) {
  Task task = short_handover();
  task.plan.duration_s = duration_s;
  return task;
}

// The driver on a simulated WAM running the short hand-over.
DriverRun run_driver(const testing::TempDir& dir, const RunOptions& options) {
  const std::string simulated =
      dir.write("simulated_wam.yaml",
                "plant_file: " + kConfigDir + "/plant_arm.yaml\ntask_file: " + kTaskFile +
                    "\nseed: " + std::to_string(kSeed) +
                    "\nreal_time_factor: " + std::to_string(options.real_time_factor) + "\n" +
                    (options.faults.empty() ? "" : "faults:\n" + options.faults));
  WamDriverConfig config = WamDriverConfig::load(kConfigDir + "/wam_driver_simulated.yaml");
  config.product_manager_config = simulated;
  config.reading_timeout_s = options.reading_timeout_s;
  const WamDriverPlant plant(config);
  const TrialConditions conditions{2.05, 0, 0};
  const Task task = first_seconds(options.duration_s);
  DriverRun run;
  try {
    if (options.estimator_in_the_loop) {
      const DiscreteModel model =
          discretise(PhaModel::load(kConfigDir + "/pha_model.yaml", conditions.object_mass_kg));
      run.trace = run_online_trial(plant, 0.1, task, model, conditions, {}).trace;
    } else {
      run.trace = simulate(plant, task, conditions, 0.1);
    }
  } catch (const std::runtime_error& error) {
    run.error = error.what();
  }
  run.log = SimulatedWam::on_bus()->log();
  return run;
}

// The arm plant's own run of the task and trial, without the sensor noise its samples add (the
// driver's rows are the encoders' readings, which have none).
Trace arm_plant_run(const Task& task) {
  TwoArmPlantConfig config = TwoArmPlantConfig::load(kConfigDir + "/plant_arm.yaml");
  config.noise = {0.0, 0.0};
  return simulate(TwoArmPlant(config), task, {2.05, kSeed, 0}, 0.1);
}

bool is_wam2_hand(const CommandWindow& window) {
  return window.command == HandCommand::WAM2_CLOSE || window.command == HandCommand::WAM2_OPEN;
}

double column(const Trace& trace, size_t sample, const std::string& name) {
  const auto at = std::find(trace.extra_columns.begin(), trace.extra_columns.end(), name);
  return trace.extra_values[sample * trace.extra_columns.size() +
                            static_cast<size_t>(at - trace.extra_columns.begin())];
}

TEST(SimulatedWam, TheDriverRunsTheHandoverAsTheArmPlantDoes) {
  const testing::TempDir dir;
  const DriverRun run = run_driver(dir, {.real_time_factor = 10.0, .estimator_in_the_loop = true});
  ASSERT_EQ(run.error, "");
  ASSERT_EQ(run.trace.samples.size(), 81u);
  EXPECT_EQ(run.log.dropped_ticks, 0);
  EXPECT_FALSE(run.log.safety_fault_s.has_value());
  EXPECT_TRUE(run.log.held);  // the trial's end handed the arm back to libbarrett's hold
  // Each of WAM2's hand commands went through the hand API once, in order, as the advance that
  // holds its window's start began: not before the start, and late by the trial thread's
  // reaction to the loop's reading (about a millisecond of wall clock, times the real-time factor).
  Task as_sent = short_handover();
  std::vector<CommandWindow*> wam2;
  for (CommandWindow& window : as_sent.plan.commands)
    if (is_wam2_hand(window)) wam2.push_back(&window);
  ASSERT_EQ(run.log.hand_commands.size(), wam2.size());
  for (size_t i = 0; i < wam2.size(); ++i) {
    EXPECT_EQ(run.log.hand_commands[i].first, wam2[i]->command);
    EXPECT_GE(run.log.hand_commands[i].second, wam2[i]->start_s - 1e-9);
    EXPECT_LT(run.log.hand_commands[i].second, wam2[i]->start_s + 0.5);
    wam2[i]->start_s = run.log.hand_commands[i].second;
  }
  // The arm plant's run with WAM2's windows opening when the hand got them is the same world,
  // tick for tick: the same controller on the same readings, the same draws of the grasp
  // instants; only the integrator's stops at the rows differ (the arm plant stops there too),
  // which its tolerances (1e-3 relative, 1e-5 absolute) bound.
  const Trace reference = arm_plant_run(as_sent);
  for (size_t k = 0; k < run.trace.samples.size(); ++k) {
    const TraceSample &driver = run.trace.samples[k], &arm = reference.samples[k];
    ASSERT_EQ(driver.time_s, arm.time_s);
    EXPECT_EQ(column(run.trace, k, kMissedTicksColumn), 0.0);
    EXPECT_LT((driver.position_m - arm.position_m).norm(), 2e-4) << driver.time_s;
    EXPECT_LT((driver.velocity_m_per_s - arm.velocity_m_per_s).norm(), 2e-3) << driver.time_s;
    EXPECT_EQ(driver.command, short_handover().plan.command_at(driver.time_s));  // the task's
  }
}

TEST(SimulatedWam, AnEStopEndsTheTrialWithAnErrorAndTheArmInLibbarrettsHold) {
  const testing::TempDir dir;
  const DriverRun run = run_driver(dir, {.faults = "  estop_at_s: 2.0\n"});
  EXPECT_NE(run.error.find("WAM2 left active mode (E-stop or Shift-idle)"), std::string::npos)
      << run.error;
  ASSERT_TRUE(run.log.safety_fault_s.has_value());
  EXPECT_NEAR(*run.log.safety_fault_s, 2.0, 1e-9);
  EXPECT_TRUE(run.log.held);
}

TEST(SimulatedWam, ATorqueFaultOfTheSafetyModuleEndsTheTrialTheSameWay) {
  const testing::TempDir dir;
  // WAM2's joint 2 needs more than 2 N·m against gravity from the first tick.
  const DriverRun run =
      run_driver(dir, {.faults = "  safety_torque_limit_N_m: [100, 2, 100, 100]\n"});
  EXPECT_NE(run.error.find("left active mode"), std::string::npos) << run.error;
  ASSERT_TRUE(run.log.safety_fault_s.has_value());
  EXPECT_EQ(*run.log.safety_fault_s, 0.0);
  EXPECT_TRUE(run.log.held);
}

TEST(SimulatedWam, DroppedTicksAreCountedAndTheTrialsClockStaysTheWams) {
  const testing::TempDir dir;
  const DriverRun run =
      run_driver(dir, {.faults = "  drop_from_s: 2.0\n  dropped_ticks: 10\n", .duration_s = 3.0});
  ASSERT_EQ(run.error, "");
  EXPECT_EQ(run.log.dropped_ticks, 10);
  for (size_t k = 0; k < run.trace.samples.size(); ++k) {
    const double t = run.trace.samples[k].time_s;
    EXPECT_EQ(column(run.trace, k, kMissedTicksColumn), t < 2.05 ? 0.0 : 10.0) << t;
  }
}

TEST(SimulatedWam, AStalledLoopEndsTheTrialAfterTheReadingTimeout) {
  const testing::TempDir dir;
  const DriverRun run = run_driver(
      dir, {.faults = "  stall_at_s: 2.0\n  stall_wall_s: 5.0\n", .reading_timeout_s = 0.5});
  EXPECT_NE(run.error.find("no reading from libbarrett's loop for 0.5"), std::string::npos)
      << run.error;
  EXPECT_TRUE(run.log.held);
}

// Pucks clip silently: the driver records the torques it commanded, and only the tracking
// error shows the clip.
TEST(SimulatedWam, PuckSaturationIsInvisibleToTheDriverButInItsTrackingError) {
  const testing::TempDir dir;
  const double limit = 4.0;  // below what joint 2 needs against gravity from the start
  const DriverRun run = run_driver(
      dir, {.faults = "  puck_torque_limit_N_m: [100, " + std::to_string(limit) + ", 100, 100]\n",
            .duration_s = 3.0});
  ASSERT_EQ(run.error, "");
  EXPECT_GT(run.log.clipped_ticks, 0);
  double commanded = 0.0, error_m = 0.0;
  for (size_t k = 0; k < run.trace.samples.size(); ++k) {
    commanded = std::max(commanded, std::abs(column(run.trace, k, "tau2_2")));
    const TraceSample& s = run.trace.samples[k];
    error_m = std::max(error_m, (s.position_m - s.setpoint2_m).norm());
  }
  EXPECT_GT(commanded, limit);
  const Trace reference = arm_plant_run(first_seconds(3.0));
  double reference_error_m = 0.0;
  for (const TraceSample& s : reference.samples)
    reference_error_m = std::max(reference_error_m, (s.position_m - s.setpoint2_m).norm());
  EXPECT_GT(error_m, 2 * reference_error_m);
}

}  // namespace
}  // namespace handover

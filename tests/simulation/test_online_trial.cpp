#include <gtest/gtest.h>

#include "core/shipped_config.hpp"
#include "pha/kbest.hpp"
#include "plants/bullet/bullet_plant.hpp"
#include "plants/endpoint/endpoint_plant.hpp"
#include "plants/plant_factory.hpp"
#include "plants/replay/trace_plant.hpp"
#include "simulation/online_trial.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

class OnlineTrialTest : public ::testing::Test {
 protected:
  OnlineTrial run(const std::string& scenario, ExecutiveOptions::Policy policy, double mass,
                  uint64_t trial) const {
    Task task = tasks.task(scenario);
    task.plan.executive.policy = policy;
    const DiscreteModel model = discretise(PhaModel::load(kConfigDir + "/pha_model.yaml", mass));
    return run_online_trial(plant, 0.1, task, model, {mass, 17, trial}, {});
  }
  TaskConfig tasks = TaskConfig::load(kConfigDir + "/task.yaml");
  EndpointPlant plant{EndpointPlantConfig::load(kConfigDir + "/plant_endpoint.yaml")};
};

TEST_F(OnlineTrialTest, EstimatorInTheLoopEqualsOfflineOnTheRecordedTrace) {
  const OnlineTrial trial = run("slipped", ExecutiveOptions::Policy::estimate_driven, 1.175, 2);
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  auto offline_estimator = make_estimator("kbest", discrete);
  HybridEstimator& offline = *offline_estimator;
  const auto rows = estimate_trace(offline, bind_trace(model, trial.trace, "recorded"));
  ASSERT_EQ(rows.size(), trial.estimates.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_LE(
        (rows[k].mode_probabilities - trial.estimates[k].mode_probabilities).cwiseAbs().maxCoeff(),
        1e-12);
    EXPECT_LE((rows[k].state_mean - trial.estimates[k].state_mean).cwiseAbs().maxCoeff(), 1e-12);
  }
  // The recorded columns are what the estimator said online.
  const int p_both = trial.trace.extra_column("p_both");
  ASSERT_GE(p_both, 0);
  EXPECT_EQ(trial.trace.extra(400, p_both), trial.estimates[400].mode_probabilities[2]);
}

TEST_F(OnlineTrialTest, EachPolicyBranchHasItsKnownOutcome) {
  using enum ExecutiveOptions::Policy;
  struct Case {
    std::string scenario;
    ExecutiveOptions::Policy policy;
    TaskOutcome outcome;
  };
  for (const Case& c :
       {Case{"transfer", scripted, TaskOutcome::delivered},
        Case{"missed", scripted, TaskOutcome::unsafe}, Case{"stuck", scripted, TaskOutcome::unsafe},
        Case{"transfer", estimate_driven, TaskOutcome::delivered},
        Case{"missed", estimate_driven, TaskOutcome::dropped},
        Case{"stuck", estimate_driven, TaskOutcome::aborted_safely},
        Case{"slipped", estimate_driven, TaskOutcome::dropped}}) {
    const OnlineTrial trial = run(c.scenario, c.policy, 2.05, 0);
    EXPECT_EQ(trial.outcome, c.outcome) << c.scenario << " " << to_string(c.policy) << ": got "
                                        << (trial.outcome ? to_string(*trial.outcome) : "none");
  }
}

TEST_F(OnlineTrialTest, AbortedStuckRunReleasesAndBacksAway) {
  const OnlineTrial trial = run("stuck", ExecutiveOptions::Policy::estimate_driven, 2.05, 0);
  ASSERT_TRUE(trial.decided_at_s.has_value());
  const TraceSample& last = trial.trace.samples.back();
  EXPECT_EQ(last.mode, GraspMode::empty);  // WAM2 let go
  EXPECT_NEAR((last.setpoint2_m - Eigen::Vector3d(0.65, 0.0, 0.40)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((last.setpoint1_m - Eigen::Vector3d(0.35, 0.0, 0.45)).norm(), 0.0, 1e-12);
}

// The first sample at which WAM2's true mode differs from the run's first.
double first_mode_change_s(const Trace& trace) {
  for (const TraceSample& s : trace.samples)
    if (s.mode != trace.samples.front().mode) return s.time_s;
  return -1.0;
}

TEST_F(OnlineTrialTest, ADelayedCommandActsLaterButIsRecordedWhenGiven) {
  Task task = tasks.task("transfer");
  const DiscreteModel model = discretise(PhaModel::load(kConfigDir + "/pha_model.yaml", 2.05));
  auto with_delay = [&](double delay_s) {
    OnlineTrialOptions options;
    options.command_delay_s = delay_s;
    return run_online_trial(plant, 0.1, task, model, {2.05, 17, 3}, options);
  };
  const OnlineTrial on_time = with_delay(0.0), late = with_delay(0.7);
  // The grasp's outcome falls at the same instant of its window, 0.7 s later: 7 samples.
  ASSERT_GT(first_mode_change_s(on_time.trace), 0.0);
  EXPECT_NEAR(first_mode_change_s(late.trace) - first_mode_change_s(on_time.trace), 0.7, 1e-9);
  // The commands in the trace are those the estimator was told of, at their scripted times.
  for (size_t row = 0; row < 400; ++row)
    EXPECT_EQ(late.trace.samples[row].command, on_time.trace.samples[row].command) << row;
}

// Sensor faults change what WAM2 reads, not what the arm does: under the scripted policy (which
// ignores the estimate) the faulty run's plant is the clean run's, so its trace is the clean
// trace with the glitch sample lowered by the glitch and the dropout's readings frozen at the
// last reading before it.
TEST_F(OnlineTrialTest, SensorFaultsAlterTheReadingsOnly) {
  Task task = tasks.task("transfer");
  task.plan.executive.policy = ExecutiveOptions::Policy::scripted;
  const DiscreteModel model = discretise(PhaModel::load(kConfigDir + "/pha_model.yaml", 2.05));
  OnlineTrialOptions faulty;
  faulty.sensor_faults = {20.05, 1.0, 30.0, 0.25};
  const OnlineTrial clean = run_online_trial(plant, 0.1, task, model, {2.05, 17, 5}, {});
  const OnlineTrial trial = run_online_trial(plant, 0.1, task, model, {2.05, 17, 5}, faulty);
  const std::vector<TraceSample>&a = clean.trace.samples, &b = trial.trace.samples;
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    const double t = a[k].time_s;
    Eigen::Vector3d position = a[k].position_m, velocity = a[k].velocity_m_per_s;
    if (t > 20.05 && t < 21.05) {  // samples 201..210: frozen at sample 200
      position = a[200].position_m;
      velocity = a[200].velocity_m_per_s;
    }
    if (std::abs(t - 30.0) < 0.05) position.z() -= 0.25;
    EXPECT_EQ(b[k].position_m, position) << "at " << t << " s";
    EXPECT_EQ(b[k].velocity_m_per_s, velocity) << "at " << t << " s";
    EXPECT_EQ(b[k].mode, a[k].mode) << "at " << t << " s";
  }
}

// The observer sees the plant's state once per trace sample, at that sample's time, and the
// trial it watches is the one it would be unwatched.
TEST_F(OnlineTrialTest, TheObserverSeesThePlantAtEverySample) {
  Task task = tasks.task("transfer");
  task.plan.duration_s = 5.0;
  const DiscreteModel model = discretise(PhaModel::load(kConfigDir + "/pha_model.yaml", 2.05));
  std::vector<double> seen_s;
  OnlineTrialOptions options;
  options.on_sample = [&](const PlantState& state) { seen_s.push_back(state.time_s); };
  const OnlineTrial watched = run_online_trial(plant, 0.1, task, model, {2.05, 17, 3}, options);
  const OnlineTrial unwatched = run_online_trial(plant, 0.1, task, model, {2.05, 17, 3}, {});
  ASSERT_EQ(seen_s.size(), watched.trace.samples.size());
  for (size_t row = 0; row < seen_s.size(); ++row)
    EXPECT_DOUBLE_EQ(seen_s[row], watched.trace.samples[row].time_s) << row;
  EXPECT_EQ(watched.trace.extra_values, unwatched.trace.extra_values);
}

TEST_F(OnlineTrialTest, RejectsAPlantThatSamplesAtAnotherRate) {
  const DiscreteModel model = discretise(PhaModel::load(kConfigDir + "/pha_model.yaml", 2.05));
  EXPECT_THROW(run_online_trial(plant, 0.05, tasks.task("transfer"), model, {}, {}),
               std::invalid_argument);
}

TEST(PlantColumnsForTrial, RenamesTheTrialsColumnsAndDropsTheSupersededRecordings) {
  const PlantColumns columns = plant_columns_for_trial(
      {"torque", "recorded_p_empty", "map_mode_index", "p_empty", "recorded_est_x"},
      {"map_mode_index", "p_empty", "est_x"});
  EXPECT_EQ(columns.names, (std::vector<std::string>{"torque", "recorded_map_mode_index",
                                                     "recorded_p_empty", "recorded_est_x"}));
  EXPECT_EQ(columns.kept, (std::vector<size_t>{0, 2, 3, 4}));
  EXPECT_EQ(columns.renamed, (std::vector<std::string>{"map_mode_index", "p_empty"}));
  // recorded_est_x stays: there is no newer est_x to take its name.
  EXPECT_EQ(columns.dropped, std::vector<std::string>{"recorded_p_empty"});
}

// A trace written by a trial, replayed: the replay's estimate is the recording's (the estimator
// sees the same numbers: traces round-trip exactly), and the recording's sits beside it.
TEST_F(OnlineTrialTest, ReplayingATrialsTraceReproducesItsEstimate) {
  const OnlineTrial original = run("transfer", ExecutiveOptions::Policy::estimate_driven, 2.05, 3);
  const DiscreteModel model = discretise(PhaModel::load(kConfigDir + "/pha_model.yaml", 2.05));
  const std::vector<std::string> trial_columns = online_trial_columns(model.model);
  Task task = tasks.task("transfer");
  task.plan.executive.policy = ExecutiveOptions::Policy::estimate_driven;
  OnlineTrial replayed = original;
  for (int generation = 1; generation <= 2; ++generation) {
    const TracePlant replay(replayed.trace, "recorded.csv");
    replayed = run_online_trial(replay, 0.1, task, model, {2.05, 17, 3}, {});
    EXPECT_EQ(replayed.renamed_plant_columns, trial_columns);
    EXPECT_EQ(replayed.dropped_plant_columns.size(), generation == 1 ? 0u : trial_columns.size());
    // The plant's own columns (the true state) ride along once; the trial's appear twice.
    EXPECT_EQ(replayed.trace.extra_columns.size(),
              original.trace.extra_columns.size() + trial_columns.size())
        << generation;
    for (const std::string& name : trial_columns) {
      const int now = replayed.trace.extra_column(name);
      const int recorded = replayed.trace.extra_column("recorded_" + name);
      const int original_column = original.trace.extra_column(name);
      ASSERT_GE(now, 0);
      ASSERT_GE(recorded, 0);
      for (size_t row = 0; row < replayed.trace.samples.size(); ++row) {
        EXPECT_EQ(replayed.trace.extra(row, now), original.trace.extra(row, original_column))
            << name;
        EXPECT_EQ(replayed.trace.extra(row, recorded), original.trace.extra(row, original_column))
            << name;
      }
    }
    EXPECT_EQ(replayed.outcome, original.outcome);
  }
}

// The executive on the Bullet contact plant with its own model (configs/pha_model_bullet.yaml):
// the physical outcome reads every branch the executive takes: an abort (WAM2-OPEN where WAM2
// stands, stuck), a delivery (transfer) and a back-away with no WAM2-OPEN at all (missed).
TEST(OnlineTrialBullet, ThePhysicalOutcomeReadsEveryExecutiveBranch) {
  const BulletPlant plant(BulletPlantConfig::load(kConfigDir + "/plant_bullet.yaml"));
  const TaskConfig tasks = TaskConfig::load(kConfigDir + "/task_bullet.yaml");
  ASSERT_EQ(default_model_path("bullet"), shipped_config("pha_model_bullet.yaml"));
  const DiscreteModel model = discretise(PhaModel::load(default_model_path("bullet"), 2.05));
  for (const auto& [scenario, phase, transferred] :
       {std::tuple{"stuck", ExecutivePhase::aborting, false},
        std::tuple{"transfer", ExecutivePhase::delivering, true},
        std::tuple{"missed", ExecutivePhase::retreating, false}}) {
    Task task = tasks.task(scenario);
    task.plan.executive.policy = ExecutiveOptions::Policy::estimate_driven;
    const OnlineTrial trial =
        run_online_trial(plant, plant.config().arms.sample_period_s, task, model, {2.05, 1, 0}, {});
    const int phase_column = trial.trace.extra_column("executive_phase");
    ASSERT_GE(phase_column, 0);
    EXPECT_EQ(static_cast<ExecutivePhase>(
                  std::lround(trial.trace.extra(trial.trace.samples.size() - 1, phase_column))),
              phase)
        << scenario << ": " << trial.decision_reason;
    const std::optional<TransferOutcome> outcome = plant.physical_outcome(trial.trace);
    ASSERT_TRUE(outcome) << scenario;
    EXPECT_EQ(outcome->transferred, transferred)
        << scenario << ": " << outcome->failure << ": " << outcome->cause;
    EXPECT_NE(*trial.outcome, TaskOutcome::unsafe) << scenario;
    EXPECT_FALSE(trial.decision_reason.empty()) << scenario;
  }
}

}  // namespace
}  // namespace handover

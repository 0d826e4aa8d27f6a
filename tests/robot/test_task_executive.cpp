#include <gtest/gtest.h>

#include "robot/task_executive.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

EstimateStep believing(double p_empty, double p_wam2, double p_both) {
  EstimateStep e;
  e.mode_probabilities = Eigen::Vector3d(p_empty, p_wam2, p_both);
  e.mode_probabilities.maxCoeff(&e.map_mode);
  return e;
}

class Executive : public ::testing::Test {
 protected:
  Executive() {
    scripted = TaskConfig::load(kConfigDir + "/task.yaml").task("transfer").plan;
    scripted.executive.policy = ExecutiveOptions::Policy::estimate_driven;
    plan = scripted;
  }
  Plan scripted, plan;  // as written, and as the executive changes it
};

TEST_F(Executive, WaitsHoldingStillUntilConfident) {
  TaskExecutive executive(scripted, 0.1);
  executive.update(45.9, believing(0, 0.5, 0.5), plan);
  EXPECT_EQ(executive.phase(), ExecutivePhase::scripted);
  executive.update(46.0, believing(0, 0.5, 0.5), plan);
  EXPECT_EQ(executive.phase(), ExecutivePhase::waiting);
  EXPECT_EQ(plan.wam2.sample(60.0).position_m, scripted.wam2.sample(46.0).position_m);
  EXPECT_FALSE(plan.command_at(55.0).has_value());  // the scripted WAM2-OPEN waits too
}

TEST_F(Executive, DeliversLateByTheTimeTheDecisionTook) {
  TaskExecutive executive(scripted, 0.1);
  executive.update(46.0, believing(0, 0.5, 0.5), plan);
  executive.update(47.0, believing(0.02, 0.95, 0.03), plan);
  EXPECT_EQ(executive.phase(), ExecutivePhase::delivering);
  EXPECT_NEAR((plan.wam2.sample(55.0).position_m - scripted.wam2.sample(54.0).position_m).norm(), 0,
              1e-12);
  EXPECT_EQ(plan.command_at(55.6), HandCommand::WAM2_OPEN);
  EXPECT_EQ(*executive.decided_at_s(), 47.0);
}

// A decision taken late (here at the 4 s timeout) resumes the script from where the arms were
// held: the set points are continuous at the decision (a jump would be a force step on the arm).
TEST_F(Executive, SetPointsAreContinuousWhereALateDecisionResumesTheScript) {
  for (const EstimateStep& belief : {believing(0.02, 0.95, 0.03), believing(0.6, 0.4, 0.0)}) {
    Plan edited = scripted;
    TaskExecutive executive(scripted, 0.1);
    for (double t = 46.0; t < 49.95; t += 0.1)
      executive.update(t, believing(0.3, 0.35, 0.35), edited);
    executive.update(50.0, belief, edited);
    ASSERT_NE(executive.phase(), ExecutivePhase::waiting);
    for (const Trajectory* arm : {&edited.wam1, &edited.wam2}) {
      const Eigen::Vector3d held = arm->sample(49.9).position_m;
      EXPECT_LT((arm->sample(50.0).position_m - held).norm(), 1e-12);
      EXPECT_LT((arm->sample(50.0 + 1e-6).position_m - held).norm(), 1e-9);
    }
  }
}

TEST_F(Executive, AbortsOnBothFromTheNextSample) {
  TaskExecutive executive(scripted, 0.1);
  executive.update(46.0, believing(0.0, 0.05, 0.95), plan);
  EXPECT_EQ(executive.phase(), ExecutivePhase::aborting);
  EXPECT_FALSE(plan.command_at(46.0).has_value());
  EXPECT_EQ(plan.command_at(46.1), HandCommand::WAM2_OPEN);
  EXPECT_EQ(plan.wam2.sample(47.1).position_m, scripted.wam2.sample(46.0).position_m);
  EXPECT_EQ(plan.wam2.sample(60.0).position_m, scripted.executive.wam2_retreat_m);
}

// Data no hypothesis explains (the model-validity alarm): whatever the probabilities say, the
// executive takes the safe branch and says why.
TEST_F(Executive, AbortsWhenTheModelExplainsNoRecentObservation) {
  TaskExecutive executive(scripted, 0.1);
  EstimateStep confident_but_unexplained = believing(0.0, 0.99, 0.01);
  confident_but_unexplained.model_explains_data = false;
  confident_but_unexplained.model_fit = 412.0;
  confident_but_unexplained.model_fit_threshold = 97.5;
  executive.update(46.0, confident_but_unexplained, plan);
  EXPECT_EQ(executive.phase(), ExecutivePhase::aborting);
  EXPECT_TRUE(executive.aborted_unexplained());
  EXPECT_EQ(plan.command_at(46.1), HandCommand::WAM2_OPEN);
  EXPECT_EQ(executive.decision_reason(),
            "aborted: the model explains no recent observation (windowed NIS 412.0 > 97.5; MAP "
            "WAM2, p = 0.990)");
}

TEST_F(Executive, SaysWhyItDecided) {
  TaskExecutive executive(scripted, 0.1);
  executive.update(46.0, believing(0.02, 0.96, 0.02), plan);
  EXPECT_EQ(executive.decision_reason(), "delivering: p(WAM2) = 0.960");
  EXPECT_FALSE(executive.aborted_unexplained());
}

TEST_F(Executive, TimeoutDecidesByTheMapMode) {
  TaskExecutive executive(scripted, 0.1);
  for (double t = 46.0; t < 49.95; t += 0.1) executive.update(t, believing(0.6, 0.4, 0.0), plan);
  EXPECT_EQ(executive.phase(), ExecutivePhase::waiting);
  executive.update(50.0, believing(0.6, 0.4, 0.0), plan);
  EXPECT_EQ(executive.phase(), ExecutivePhase::retreating);
}

TEST_F(Executive, ScriptedPolicyGoesOnWhateverTheEstimate) {
  scripted.executive.policy = ExecutiveOptions::Policy::scripted;
  TaskExecutive executive(scripted, 0.1);
  executive.update(46.0, believing(0, 0, 1), plan);
  EXPECT_EQ(executive.phase(), ExecutivePhase::delivering);
  EXPECT_EQ(plan.wam2.waypoints().size(), scripted.wam2.waypoints().size());
}

}  // namespace
}  // namespace handover

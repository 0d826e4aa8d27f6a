#include <gtest/gtest.h>

#include "core/task.hpp"
#include "robot/reachability.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

ArmModel load_arm(const std::string& name) {
  return ArmModel(load_wam4_parameters(kConfigDir + "/arm_" + name + ".yaml"));
}

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::domain_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(InverseKinematics, ReachesThePointWithTheGivenTwist) {
  const ArmModel model = load_arm("wam1");
  const Eigen::Vector3d target(0.45, -0.2, 0.3);
  const JointVector angles = initial_joint_angles(model, target, 0.3, JointVector(0, 0.5, 0, 1.5));
  EXPECT_LT((model.tool_position_m(angles) - target).norm(), 1e-8);
  EXPECT_DOUBLE_EQ(angles(2), 0.3);
  EXPECT_GT(angles(3), 0.0);  // stayed on the seed's elbow branch
}

TEST(InverseKinematics, NamesTheArmWhenOutOfReach) {
  const ArmModel model = load_arm("wam2");
  // WAM2's shoulder is at (1, 0, 0); the arm reaches at most 0.91 m.
  EXPECT_EQ(error_of([&] {
              initial_joint_angles(model, Eigen::Vector3d(-0.2, 0, 0.4), 0.0,
                                   JointVector(0, 0.5, 0, 1.5));
            }),
            "wam2: set point (-0.200, 0.000, 0.400) m, q3 0.000 rad: out of reach (inverse "
            "kinematics failed)");
}

// The reach from the shoulder is largest at the straight elbow angle, and the 3×3 Jacobian of
// (q1, q2, q4) loses rank there.
TEST(Reachability, StraightElbowAngleIsTheLongestReach) {
  const ArmModel model = load_arm("wam1");
  const double straight_rad = straight_elbow_angle_rad(model.parameters());
  // Elbow offsets 0.045 m over 0.55 m and 0.045 m over 0.36 m (docs/wam4.md).
  EXPECT_NEAR(straight_rad, std::atan(0.045 / 0.55) + std::atan(0.045 / 0.36), 1e-12);
  auto reach_m = [&](double elbow_rad) {
    return model.tool_position_m(JointVector(0.3, 0.4, 0.2, elbow_rad)).norm();
  };
  EXPECT_GT(reach_m(straight_rad), reach_m(straight_rad + 1e-3));
  EXPECT_GT(reach_m(straight_rad), reach_m(straight_rad - 1e-3));
  EXPECT_NEAR(reach_m(straight_rad), std::hypot(0.045, 0.55) + std::hypot(0.045, 0.36), 1e-12);
  const PositionJacobian jacobian =
      model.position_jacobian(JointVector(0.3, 0.4, 0.2, straight_rad));
  Eigen::Matrix3d free;
  free << jacobian.col(0), jacobian.col(1), jacobian.col(3);
  EXPECT_NEAR(free.determinant(), 0.0, 1e-12);
}

TEST(Reachability, RejectsTheStraightArmNamingTimeAndJoint) {
  const ArmModel model = load_arm("wam1");
  // 0.912 m from the shoulder: the elbow is within 0.2 rad of straight (full reach 0.915 m).
  const Trajectory trajectory(
      {{0.0, Eigen::Vector3d(0.4, 0.0, 0.4), 0.0}, {4.0, Eigen::Vector3d(0.72, 0.0, 0.56), 0.0}});
  const ReachabilitySummary summary = check_reachability(model, trajectory);
  EXPECT_FALSE(summary.feasible);
  EXPECT_NE(summary.message.find("joint 4 (elbow)"), std::string::npos) << summary.message;
  EXPECT_NE(summary.message.find("wam1: at t = "), std::string::npos) << summary.message;
}

TEST(Reachability, RejectsATwistBeyondItsLimit) {
  const ArmModel model = load_arm("wam1");
  const Trajectory trajectory(
      {{0.0, Eigen::Vector3d(0.4, 0.0, 0.4), 0.0}, {2.0, Eigen::Vector3d(0.4, 0.0, 0.4), 3.0}});
  const ReachabilitySummary summary = check_reachability(model, trajectory);
  EXPECT_FALSE(summary.feasible);
  EXPECT_NE(summary.message.find("joint 3 at 2.8"), std::string::npos) << summary.message;
  EXPECT_NE(summary.message.find("outside its limits [-2.800, 2.800] rad"), std::string::npos);
}

TEST(Reachability, ShippedTaskIsFeasibleForBothArms) {
  const Task task = TaskConfig::load(kConfigDir + "/task.yaml").task("transfer");
  for (const auto& [name, trajectory] :
       {std::pair{"wam1", &task.plan.wam1}, {"wam2", &task.plan.wam2}}) {
    const ReachabilitySummary summary = check_reachability(load_arm(name), *trajectory);
    EXPECT_TRUE(summary.feasible) << summary.BriefReport();
  }
}

TEST(Reachability, RejectsAHeldMassBeyondTheTorqueLimits) {
  const ArmModel model = load_arm("wam1");
  // 0.6 m out at table height: J2 carries the arm's and the object's weight on a long lever.
  const Trajectory trajectory(
      {{0.0, Eigen::Vector3d(0.35, 0.0, 0.4), 0.0}, {5.0, Eigen::Vector3d(0.6, 0.0, 0.1), 0.0}});
  ReachabilityOptions options;
  EXPECT_TRUE(check_reachability(model, trajectory, options).feasible);
  options.held_mass_kg = 2.05;
  const ReachabilitySummary summary = check_reachability(model, trajectory, options);
  EXPECT_FALSE(summary.feasible);
  EXPECT_NE(summary.message.find("joint 2 needs"), std::string::npos) << summary.message;
  EXPECT_NE(summary.message.find("with 2.050 kg on the tool, above its 20.00 N·m limit"),
            std::string::npos)
      << summary.message;
}

// The layout recommended in place of the shipped one, so the heaviest object (2.05 kg) can be
// held within Barrett's joint torque limits: bases 0.8 m apart and every point the arms hold
// within 0.40 m (horizontally) of their shoulders.
TEST(Reachability, CompactLayoutHoldsTheHeaviestObject) {
  const ArmModel wam1 = load_arm("wam1");
  Wam4Parameters wam2_parameters = load_wam4_parameters(kConfigDir + "/arm_wam2.yaml");
  wam2_parameters.base_in_world.translation() = Eigen::Vector3d(0.8, 0.0, 0.0);
  const ArmModel wam2(wam2_parameters);
  const Trajectory wam1_set_points({{0, {0.30, 0, 0.40}, 0},
                                    {9, {0.30, -0.25, 0.20}, 0},  // pick-up
                                    {11, {0.30, -0.25, 0.20}, 0},
                                    {25, {0.40, 0, 0.35}, 0},  // hand-over
                                    {47, {0.40, 0, 0.35}, 0},
                                    {55, {0.30, 0, 0.45}, 0}});
  const Trajectory wam2_set_points({{0, {0.55, 0, 0.40}, 0},
                                    {15, {0.55, 0, 0.40}, 0},
                                    {33, {0.41, 0, 0.35}, 0},  // 1 cm off WAM1's
                                    {38, {0.41, 0, 0.35}, 0},
                                    {46, {0.51, 0, 0.35}, 0},       // pull-away: 10 cm
                                    {54, {0.50, 0.25, 0.20}, 0}});  // drop-off
  ReachabilityOptions options;
  options.held_mass_kg = 2.05;  // over the whole run: more than either arm ever holds
  for (const auto& [model, trajectory] :
       {std::pair{&wam1, &wam1_set_points}, {&wam2, &wam2_set_points}}) {
    const ReachabilitySummary summary = check_reachability(*model, *trajectory, options);
    EXPECT_TRUE(summary.feasible) << summary.BriefReport();
    EXPECT_LT(summary.largest_torque_fraction, 0.9);
  }
}

}  // namespace
}  // namespace handover

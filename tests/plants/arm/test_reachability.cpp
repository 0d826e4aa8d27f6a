#include "plants/arm/reachability.hpp"

#include <gtest/gtest.h>

#include "core/task.hpp"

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
  // Elbow offsets 0.045 m over 0.55 m and 0.045 m over 0.36 m (WAM4.md).
  EXPECT_NEAR(straight_rad, std::atan(0.045 / 0.55) + std::atan(0.045 / 0.36), 1e-12);
  auto reach_m = [&](double elbow_rad) {
    return model.tool_position_m(JointVector(0.3, 0.4, 0.2, elbow_rad)).norm();
  };
  EXPECT_GT(reach_m(straight_rad), reach_m(straight_rad + 1e-3));
  EXPECT_GT(reach_m(straight_rad), reach_m(straight_rad - 1e-3));
  EXPECT_NEAR(reach_m(straight_rad), std::hypot(0.045, 0.55) + std::hypot(0.045, 0.36), 1e-12);
  const PositionJacobian jacobian = model.position_jacobian(JointVector(0.3, 0.4, 0.2, straight_rad));
  Eigen::Matrix3d free;
  free << jacobian.col(0), jacobian.col(1), jacobian.col(3);
  EXPECT_NEAR(free.determinant(), 0.0, 1e-12);
}

TEST(Reachability, RejectsTheStraightArmNamingTimeAndJoint) {
  const ArmModel model = load_arm("wam1");
  // 0.912 m from the shoulder: the elbow is within 0.2 rad of straight (full reach 0.915 m).
  const Trajectory trajectory({{0.0, Eigen::Vector3d(0.4, 0.0, 0.4), 0.0},
                               {4.0, Eigen::Vector3d(0.72, 0.0, 0.56), 0.0}});
  const ReachabilitySummary summary = check_reachability(model, trajectory);
  EXPECT_FALSE(summary.feasible);
  EXPECT_NE(summary.message.find("joint 4 (elbow)"), std::string::npos) << summary.message;
  EXPECT_NE(summary.message.find("wam1: at t = "), std::string::npos) << summary.message;
}

TEST(Reachability, RejectsATwistBeyondItsLimit) {
  const ArmModel model = load_arm("wam1");
  const Trajectory trajectory({{0.0, Eigen::Vector3d(0.4, 0.0, 0.4), 0.0},
                               {2.0, Eigen::Vector3d(0.4, 0.0, 0.4), 3.0}});
  const ReachabilitySummary summary = check_reachability(model, trajectory);
  EXPECT_FALSE(summary.feasible);
  EXPECT_NE(summary.message.find("joint 3 at 2.8"), std::string::npos) << summary.message;
  EXPECT_NE(summary.message.find("outside its limits [-2.800, 2.800] rad"), std::string::npos);
}

TEST(Reachability, ShippedTaskIsFeasibleForBothArms) {
  const Task task = TaskConfig::load(kConfigDir + "/task.yaml").task("transfer");
  for (const auto& [name, trajectory] : {std::pair{"wam1", &task.wam1}, {"wam2", &task.wam2}}) {
    const ReachabilitySummary summary = check_reachability(load_arm(name), *trajectory);
    EXPECT_TRUE(summary.feasible) << summary.BriefReport();
    std::cout << name << ": " << summary.BriefReport() << "\n";
  }
}

}  // namespace
}  // namespace handover

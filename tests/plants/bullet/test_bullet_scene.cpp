// The Bullet scene against independent truth: the arm's forward kinematics and joint
// accelerations against orocos-kdl, a free fall against g t²/2, and a two-pad hold against
// the Coulomb holding limit μ · F_grip ≥ m g / 2 computed from the settings (at the shipped
// physics step and solver iterations).
#include <gtest/gtest.h>

#include "plants/arm/arm_model.hpp"
#include "plants/arm/two_arm_plant_config.hpp"
#include "plants/bullet/bullet_plant_config.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

Wam4Parameters wam2() { return TwoArmPlantConfig::load(kConfigDir + "/plant_arm.yaml").wam2; }
PhysicsSettings shipped_physics() {
  return BulletPlantConfig::load(kConfigDir + "/plant_bullet.yaml").physics;
}

TEST(BulletScene, ToolPoseMatchesTheDhForwardKinematics) {
  const Wam4Parameters arm = wam2();
  const ArmModel model(arm);
  for (const JointVector& q :
       {JointVector(0.3, -0.4, 0.5, 1.2), JointVector(-1.0, 0.7, -0.3, 2.4)}) {
    BulletScene scene(PhysicsSettings{});
    scene.add_arm(arm, HandSettings{}, q);
    const Eigen::Isometry3d pose = scene.tool_pose(0);
    EXPECT_LT((pose.translation() - model.tool_position_m(q)).norm(), 1e-12);
    EXPECT_LT((pose.linear() - model.tool_orientation(q).toRotationMatrix()).norm(), 1e-12);
  }
}

// From rest with no torque and no friction, the first step's q̇ / Δt is M(q)⁻¹ (−g(q)).
TEST(BulletScene, JointAccelerationsMatchTheRigidBodyModel) {
  Wam4Parameters arm = wam2();
  for (ArmJoint& joint : arm.joints)
    joint.viscous_friction_N_m_s_per_rad = joint.coulomb_friction_N_m = 0.0;
  HandSettings hand;
  hand.pad_mass_kg = 1e-6;  // the pads' mass is not in the model's payload
  const JointVector q(0.2, 0.5, -0.4, 1.6);
  PhysicsSettings physics;
  physics.time_step_s = 1e-4;
  BulletScene scene(physics);
  scene.add_arm(arm, hand, q);
  scene.step();
  const ArmModel model(arm);
  const JointVector expected = model.mass_matrix(q).ldlt().solve(-model.gravity_torques(q));
  const JointVector measured = scene.joint_rates_rad_per_s(0) / physics.time_step_s;
  EXPECT_LT((measured - expected).norm(), 1e-3 * expected.norm()) << measured.transpose();
}

TEST(BulletScene, FreeFallMatchesHalfGTSquared) {
  const PhysicsSettings physics = shipped_physics();
  BulletScene scene(physics);
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.translation() = Eigen::Vector3d(0.0, 0.0, 2.0);
  scene.add_object(start, ObjectSettings{});
  const int steps = static_cast<int>(std::lround(0.5 / physics.time_step_s));
  for (int k = 0; k < steps; ++k) scene.step();
  const double t = steps * physics.time_step_s;
  const double fallen = 2.0 - scene.object_pose().translation().z();
  EXPECT_NEAR(fallen, 0.5 * physics.gravity_m_per_s2 * t * t,
              0.01 * 0.5 * physics.gravity_m_per_s2 * t * t);
}

// A fixed hand with the object's faces against its pads at t = 0, pads pushing at their force
// limit; returns how far the object slides down over the 5 s after the grip has settled
// (0.5 s: the first steps let it sink a few millimetres while contact and friction build up).
double slip_over_five_seconds(double friction, double grip_force_N, const ObjectSettings& object) {
  const PhysicsSettings physics = shipped_physics();
  BulletScene scene(physics);
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  HandSettings hand;
  hand.friction = friction;
  hand.grip_force_N = grip_force_N;
  hand.open_gap_m = 2.0 * object.half_extents_m.y();  // the pads start on the faces
  scene.add_fixed_hand(tool, hand);
  scene.add_object(tool, object);
  scene.set_pad_target(0, 0.01, 0.0);  // past the faces: the force limit holds the pads on
  double z_start = 0.0;
  while (scene.time_s() < 5.5 - 1e-9) {
    scene.step();
    if (std::abs(scene.time_s() - 0.5) < 1e-9) z_start = scene.object_pose().translation().z();
  }
  return z_start - scene.object_pose().translation().z();
}

TEST(BulletScene, TwoPadsHoldAboveTheFrictionLimitAndSlipBelowIt) {
  const ObjectSettings object;  // 2.05 kg
  const PhysicsSettings physics = shipped_physics();
  const double friction = 0.8;
  // The holding limit μ F = m g / 2, with 60 % to spare at the nominal friction.
  const double grip = 1.6 * object.mass_kg * physics.gravity_m_per_s2 / (2.0 * friction);
  EXPECT_LT(slip_over_five_seconds(friction, grip, object), 1e-3);
  // Half the friction: μ F = 0.8 m g / 2, below the limit.
  ASSERT_LT(0.5 * friction * grip, object.mass_kg * physics.gravity_m_per_s2 / 2.0);
  EXPECT_GT(slip_over_five_seconds(0.5 * friction, grip, object), 0.02);
}

}  // namespace
}  // namespace handover
